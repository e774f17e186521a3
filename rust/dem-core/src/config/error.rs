//! Errors in a scene's settings, worded like OpenFOAM's own.

use std::fmt;

/// What is wrong with an entry.
#[derive(Clone, Debug, PartialEq)]
pub enum ConfigErrorKind {
    /// The file could not be read.
    Io(String),
    /// The file or tree could not be parsed.
    Syntax(String),
    /// A required entry is absent.
    MissingEntry,
    /// An entry that no model reads.
    UnknownEntry { valid: Vec<String> },
    /// An entry with a value outside what is allowed.
    BadValue(String),
    /// A model name that is not in the registry.
    UnknownModel { name: String, valid: Vec<String> },
}

/// An error in a settings file: the file (case-relative), the line where the
/// adapter found the entry, the entry path (`collision.contactModel`) and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    /// File the entry comes from, relative to the case (`constant/demProperties`).
    pub file: String,
    /// Line of the entry in that file, when known.
    pub line: Option<u32>,
    /// Dotted path of the entry.
    pub path: String,
    /// What is wrong.
    pub kind: ConfigErrorKind,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        if !self.path.is_empty() {
            write!(f, ": {}", self.path)?;
        }
        match &self.kind {
            ConfigErrorKind::Io(m) => write!(f, ": cannot read: {m}"),
            ConfigErrorKind::Syntax(m) => write!(f, ": {m}"),
            ConfigErrorKind::MissingEntry => write!(f, ": missing entry"),
            ConfigErrorKind::UnknownEntry { valid } => {
                write!(f, ": unknown entry; valid here: ({})", valid.join(" "))
            }
            ConfigErrorKind::BadValue(m) => write!(f, ": {m}"),
            ConfigErrorKind::UnknownModel { name, valid } => {
                write!(f, ": unknown type '{name}'; valid: ({})", valid.join(" "))
            }
        }
    }
}

impl std::error::Error for ConfigError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_reads_like_openfoam() {
        let e = ConfigError {
            file: "constant/demProperties".into(),
            line: Some(31),
            path: "collision.contactModel".into(),
            kind: ConfigErrorKind::UnknownModel {
                name: "hertz".into(),
                valid: vec!["hertzMindlin".into(), "linearSpringDashpot".into()],
            },
        };
        assert_eq!(
            e.to_string(),
            "constant/demProperties:31: collision.contactModel: unknown type 'hertz'; \
             valid: (hertzMindlin linearSpringDashpot)"
        );
    }
}
