//! Where settings come from: the file name and the line of every entry.

use super::error::{ConfigError, ConfigErrorKind};
use serde::de::DeserializeOwned;
use serde_json::Value;
use std::collections::BTreeMap;

/// The origin of a settings tree: its file and the line of each entry path.
#[derive(Clone, Debug, Default)]
pub struct DictSource {
    /// File name relative to the case (`constant/demProperties`).
    pub file: String,
    /// Line of each dotted entry path, as the adapter found it.
    pub lines: BTreeMap<String, u32>,
}

impl DictSource {
    /// A source without line information (settings built in Rust).
    pub fn unnamed(file: &str) -> Self {
        Self {
            file: file.to_string(),
            lines: BTreeMap::new(),
        }
    }

    /// Source with the adapter's `{"path": line, ...}` map.
    pub fn with_lines_json(file: &str, lines_json: &str) -> Result<Self, ConfigError> {
        let lines = if lines_json.trim().is_empty() {
            BTreeMap::new()
        } else {
            serde_json::from_str(lines_json).map_err(|e| ConfigError {
                file: file.to_string(),
                line: None,
                path: String::new(),
                kind: ConfigErrorKind::Syntax(format!("bad line map from the adapter: {e}")),
            })?
        };
        Ok(Self {
            file: file.to_string(),
            lines,
        })
    }

    /// Line of `path`, or of its nearest enclosing entry that has one.
    pub fn line_of(&self, path: &str) -> Option<u32> {
        let mut p = path;
        loop {
            if let Some(l) = self.lines.get(p) {
                return Some(*l);
            }
            match p.rfind('.') {
                Some(i) => p = &p[..i],
                None => return None,
            }
        }
    }

    /// An error about entry `path`.
    pub fn error(&self, path: &str, kind: ConfigErrorKind) -> ConfigError {
        ConfigError {
            file: self.file.clone(),
            line: self.line_of(path),
            path: path.to_string(),
            kind,
        }
    }

    /// A bad-value error about entry `path`.
    pub fn bad_value(&self, path: &str, message: impl Into<String>) -> ConfigError {
        self.error(path, ConfigErrorKind::BadValue(message.into()))
    }

    /// Deserialize the subtree `value`, found at `path`, into `T`; serde's
    /// errors are turned into errors naming the entry.
    pub fn parse<T: DeserializeOwned>(&self, value: &Value, path: &str) -> Result<T, ConfigError> {
        serde_path_to_error::deserialize(value).map_err(|e| {
            let inner = e.path().to_string();
            let full = join(path, if inner == "." { "" } else { &inner });
            self.error_from_serde(&full, &e.into_inner().to_string())
        })
    }

    /// Split a dictionary with a `type` entry (an injector, a wall motion):
    /// the type word, and the other entries as a tree. `example` completes
    /// the message when `value` is not a dictionary (`{ type box; ... }`).
    pub fn split_type(
        &self,
        value: &Value,
        path: &str,
        example: &str,
    ) -> Result<(String, Value), ConfigError> {
        let mut dict = value
            .as_object()
            .cloned()
            .ok_or_else(|| self.bad_value(path, format!("must be a dictionary {example}")))?;
        let kind = self.word(value, "type", path)?.to_string();
        dict.remove("type");
        Ok((kind, Value::Object(dict)))
    }

    /// Turn one of serde's messages into an error naming the entry.
    fn error_from_serde(&self, path: &str, message: &str) -> ConfigError {
        // serde says "missing field `x`" and "unknown field `x`, expected one of `a`, `b`"
        // (or "expected `a` or `b`"): the valid names are every other back-quoted word.
        if let Some(rest) = message.strip_prefix("missing field `") {
            let name = rest.split('`').next().unwrap_or_default();
            return self.error(&join(path, name), ConfigErrorKind::MissingEntry);
        }
        if let Some(rest) = message.strip_prefix("unknown field `") {
            let name = rest.split('`').next().unwrap_or_default();
            let valid = rest
                .split('`')
                .skip(2)
                .step_by(2)
                .map(str::to_string)
                .collect();
            // the path already ends with the unknown name
            let full = if path.ends_with(name) {
                path.to_string()
            } else {
                join(path, name)
            };
            return self.error(&full, ConfigErrorKind::UnknownEntry { valid });
        }
        if let Some(rest) = message.strip_prefix("unknown variant `") {
            let name = rest.split('`').next().unwrap_or_default().to_string();
            let valid = rest
                .split('`')
                .skip(2)
                .step_by(2)
                .map(str::to_string)
                .collect();
            return self.error(path, ConfigErrorKind::UnknownModel { name, valid });
        }
        let mut message = message.replace("invalid type", "wrong kind of value");
        for (rust, user) in [
            ("expected f64", "expected a number"),
            ("expected usize", "expected a whole number >= 0"),
            ("expected u64", "expected a whole number >= 0"),
            ("expected u32", "expected a whole number >= 0"),
            ("expected an array of length 3", "expected a vector (x y z)"),
            ("sequence", "list"),
            ("map", "dictionary"),
        ] {
            message = message.replace(rust, user);
        }
        self.error(path, ConfigErrorKind::BadValue(message))
    }
}

/// `a.b` from `a` and `b`, without a stray dot when either is empty.
pub(crate) fn join(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}.{b}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize, Debug)]
    #[serde(rename_all = "camelCase", deny_unknown_fields)]
    #[allow(dead_code)]
    struct Coeffs {
        stiffness: f64,
        restitution: f64,
    }

    fn src() -> DictSource {
        DictSource::with_lines_json(
            "constant/demProperties",
            r#"{"collision": 20, "collision.coeffs": 22, "collision.coeffs.stifness": 23}"#,
        )
        .expect("line map")
    }

    #[test]
    fn missing_entry_names_path_and_parent_line() {
        let v: Value = serde_json::json!({"stiffness": 1.0});
        let e = src().parse::<Coeffs>(&v, "collision.coeffs").unwrap_err();
        assert_eq!(e.path, "collision.coeffs.restitution");
        assert_eq!(e.line, Some(22));
        assert_eq!(e.kind, ConfigErrorKind::MissingEntry);
    }

    #[test]
    fn misspelled_entry_lists_valid_names() {
        let v: Value = serde_json::json!({"stifness": 1.0, "restitution": 0.5});
        let e = src().parse::<Coeffs>(&v, "collision.coeffs").unwrap_err();
        assert_eq!(e.path, "collision.coeffs.stifness");
        assert_eq!(e.line, Some(23));
        assert_eq!(
            e.kind,
            ConfigErrorKind::UnknownEntry {
                valid: vec!["stiffness".into(), "restitution".into()]
            }
        );
    }

    #[test]
    fn wrong_type_names_the_entry() {
        let v: Value = serde_json::json!({"stiffness": "soft", "restitution": 0.5});
        let e = src().parse::<Coeffs>(&v, "collision.coeffs").unwrap_err();
        assert_eq!(e.path, "collision.coeffs.stiffness");
        assert!(e.to_string().contains("wrong kind of value"), "{e}");
    }
}
