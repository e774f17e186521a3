//! Glued spheres: the traditional wall model, kept as a baseline.
//!
//! Each wall face is covered by fixed spheres of radius `radius` whose centres
//! lie on the face, on a square lattice of pitch `spacing` in the face's
//! plane; a particle meets the wall through ordinary sphere–sphere contacts
//! with them. Its known faults are what RIGID removes: the wall is bumpy
//! (the contact normal tilts between glued spheres), a particle touches
//! several glued spheres at once, and faces sharing an edge each glue their
//! own row there, so edges push twice.
//!
//! Example: `walls { method gluedSpheres; gluedSpheres { radius 5e-4; spacing 5e-4; } ... }`

use super::method::WallDetection;
use super::wall_contact::WallContact;
use super::wall_set::WallSet;
use crate::config::{Allowed, ConfigError, DictSource};
use crate::geom::triangle;
use crate::math::{Real, Vec3};
use serde::Deserialize;
use std::collections::HashMap;

/// Settings as written in `walls.gluedSpheres`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct GluedSpheresSettings {
    /// Radius of the glued spheres [m].
    pub radius: Real,
    /// Lattice pitch of their centres on each face [m].
    pub spacing: Real,
}

impl GluedSpheresSettings {
    /// Read and check the settings at `path`.
    pub fn from_tree(
        tree: &serde_json::Value,
        path: &str,
        src: &DictSource,
    ) -> Result<Self, ConfigError> {
        let s: Self = src.parse(tree, path)?;
        for (name, v) in [("radius", s.radius), ("spacing", s.spacing)] {
            src.check(&format!("{path}.{name}"), v, Allowed::POSITIVE, " [m]")?;
        }
        Ok(s)
    }
}

/// The glued spheres of every wall face, binned for lookup.
#[derive(Clone, Debug, Default)]
pub struct GluedSpheres {
    /// Radius of every glued sphere [m].
    radius: Real,
    /// Centre of each glued sphere [m].
    centres: Vec<Vec3>,
    /// Patch of each.
    patch: Vec<usize>,
    /// Face of each.
    face: Vec<u32>,
    /// Bin edge [m].
    bin: Real,
    /// Glued spheres by bin.
    bins: HashMap<[i64; 3], Vec<u32>>,
}

impl GluedSpheres {
    /// Cover every face of `walls`; `reach` [m] is the largest particle radius.
    pub fn build(walls: &WallSet, settings: GluedSpheresSettings, reach: Real) -> Self {
        let mut g = Self {
            radius: settings.radius,
            bin: 2.0 * (reach + settings.radius),
            ..Self::default()
        };
        for (fi, face) in walls.faces.iter().enumerate() {
            let n = face.normal;
            // an orthonormal basis of the face's plane
            let u = (face.vertices[1] - face.vertices[0]).normalize();
            let v = n.cross(&u);
            let (mut lo, mut hi) = (
                (Real::INFINITY, Real::INFINITY),
                (Real::NEG_INFINITY, Real::NEG_INFINITY),
            );
            for p in &face.vertices {
                let d = p - face.vertices[0];
                lo = (lo.0.min(d.dot(&u)), lo.1.min(d.dot(&v)));
                hi = (hi.0.max(d.dot(&u)), hi.1.max(d.dot(&v)));
            }
            let (nu, nv) = (
                ((hi.0 - lo.0) / settings.spacing).floor() as i64,
                ((hi.1 - lo.1) / settings.spacing).floor() as i64,
            );
            for a in 0..=nu {
                for b in 0..=nv {
                    let p = face.vertices[0]
                        + u * (lo.0 + a as Real * settings.spacing)
                        + v * (lo.1 + b as Real * settings.spacing);
                    if face
                        .triangles()
                        .any(|[x, y, z]| triangle::contains(&p, &x, &y, &z, &n))
                    {
                        g.push(p, face.patch, fi as u32);
                    }
                }
            }
        }
        g
    }

    fn key(&self, p: &Vec3) -> [i64; 3] {
        [
            (p.x / self.bin).floor() as i64,
            (p.y / self.bin).floor() as i64,
            (p.z / self.bin).floor() as i64,
        ]
    }

    fn push(&mut self, p: Vec3, patch: usize, face: u32) {
        let k = self.key(&p);
        self.bins
            .entry(k)
            .or_default()
            .push(self.centres.len() as u32);
        self.centres.push(p);
        self.patch.push(patch);
        self.face.push(face);
    }

    #[cfg(test)]
    /// Number of glued spheres.
    pub fn sphere_count(&self) -> usize {
        self.centres.len()
    }

    /// Radius of the glued spheres [m].
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// Contacts of the sphere (`centre`, `radius`) with the glued spheres, into `out` (cleared first).
    pub fn contacts(&self, centre: &Vec3, radius: Real, out: &mut Vec<WallContact>) {
        out.clear();
        let k = self.key(centre);
        let reach = radius + self.radius;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(list) = self.bins.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) else {
                        continue;
                    };
                    for &g in list {
                        let gap = centre - self.centres[g as usize];
                        let dist2 = gap.norm_squared();
                        if dist2 >= reach * reach || dist2 == 0.0 {
                            continue;
                        }
                        let dist = dist2.sqrt();
                        let normal = gap / dist;
                        out.push(WallContact {
                            face: self.face[g as usize],
                            patch: self.patch[g as usize],
                            point: self.centres[g as usize] + normal * self.radius,
                            normal,
                            overlap: reach - dist,
                        });
                    }
                }
            }
        }
    }
}

impl WallDetection for GluedSpheres {
    fn contacts(
        &self,
        _walls: &WallSet,
        _faces: &[u32],
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        // the glued spheres are binned on their own
        GluedSpheres::contacts(self, centre, radius, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covers_a_face_and_finds_the_touching_spheres() {
        let mut w = WallSet::default();
        let pts = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0];
        w.add_patch("floor", &pts, &[0, 4], &[0, 1, 2, 3])
            .expect("valid");
        let g = GluedSpheres::build(
            &w,
            GluedSpheresSettings {
                radius: 0.05,
                spacing: 0.1,
            },
            0.1,
        );
        assert_eq!(g.sphere_count(), 121);
        let mut out = Vec::new();
        // over a glued sphere: one contact, straight up
        g.contacts(&Vec3::new(0.5, 0.5, 0.14), 0.1, &mut out);
        assert_eq!(out.len(), 1);
        assert!((out[0].overlap - 0.01).abs() < 1e-12);
        // between four glued spheres: four tilted contacts (the bump)
        g.contacts(&Vec3::new(0.55, 0.55, 0.12), 0.1, &mut out);
        assert_eq!(out.len(), 4);
        assert!(out.iter().all(|c| c.normal.z < 0.95));
    }
}
