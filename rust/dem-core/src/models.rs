//! Every run-time choice of a scene, by dictionary name: the one place a new
//! model is registered, in the role of OpenFOAM's makeParcelCollisionModels.H.
//!
//! A model that is built from the rest of its dictionary has a constructor
//! here, found by [`DictSource::select`]:
//! - contact laws ([`CONTACT_LAWS`], `contactModel` and `<name>Coeffs`, in
//!   `collision` and `walls`);
//! - injectors ([`INJECTORS`], `type` of each `injection` entry);
//! - wall motions ([`WALL_MOTIONS`], `type` of each `walls.motion` entry).
//!
//! A choice without coefficients of its own is an enum that serde reads (see
//! `crate::config::choice`): the drag law (`config::DragModel`), the gas
//! interpolation (`config::Interpolation`), the void-fraction method
//! (`config::VoidFractionMethod`) and the wall method (`wall::WallMethod`).

use crate::config::{
    BoxInjector, ConfigError, ConfigErrorKind, DictSource, FileInjector, Injector,
};
use crate::contact::laws::{hertz_mindlin, linear_spring_dashpot};
use crate::contact::ContactSide;
use crate::step::LawPasses;
use crate::wall::WallMotion;
use serde_json::Value;

/// A contact law from the `<name>Coeffs` tree found at `path`.
pub type NewContactLaw =
    fn(&Value, &str, ContactSide, &DictSource) -> Result<Box<dyn LawPasses>, ConfigError>;

/// Every contact law, by dictionary name.
pub const CONTACT_LAWS: &[(&str, NewContactLaw)] = &[
    ("hertzMindlin", |tree, path, side, src| {
        Ok(Box::new(hertz_mindlin::read(tree, path, side, src)?))
    }),
    ("linearSpringDashpot", |tree, path, side, src| {
        Ok(Box::new(linear_spring_dashpot::read(
            tree, path, side, src,
        )?))
    }),
];

/// A model from the entries of its dictionary at `path`, but its `type`.
pub type NewFromEntries<T> = fn(&Value, &str, &DictSource) -> Result<T, ConfigError>;

/// Every injector, by its `type`.
pub const INJECTORS: &[(&str, NewFromEntries<Injector>)] = &[
    ("box", |rest, path, src| {
        Ok(Injector::Box(src.parse::<BoxInjector>(rest, path)?))
    }),
    ("file", |rest, path, src| {
        Ok(Injector::File(src.parse::<FileInjector>(rest, path)?))
    }),
];

/// Every motion of a wall patch, by its `type`.
pub const WALL_MOTIONS: &[(&str, NewFromEntries<WallMotion>)] = &[
    ("rotation", WallMotion::read_rotation),
    ("translation", WallMotion::read_translation),
];

/// The model of `table` that the dictionary at `path` names by its `type`
/// (`example` completes the message when the entry is not a dictionary).
pub fn read_typed<T>(
    table: &[(&str, NewFromEntries<T>)],
    tree: &Value,
    path: &str,
    example: &str,
    src: &DictSource,
) -> Result<T, ConfigError> {
    let (kind, rest) = src.split_type(tree, path, example)?;
    let new = src.select(table, &kind, &format!("{path}.type"))?;
    new(&rest, path, src)
}

/// The injector at `path` (`injection.<name>`).
pub fn read_injector(tree: &Value, path: &str, src: &DictSource) -> Result<Injector, ConfigError> {
    read_typed(INJECTORS, tree, path, "{ type box; ... }", src)
}

/// The motion of one wall patch at `path` (`walls.motion.<patch>`).
pub fn read_wall_motion(
    tree: &Value,
    path: &str,
    src: &DictSource,
) -> Result<WallMotion, ConfigError> {
    read_typed(WALL_MOTIONS, tree, path, "{ type rotation; ... }", src)
}

/// Read `contactModel` and its `<name>Coeffs` from the dictionary `tree` at `path`.
/// Entries other than those, `<anyLaw>Coeffs` blocks (kept for switching) and
/// `other_entries` are refused.
pub fn select_contact_law(
    tree: &Value,
    path: &str,
    side: ContactSide,
    other_entries: &[&str],
    src: &DictSource,
) -> Result<Box<dyn LawPasses>, ConfigError> {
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
    let name = src.word(tree, "contactModel", path)?;
    let new = src.select(CONTACT_LAWS, name, &model_path)?;
    let coeffs_key = format!("{name}Coeffs");
    let coeffs_path = format!("{path}.{coeffs_key}");
    let coeffs = dict
        .get(&coeffs_key)
        .ok_or_else(|| src.error(&coeffs_path, ConfigErrorKind::MissingEntry))?;
    new(coeffs, &coeffs_path, side, src)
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

    #[test]
    fn injector_errors_name_the_entry() {
        let src = DictSource::unnamed("constant/demProperties");
        let tree = json!({"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "diameter": 0.1, "number": -5});
        let e = read_injector(&tree, "injection.bed", &src).unwrap_err();
        assert_eq!(e.path, "injection.bed.number");
        assert!(
            e.to_string().contains("expected a whole number >= 0"),
            "{e}"
        );
        let e = read_injector(&json!({"type": "sphere"}), "injection.bed", &src).unwrap_err();
        assert_eq!(
            e.to_string(),
            "constant/demProperties: injection.bed.type: unknown type 'sphere'; valid: (box file)"
        );
        let e = read_injector(&json!({"file": "x"}), "injection.f", &src).unwrap_err();
        assert_eq!(e.path, "injection.f.type");
    }
}
