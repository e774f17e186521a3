//! Initial particles: listed in a file, or a generated packing in a box.
//!
//! File format (`constant/<file>`, one particle per line, SI units):
//! ```text
//! // x y z  diameter  [ux uy uz  [wx wy wz]]     comments start with // or #
//! 0.010 0.020 0.030  0.002
//! 0.014 0.020 0.030  0.002   0 0 -0.5
//! 0.018 0.020 0.030  0.002   0 0 0   0 10 0
//! ```
//! Position [m], diameter [m], velocity [m/s] (default 0), angular velocity
//! [rad/s] (default 0).

use crate::config::{
    Allowed, BoxInjector, ConfigError, ConfigErrorKind, DictSource, FileInjector, Limit,
};
use crate::math::{Real, SplitMix64, Vec3};
use std::fmt;
use std::path::Path;

/// Where an initial particle was defined, for error messages.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// Line `line` of the positions file `file` (case-relative).
    File { file: String, line: usize },
    /// Particle `index` of the box injector `name`.
    Box { name: String, index: usize },
    /// Particle `index` of the cloud a run restarts from: its overlaps are the
    /// contacts it was in when written, not an input error.
    Restart { index: usize },
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::File { file, line } => write!(f, "{file}:{line}"),
            Origin::Box { name, index } => write!(f, "injection.{name} particle {index}"),
            Origin::Restart { index } => write!(f, "restart cloud particle {index}"),
        }
    }
}

/// One particle as given by the input, before it enters the store.
#[derive(Clone, Debug)]
pub struct InitialParticle {
    /// Centre [m].
    pub pos: Vec3,
    /// Diameter [m].
    pub diameter: Real,
    /// Velocity [m/s].
    pub vel: Vec3,
    /// Angular velocity [rad/s].
    pub omega: Vec3,
    /// Where it was defined.
    pub origin: Origin,
}

/// Read a positions file; `case_dir` is the case root, `path` the settings entry path.
pub fn read_positions_file(
    case_dir: &Path,
    inj: &FileInjector,
    path: &str,
    src: &DictSource,
) -> Result<Vec<InitialParticle>, ConfigError> {
    let rel = format!("constant/{}", inj.file);
    let text = std::fs::read_to_string(case_dir.join(&rel))
        .map_err(|e| src.bad_value(&format!("{path}.file"), format!("cannot read {rel}: {e}")))?;
    parse_positions(&text, &rel)
}

/// Parse the text of a positions file named `file` (case-relative).
pub fn parse_positions(text: &str, file: &str) -> Result<Vec<InitialParticle>, ConfigError> {
    let mut out = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let line = n + 1;
        let content = raw
            .split("//")
            .next()
            .unwrap_or("")
            .split('#')
            .next()
            .unwrap_or("");
        if content.trim().is_empty() {
            continue;
        }
        let err = |m: String| ConfigError {
            file: file.to_string(),
            line: Some(line as u32),
            path: String::new(),
            kind: ConfigErrorKind::Syntax(m),
        };
        let values: Vec<Real> = content
            .split_whitespace()
            .map(|w| {
                w.parse::<Real>()
                    .map_err(|_| err(format!("'{w}' is not a number")))
            })
            .collect::<Result<_, _>>()?;
        if !matches!(values.len(), 4 | 7 | 10) {
            return Err(err(format!(
                "expected 4, 7 or 10 numbers (x y z diameter [ux uy uz [wx wy wz]]), found {}",
                values.len()
            )));
        }
        if values.iter().any(|v| !v.is_finite()) {
            return Err(err("values must be finite".into()));
        }
        let d = values[3];
        if d <= 0.0 {
            return Err(err(format!(
                "diameter {d} is not allowed: it must be > 0 [m]"
            )));
        }
        let v3 = |k: usize| {
            if values.len() >= k + 3 {
                Vec3::new(values[k], values[k + 1], values[k + 2])
            } else {
                Vec3::zeros()
            }
        };
        out.push(InitialParticle {
            pos: v3(0),
            diameter: d,
            vel: v3(4),
            omega: v3(7),
            origin: Origin::File {
                file: file.to_string(),
                line,
            },
        });
    }
    Ok(out)
}

/// Fill a box with a jittered simple-cubic lattice, layer by layer from the
/// lowest corner (x fastest, then y, then z).
pub fn fill_box(
    name: &str,
    b: &BoxInjector,
    path: &str,
    src: &DictSource,
) -> Result<Vec<InitialParticle>, ConfigError> {
    let at = |entry: &str| format!("{path}.{entry}");
    let bad = |entry: &str, m: String| src.bad_value(&at(entry), m);
    src.check(&at("diameter"), b.diameter, Allowed::POSITIVE, " [m]")?;
    src.check(&at("spacing"), b.spacing, Allowed::at_least(1.0), "")?;
    src.check(
        &at("jitter"),
        b.jitter,
        Allowed::between(Limit::Closed(0.0), Limit::Closed(1.0)),
        "",
    )?;
    let BoxLattice {
        first,
        offset,
        cells,
        pitch,
    } = BoxLattice::of(b).map_err(|axis| {
        bad(
            "max",
            format!("the box is narrower than one diameter along {axis}"),
        )
    })?;
    let capacity = cells[0] * cells[1] * cells[2];
    if b.number > capacity {
        return Err(bad(
            "number",
            format!(
                "{} particles do not fit: the box holds {} ({} x {} x {}) at spacing {}; \
                 enlarge the box or lower number or spacing",
                b.number, capacity, cells[0], cells[1], cells[2], b.spacing
            ),
        ));
    }
    let mut rng = SplitMix64::new(b.seed);
    let vel = Vec3::from(b.velocity);
    let mut out = Vec::with_capacity(b.number);
    for index in 0..b.number {
        let (i, j, k) = (
            index % cells[0],
            (index / cells[0]) % cells[1],
            index / (cells[0] * cells[1]),
        );
        let mut jitter = Vec3::zeros();
        for c in 0..3 {
            jitter[c] = offset[c] * (2.0 * rng.next_unit() - 1.0);
        }
        out.push(InitialParticle {
            pos: first + Vec3::new(i as Real, j as Real, k as Real) * pitch + jitter,
            diameter: b.diameter,
            vel,
            omega: Vec3::zeros(),
            origin: Origin::Box {
                name: name.to_string(),
                index,
            },
        });
    }
    Ok(out)
}

/// The lattice of a box injector: its first site, the random offset and the
/// number of sites per axis, and the spacing of the sites.
struct BoxLattice {
    first: Vec3,
    offset: Vec3,
    cells: [usize; 3],
    pitch: Real,
}

impl BoxLattice {
    /// The lattice of `b`, or the axis along which the box is narrower than
    /// one diameter.
    fn of(b: &BoxInjector) -> Result<Self, &'static str> {
        let lo = Vec3::from(b.min);
        let hi = Vec3::from(b.max);
        let pitch = b.spacing * b.diameter;
        // largest random offset of a particle from its lattice site [m]
        let gap = 0.5 * (pitch - b.diameter) * b.jitter;
        // Per axis: the random offset, the first site and the number of sites.
        // A box thinner than one diameter plus the jitter's room along an axis
        // holds a single layer, centred and not jittered along it: the particles
        // of a 2D bed lie exactly in its mid-plane.
        let mut offset = Vec3::repeat(gap);
        let mut first = Vec3::zeros();
        let mut cells = [0usize; 3];
        for k in 0..3 {
            // a box exactly one diameter wide may come out a rounding error
            // narrower: (0.00125 - -0.00125) < 0.0025
            let width = hi[k] - lo[k];
            if width.is_nan() || width < b.diameter * (1.0 - 1e-9) {
                return Err(["x", "y", "z"][k]);
            }
            if width - 2.0 * gap < b.diameter {
                offset[k] = 0.0;
                first[k] = 0.5 * (lo[k] + hi[k]);
                cells[k] = 1;
            } else {
                // (lo + (d/2 + gap), rounded as before monolayers existed, so
                // that every earlier box gives the same particles to the bit)
                first[k] = lo[k] + (0.5 * b.diameter + gap);
                cells[k] = ((width - 2.0 * gap - b.diameter) / pitch).floor() as usize + 1;
            }
        }
        Ok(Self {
            first,
            offset,
            cells,
            pitch,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_with_defaults_and_comments() {
        let text =
            "# header\n0 0 0 1e-3\n\n1 2 3 2e-3  0 0 -1 // falling\n1 1 1 1e-3 1 2 3 4 5 6\n";
        let p = parse_positions(text, "constant/demPositions").expect("valid");
        assert_eq!(p.len(), 3);
        assert_eq!(p[1].vel, Vec3::new(0.0, 0.0, -1.0));
        assert_eq!(p[2].omega, Vec3::new(4.0, 5.0, 6.0));
        assert_eq!(p[1].origin.to_string(), "constant/demPositions:4");
    }

    #[test]
    fn file_errors_name_the_line() {
        let e = parse_positions("0 0 0 1e-3\n0 0 0\n", "constant/demPositions").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("constant/demPositions:2: expected 4, 7 or 10"),
            "{e}"
        );
        let e = parse_positions("0 0 0 -1e-3\n", "constant/demPositions").unwrap_err();
        assert!(
            e.to_string().contains("diameter -0.001 is not allowed"),
            "{e}"
        );
    }

    fn boxed(number: usize) -> BoxInjector {
        BoxInjector {
            min: [0.0; 3],
            max: [0.01, 0.01, 0.02],
            diameter: 1e-3,
            number,
            spacing: 1.2,
            jitter: 1.0,
            velocity: [0.0; 3],
            seed: 7,
        }
    }

    #[test]
    fn box_fill_stays_inside_and_never_overlaps() {
        let src = DictSource::unnamed("constant/demProperties");
        let p = fill_box("bed", &boxed(500), "injection.bed", &src).expect("fits");
        assert_eq!(p.len(), 500);
        for a in &p {
            for k in 0..3 {
                assert!(
                    a.pos[k] - 0.5e-3 >= -1e-15
                        && a.pos[k] + 0.5e-3 <= [0.01, 0.01, 0.02][k] + 1e-15
                );
            }
        }
        for i in 0..p.len() {
            for j in 0..i {
                assert!((p[i].pos - p[j].pos).norm() >= 1e-3 - 1e-12);
            }
        }
    }

    #[test]
    fn box_one_diameter_thick_is_a_planar_monolayer() {
        let src = DictSource::unnamed("constant/demProperties");
        let mut b = boxed(100);
        b.min[0] = -0.00125;
        b.max[0] = 0.00125;
        b.diameter = 0.0025;
        b.max[1] = 0.025;
        b.max[2] = 0.0495;
        let p = fill_box("bed", &b, "injection.bed", &src).expect("fits");
        assert!(p.iter().all(|a| a.pos[0] == 0.0));
        // the other axes are still jittered
        assert!(p.iter().any(|a| (a.pos[1] / 3e-3).fract().abs() > 1e-6));
        b.number = 8 * 16 + 1;
        let e = fill_box("bed", &b, "injection.bed", &src).unwrap_err();
        assert!(e.to_string().contains("(1 x 8 x 16)"), "{e}");
    }

    #[test]
    fn box_too_small_says_how_many_fit() {
        let src = DictSource::unnamed("constant/demProperties");
        let e = fill_box("bed", &boxed(100_000), "injection.bed", &src).unwrap_err();
        assert_eq!(e.path, "injection.bed.number");
        assert!(
            e.to_string().contains("the box holds 1024 (8 x 8 x 16)"),
            "{e}"
        );
    }
}
