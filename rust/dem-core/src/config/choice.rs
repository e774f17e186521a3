//! Run-time choices: a word of the dictionary picks a model.
//!
//! Two kinds. A choice with no coefficients of its own (the drag law, the
//! wall method) is a [`choice!`] enum: serde reads it, and an unknown word is
//! refused with the list of valid ones. A choice that builds a model from the
//! rest of its dictionary (a contact law from `<name>Coeffs`, an injector from
//! its `type`) is a table of constructors in [`crate::models`], looked up by
//! [`DictSource::select`].

use super::{ConfigError, ConfigErrorKind, DictSource};
use serde_json::Value;

/// An enum of named choices, read from the dictionary by its words: each
/// variant is written `Variant = "word"`; `name()` gives a variant's word
/// back (for the log and the adapter).
macro_rules! choice {
    (
        $(#[$meta:meta])*
        pub enum $name:ident {
            $( $(#[$vmeta:meta])* $variant:ident = $word:literal, )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
        pub enum $name {
            $( $(#[$vmeta])* #[serde(rename = $word)] $variant, )+
        }

        impl $name {
            /// The dictionary word of this choice.
            pub fn name(self) -> &'static str {
                match self {
                    $( Self::$variant => $word, )+
                }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}
pub(crate) use choice;

impl DictSource {
    /// The entry of `table` named `name`, which entry `path` gave; otherwise
    /// an error listing every name of the table.
    pub fn select<T: Copy>(
        &self,
        table: &[(&str, T)],
        name: &str,
        path: &str,
    ) -> Result<T, ConfigError> {
        table
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                self.error(
                    path,
                    ConfigErrorKind::UnknownModel {
                        name: name.to_string(),
                        valid: table.iter().map(|(n, _)| n.to_string()).collect(),
                    },
                )
            })
    }

    /// The word of entry `key` of the dictionary `dict`, found at `path`.
    pub fn word<'a>(&self, dict: &'a Value, key: &str, path: &str) -> Result<&'a str, ConfigError> {
        let entry = super::source::join(path, key);
        match dict.get(key) {
            Some(Value::String(s)) => Ok(s),
            Some(_) => Err(self.bad_value(&entry, "must be a word")),
            None => Err(self.error(&entry, ConfigErrorKind::MissingEntry)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    choice! {
        /// A test choice.
        pub enum Colour {
            /// Red.
            Red = "red",
            /// Dark blue.
            DarkBlue = "darkBlue",
        }
    }

    #[test]
    fn a_choice_reads_its_words_and_refuses_others() {
        let src = DictSource::unnamed("constant/demProperties");
        let c: Colour = src.parse(&serde_json::json!("darkBlue"), "colour").unwrap();
        assert_eq!(c, Colour::DarkBlue);
        assert_eq!(c.name(), "darkBlue");
        let e = src
            .parse::<Colour>(&serde_json::json!("blue"), "colour")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "constant/demProperties: colour: unknown type 'blue'; valid: (red darkBlue)"
        );
    }

    #[test]
    fn select_lists_the_table_when_the_name_is_unknown() {
        let src = DictSource::unnamed("constant/demProperties");
        let table = [("box", 1), ("file", 2)];
        assert_eq!(src.select(&table, "file", "injection.a.type"), Ok(2));
        let e = src.select(&table, "cone", "injection.a.type").unwrap_err();
        assert_eq!(
            e.to_string(),
            "constant/demProperties: injection.a.type: unknown type 'cone'; valid: (box file)"
        );
        let dict = serde_json::json!({"type": 3});
        let e = src.word(&dict, "type", "injection.a").unwrap_err();
        assert_eq!(e.path, "injection.a.type");
    }
}
