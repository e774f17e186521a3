//! The contact-law interface and the registry of laws.
//!
//! Adding a law: one file here and one line in [`CONTACT_LAWS`]. A dictionary
//! selects a law with `contactModel <name>;` and gives its coefficients in
//! `<name>Coeffs { ... }`. The same law serves pairs and walls; a wall block
//! may carry wall-material entries that a pair block refuses.

pub mod hertz_mindlin;
pub mod linear_spring_dashpot;

use super::batch::{self, ContactBatch};
use super::ContactKinematics;
use crate::config::{ConfigError, ConfigErrorKind, DictSource};
use crate::math::{Real, Vec3};
use crate::neighbour::PairList;
use crate::particles::ParticleStore;
use crate::step::{PairStep, PairTotals, WallInputs, WallPart, WallSum};
use serde_json::Value;

/// Whether a law acts between two particles or between a particle and a wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactSide {
    /// Two particles of the same material.
    Pair,
    /// A particle and a wall.
    Wall,
}

/// A contact force law, shared by particle–particle and particle–wall contacts.
pub trait ContactLaw: Send + Sync + std::fmt::Debug {
    /// Dictionary name of the law (`linearSpringDashpot`).
    fn name(&self) -> &'static str;
    /// Force on i [N] for one contact, advancing its tangential spring `xi` [m] over `dt` [s].
    fn force(&self, k: &ContactKinematics, xi: &mut Vec3, dt: Real) -> Vec3;
    /// Elastic energy stored in the contact's springs [J] (for energy balances).
    fn elastic_energy(&self, k: &ContactKinematics, xi: &Vec3) -> Real;
    /// Duration of a binary collision [s] for effective mass `m_eff` [kg] and radius `r_eff` [m]
    /// at impact speed `speed` [m/s] (laws that do not depend on it ignore it).
    fn contact_time(&self, m_eff: Real, r_eff: Real, speed: Real) -> Real;
    /// Whether the law has tangential forces (friction > 0), and so needs contact history.
    fn has_friction(&self) -> bool;
    /// Whether the force depends on the effective radius (batched pair
    /// contacts work it out only for a law that does).
    fn uses_effective_radius(&self) -> bool {
        true
    }
    /// One line describing the law and its coefficients, for the log.
    fn describe(&self) -> String;

    /// The forces of the touching pairs of `batch`, whose kinematics are
    /// computed, onto `batch.force`, their springs updated in `batch.xi`
    /// (and their elastic energies if `with_energy`). By default lane by lane
    /// through [`Self::force`]; a law may do it in packed arithmetic, to the
    /// same bits.
    fn batch_force(&self, batch: &mut ContactBatch, dt: Real, with_energy: bool) {
        for l in 0..batch.len {
            let k = batch.contact(l);
            let mut xi = batch::get(&batch.xi, l);
            let f = self.force(&k, &mut xi, dt);
            batch::set(&mut batch.force, l, &f);
            batch::set(&mut batch.xi, l, &xi);
            if with_energy {
                batch.energy[l] = self.elastic_energy(&k, &xi);
            }
        }
    }

    /// The pair pass of a step with this law, each block of particles
    /// closed by `step.close` (see [`crate::step::pair_forces`]).
    // NOTE: a default method is compiled for each law's concrete type, so the
    // per-contact force calls inside are static and inlined.
    fn pair_pass(
        &self,
        list: &mut PairList,
        p: &mut ParticleStore,
        step: PairStep<'_>,
    ) -> (PairTotals, Real) {
        crate::step::pair_forces(list, p, self, step)
    }

    /// One chunk of the wall pass of a step with this law (see
    /// [`crate::step::wall_chunk`]); the pair pass runs the chunks beside
    /// its blocks.
    fn wall_chunk(
        &self,
        inputs: &WallInputs<'_>,
        chunk: usize,
        sums: &mut [WallSum],
        part: &mut WallPart,
    ) {
        crate::step::wall_chunk(self, inputs, chunk, sums, part)
    }
}

/// A constructor from the `<name>Coeffs` tree found at `path`.
pub type NewContactLaw =
    fn(&Value, &str, ContactSide, &DictSource) -> Result<Box<dyn ContactLaw>, ConfigError>;

/// Every contact law, by dictionary name.
pub const CONTACT_LAWS: &[(&str, NewContactLaw)] = &[
    ("hertzMindlin", hertz_mindlin::new),
    ("linearSpringDashpot", linear_spring_dashpot::new),
];

/// Read `contactModel` and its `<name>Coeffs` from the dictionary `tree` at `path`.
/// Entries other than those, `<anyLaw>Coeffs` blocks (kept for switching) and
/// `other_entries` are refused.
pub fn select_contact_law(
    tree: &Value,
    path: &str,
    side: ContactSide,
    other_entries: &[&str],
    src: &DictSource,
) -> Result<Box<dyn ContactLaw>, ConfigError> {
    let dict = tree
        .as_object()
        .ok_or_else(|| src.bad_value(path, "must be a dictionary { contactModel ...; }"))?;
    let model_path = format!("{path}.contactModel");
    let valid: Vec<String> = CONTACT_LAWS.iter().map(|(n, _)| n.to_string()).collect();
    // stray entries first, so a misspelled `contactModel` is named as such
    for key in dict.keys() {
        let known = key == "contactModel"
            || other_entries.contains(&key.as_str())
            || valid.iter().any(|n| *key == format!("{n}Coeffs"));
        if !known {
            let mut allowed = vec!["contactModel".to_string()];
            allowed.extend(valid.iter().map(|n| format!("{n}Coeffs")));
            allowed.extend(other_entries.iter().map(|s| s.to_string()));
            return Err(src.error(
                &format!("{path}.{key}"),
                ConfigErrorKind::UnknownEntry { valid: allowed },
            ));
        }
    }
    let name = match dict.get("contactModel") {
        Some(Value::String(s)) => s.as_str(),
        Some(_) => return Err(src.bad_value(&model_path, "must be a word")),
        None => return Err(src.error(&model_path, ConfigErrorKind::MissingEntry)),
    };
    let new = CONTACT_LAWS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, f)| *f)
        .ok_or_else(|| {
            src.error(
                &model_path,
                ConfigErrorKind::UnknownModel {
                    name: name.to_string(),
                    valid: valid.clone(),
                },
            )
        })?;
    let coeffs_key = format!("{name}Coeffs");
    let coeffs_path = format!("{path}.{coeffs_key}");
    let coeffs = dict
        .get(&coeffs_key)
        .ok_or_else(|| src.error(&coeffs_path, ConfigErrorKind::MissingEntry))?;
    new(coeffs, &coeffs_path, side, src)
}

/// Check that `value` at `path` lies in `[lo, hi]` (or `(lo, hi]` when `open_lo`).
pub(crate) fn check_range(
    src: &DictSource,
    path: &str,
    value: Real,
    lo: Real,
    open_lo: bool,
    hi: Real,
    what: &str,
) -> Result<(), ConfigError> {
    let ok = value.is_finite() && (if open_lo { value > lo } else { value >= lo }) && value <= hi;
    if ok {
        Ok(())
    } else {
        let range = match (open_lo, hi.is_finite()) {
            (true, true) => format!("in ({lo}, {hi}]"),
            (false, true) => format!("in [{lo}, {hi}]"),
            (true, false) => format!("> {lo}"),
            (false, false) => format!(">= {lo}"),
        };
        Err(src.bad_value(
            path,
            format!("{value} is not allowed: {what} must be {range}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn unknown_model_lists_the_registry() {
        let src = DictSource::unnamed("constant/demProperties");
        let tree = json!({"contactModel": "hertz"});
        let e = select_contact_law(&tree, "collision", ContactSide::Pair, &[], &src).unwrap_err();
        assert_eq!(
            e.to_string(),
            "constant/demProperties: collision.contactModel: unknown type 'hertz'; \
             valid: (hertzMindlin linearSpringDashpot)"
        );
    }

    #[test]
    fn missing_coeffs_and_stray_entries_are_refused() {
        let src = DictSource::unnamed("constant/demProperties");
        let e = select_contact_law(
            &json!({"contactModel": "linearSpringDashpot"}),
            "walls",
            ContactSide::Wall,
            &[],
            &src,
        )
        .unwrap_err();
        assert_eq!(e.path, "walls.linearSpringDashpotCoeffs");
        let tree = json!({"contactModel": "linearSpringDashpot", "frction": 0.3,
            "linearSpringDashpotCoeffs": {"stiffness": 1e3, "restitution": 0.9}});
        let e =
            select_contact_law(&tree, "walls", ContactSide::Wall, &["method"], &src).unwrap_err();
        assert_eq!(e.path, "walls.frction");
    }
}
