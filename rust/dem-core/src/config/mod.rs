//! Typed settings of a scene (`constant/demProperties`) and their errors.
//!
//! The adapter reads the dictionary with OpenFOAM's own parser and hands it
//! over as a JSON tree plus a map from entry path to line number; here it is
//! deserialized with serde (`deny_unknown_fields`), so an unknown, missing or
//! out-of-range entry is an error naming the file, the line and the entry.

mod error;
mod settings;
mod source;

pub use error::{ConfigError, ConfigErrorKind};
pub use settings::{
    BoxInjector, DemProperties, FileInjector, Injector, SolutionSettings, WallSettings,
};
pub use source::DictSource;
