//! What goes wrong while loading, and what looks wrong: [`SceneError`] (the scene cannot be
//! used), [`Warning`] (it can, but probably not as meant), and the [`Location`] both carry.
//!
//! Every message names the file, the 1-based line and column where known, the table and key,
//! and says what would be valid:
//!
//! ```text
//! scene.toml:14:1: [[light]] #2 key `colr`: unknown key; expected one of type, color, intensity, …
//! scene.toml:22:10: [[object]] #1 key `radius`: must be a positive finite number, got -1
//! ```
//!
//! Display strings carry no leading `error:`; the CLI adds it.

use phong_model::LimitError;
use std::fmt;
use thiserror::Error;

/// A place in a file: the file as the user named it, and the 1-based line and column where known.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file, as given (relative paths stay relative).
    pub file: String,
    /// 1-based line, if known.
    pub line: Option<u32>,
    /// 1-based column (in characters), if known; only set together with `line`.
    pub column: Option<u32>,
}

impl Location {
    /// A whole file, no line.
    pub fn file(file: impl Into<String>) -> Self {
        Location {
            file: file.into(),
            line: None,
            column: None,
        }
    }

    /// A line of a file, no column.
    pub fn line(file: impl Into<String>, line: u32) -> Self {
        Location {
            file: file.into(),
            line: Some(line),
            column: None,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "{}:{l}:{c}", self.file),
            (Some(l), None) => write!(f, "{}:{l}", self.file),
            _ => f.write_str(&self.file),
        }
    }
}

/// Why a scene or model could not be loaded. Sorted by who is at fault: the file system, the
/// text, a value, a limit, a model file, the file type.
#[derive(Debug, Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {cause}")]
    Io {
        /// The file, as given.
        file: String,
        /// What the operating system said (in the message, not a `#[source]`, so that error
        /// chains do not print it twice).
        cause: std::io::Error,
    },
    /// The text is not UTF-8 or not TOML at all.
    #[error("{location}: {message}")]
    Syntax {
        /// Where parsing stopped.
        location: Location,
        /// What is wrong and what would be valid.
        message: String,
    },
    /// A key of the scene file is unknown, missing, of the wrong type or out of range, or names
    /// something (a material, a file) that does not exist.
    #[error("{location}: {}{message}", place(.context, .key))]
    Invalid {
        /// The key's line and column (of its value where the value is at fault).
        location: Location,
        /// The table: `[[light]] #2`, `[material.red]`, `[render]`, or empty for the top level.
        context: String,
        /// The key, dotted if nested.
        key: String,
        /// What is wrong and what would be valid.
        message: String,
    },
    /// The scene asks for more than the [`phong_model::Limits`] allow.
    #[error("{location}: {}{limit}", place(.context, .key))]
    Limit {
        /// The key that asks for too much.
        location: Location,
        /// The table, as for [`SceneError::Invalid`] (empty for a model file).
        context: String,
        /// The key (empty for a model file).
        key: String,
        /// The limit exceeded (boxed: it is large, and errors travel in every `Result`). Not a
        /// `#[source]`: the message above already includes it, and error chains would repeat it.
        limit: Box<LimitError>,
    },
    /// An OBJ, MTL or texture file is broken beyond repair.
    #[error("{location}: {message}")]
    Model {
        /// The model file and the line, where known.
        location: Location,
        /// What is wrong and what would be valid.
        message: String,
    },
    /// The file type is not one this crate loads.
    #[error("{file}: unsupported file type {found}; expected a .toml scene or an .obj model")]
    Unsupported {
        /// The file, as given.
        file: String,
        /// The extension found (`".gltf"`, or `"(no extension)"`).
        found: String,
    },
}

impl SceneError {
    /// The location of the error, where it has one.
    pub fn location(&self) -> Option<&Location> {
        match self {
            SceneError::Syntax { location, .. }
            | SceneError::Invalid { location, .. }
            | SceneError::Limit { location, .. }
            | SceneError::Model { location, .. } => Some(location),
            SceneError::Io { .. } | SceneError::Unsupported { .. } => None,
        }
    }

    /// The key at fault, for [`SceneError::Invalid`] and [`SceneError::Limit`].
    pub fn key(&self) -> Option<&str> {
        match self {
            SceneError::Invalid { key, .. } | SceneError::Limit { key, .. } if !key.is_empty() => {
                Some(key)
            }
            _ => None,
        }
    }
}

/// A line or column count as stored in a [`Location`] (saturating: no file has 4 G lines).
pub(crate) fn count(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

/// `"[[light]] #2 key `colr`: "`, `"top-level key `lihgt`: "`, or empty without a key.
pub(crate) fn place(context: &str, key: &str) -> String {
    match (context.is_empty(), key.is_empty()) {
        (true, true) => String::new(),
        (false, true) => format!("{context}: "),
        (true, false) => format!("top-level key `{key}`: "),
        (false, false) => format!("{context} key `{key}`: "),
    }
}

/// Something that loads but is probably a mistake, with where it is and what to change.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// `file:line:col: table key` where known, else as much of it as is known.
    pub location: String,
    /// What looks wrong and what to change.
    pub message: String,
}

impl Warning {
    /// A warning at `location`.
    pub fn new(location: impl Into<String>, message: impl Into<String>) -> Self {
        Warning {
            location: location.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The example of the brief: file, line, column, table, key, message, in that order.
    #[test]
    fn invalid_display_has_every_part() {
        let e = SceneError::Invalid {
            location: Location {
                file: "scene.toml".into(),
                line: Some(22),
                column: Some(10),
            },
            context: "[[object]] #1".into(),
            key: "radius".into(),
            message: "must be a positive finite number, got -1".into(),
        };
        assert_eq!(
            e.to_string(),
            "scene.toml:22:10: [[object]] #1 key `radius`: must be a positive finite number, got -1"
        );
    }

    /// A top-level key reads "top-level key".
    #[test]
    fn top_level_place() {
        assert_eq!(place("", "lihgt"), "top-level key `lihgt`: ");
        assert_eq!(place("", ""), "");
    }
}
