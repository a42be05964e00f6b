//! From TOML text to [`SceneFile`], with serde's errors reworded into the project's form: the
//! byte span toml reports becomes a line and column, the key path around it becomes the table
//! and key, and serde's phrasing ("invalid type: integer `1`, expected f32") becomes one that
//! says what would be valid ("wrong type: got integer `1`; expected a number").

use crate::errors::{Location, SceneError};
use crate::format::SceneFile;
use crate::locate::{describe, Source};

/// The top-level keys a scene file takes, for the message about an unknown one.
const TOP_LEVEL_KEYS: &str = "camera, render, light, material, object";
/// The light types, for messages.
pub(crate) const LIGHT_TYPES: &str = "ambient, point, directional, spot";
/// The object types, for messages.
pub(crate) const OBJECT_TYPES: &str = "sphere, plane, mesh";

/// Deserializes the scene text; `source` is the same text parsed for its spans.
pub(crate) fn scene_file(source: &Source<'_>, text: &str) -> Result<SceneFile, SceneError> {
    toml::from_str::<SceneFile>(text).map_err(|e| translate(source, &e))
}

/// Turns one toml/serde error into a [`SceneError`] that names the line, table and key.
fn translate(source: &Source<'_>, e: &toml::de::Error) -> SceneError {
    let Some(span) = e.span() else {
        return SceneError::Syntax {
            location: Location::file(source.name.clone()),
            message: reword(e.message(), "", "").1,
        };
    };
    let location = source.location(span.start);
    let path = source.path_at(span.start).unwrap_or_default();
    let (context, key) = describe(&path);
    let (missing, message) = reword(e.message(), &context, &key);
    let key = match missing {
        Some(m) if key.is_empty() => m,
        Some(m) => format!("{key}.{m}"),
        None => key,
    };
    SceneError::Invalid {
        location,
        context,
        key,
        message,
    }
}

/// Rewords a serde message for a key of `context`. Returns the name of a missing key, if the
/// message is about one (serde points at the table then, not at a key).
fn reword(message: &str, context: &str, key: &str) -> (Option<String>, String) {
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let expected = rest.split_once(", expected ").map_or("", |(_, e)| e);
        let valid = if context.is_empty() && !key.contains('.') {
            TOP_LEVEL_KEYS.to_owned()
        } else {
            plain(expected.trim_start_matches("one of "))
        };
        return (None, format!("unknown key; expected one of {valid}"));
    }
    if let Some(rest) = message.strip_prefix("unknown variant `") {
        let (value, expected) = rest.split_once("`, expected ").unwrap_or((rest, ""));
        // serde writes "one of `a`, `b`, `c`" for three or more, "`a` or `b`" for two.
        let expected = match expected.strip_prefix("one of ") {
            Some(list) => format!("one of {}", plain(list)),
            None => plain(expected),
        };
        let what = match (key, context) {
            ("type", c) if c.starts_with("[[light]]") => "unknown light type",
            ("type", c) if c.starts_with("[[object]]") => "unknown object type",
            _ => "unknown value",
        };
        return (None, format!("{what} `{value}`; expected {expected}"));
    }
    if let Some(rest) = message.strip_prefix("missing field `") {
        let field = rest.trim_end_matches('`').to_owned();
        let valid = if field == "type" && context.starts_with("[[light]]") {
            format!("; add `type = ` one of {LIGHT_TYPES}")
        } else if field == "type" && context.starts_with("[[object]]") {
            format!("; add `type = ` one of {OBJECT_TYPES}")
        } else {
            String::new()
        };
        return (Some(field), format!("required key is missing{valid}"));
    }
    for (prefix, verb) in [
        ("invalid type: ", "wrong type"),
        ("invalid value: ", "invalid value"),
    ] {
        if let Some(rest) = message.strip_prefix(prefix) {
            if let Some(i) = rest.rfind(", expected ") {
                let (got, expected) = (&rest[..i], &rest[i + ", expected ".len()..]);
                return (
                    None,
                    format!(
                        "{verb}: got {}; expected {}",
                        unexpected_name(got),
                        expected_name(expected)
                    ),
                );
            }
        }
    }
    if let Some(rest) = message.strip_prefix("invalid length ") {
        if let Some((n, expected)) = rest.split_once(", expected ") {
            return (
                None,
                format!("has {n} elements; expected {}", expected_name(expected)),
            );
        }
    }
    (None, message.to_owned())
}

/// serde's name for what it expected, in words.
fn expected_name(expected: &str) -> String {
    match expected {
        "f32" | "f64" => "a number".into(),
        "u32" => "a whole number from 0 to 4294967295".into(),
        "a boolean" => "true or false".into(),
        "a sequence" => "an array".into(),
        "map" | "a map" => "a table".into(),
        e if e.starts_with("struct ") => "a table".into(),
        e => plain(e),
    }
}

/// serde's name for what it found, in words.
fn unexpected_name(got: &str) -> &str {
    match got {
        "sequence" => "an array",
        "map" => "a table",
        g => g,
    }
}

/// serde's list of names with the backticks removed: "`a`, `b`" → "a, b".
fn plain(list: &str) -> String {
    list.replace('`', "")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An unknown key lists the valid ones without backticks.
    #[test]
    fn unknown_key_lists_valid_keys() {
        let (_, m) = reword(
            "unknown field `colr`, expected one of `type`, `color`",
            "[[light]] #1",
            "colr",
        );
        assert_eq!(m, "unknown key; expected one of type, color");
    }

    /// A wrong type says what was expected, in words.
    #[test]
    fn wrong_type_in_words() {
        let (_, m) = reword(
            "invalid type: string \"a\", expected f32",
            "[[light]] #1",
            "x",
        );
        assert_eq!(m, "wrong type: got string \"a\"; expected a number");
    }

    /// A missing key is reported as the key itself.
    #[test]
    fn missing_key_is_the_key() {
        let (k, m) = reword("missing field `type`", "[[object]] #3", "");
        assert_eq!(k.as_deref(), Some("type"));
        assert!(m.contains("sphere, plane, mesh"), "{m}");
    }
}
