//! Typed settings of a scene (`constant/demProperties`) and their errors.
//!
//! The adapter reads the dictionary with OpenFOAM's own parser and hands it
//! over as a JSON tree plus a map from entry path to line number; here it is
//! deserialized with serde (`deny_unknown_fields`), so an unknown, missing or
//! out-of-range entry is an error naming the file, the line and the entry.

use serde::Deserialize;

mod allowed;
mod choice;
mod error;
mod gas;
mod settings;
mod source;

pub use allowed::{Allowed, Limit};
pub(crate) use choice::choice;
pub use error::{ConfigError, ConfigErrorKind};
pub use gas::{DragModel, GasSettings, VoidFractionMethod};
pub use settings::{
    BoxInjector, DemProperties, FileInjector, Injector, ParticleSettings, SolutionSettings,
};
pub use source::DictSource;

/// An OpenFOAM switch (`yes`/`no`, `on`/`off`, `true`/`false`, `y`/`n`),
/// which reaches the engine as a word, or a JSON boolean. For
/// `#[serde(deserialize_with = "crate::config::switch")]`.
pub fn switch<'de, D: serde::Deserializer<'de>>(d: D) -> Result<bool, D::Error> {
    use serde::de::{Error, Unexpected};
    match serde_json::Value::deserialize(d)? {
        serde_json::Value::Bool(b) => Ok(b),
        serde_json::Value::String(s) => match s.as_str() {
            "yes" | "on" | "true" | "y" | "t" => Ok(true),
            "no" | "off" | "false" | "n" | "f" | "none" => Ok(false),
            _ => Err(D::Error::invalid_value(
                Unexpected::Str(&s),
                &"a switch: yes, no, on, off, true or false",
            )),
        },
        other => Err(D::Error::invalid_type(
            Unexpected::Other(&other.to_string()),
            &"a switch: yes, no, on, off, true or false",
        )),
    }
}
