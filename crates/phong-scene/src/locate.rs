//! Finding lines in a scene file: from a byte offset (what toml's errors carry) to a 1-based
//! line and column, from a key path (`light[1].attenuation`) to the span `toml_edit` recorded for
//! it, and back from an offset to the key path it falls in.
//!
//! The file is parsed twice: once by `toml_edit` here, which keeps every span (and reports
//! syntax errors), and once by `toml`'s serde deserializer into [`crate::format`]. Keeping the
//! spans apart from the serde structs keeps those structs plain.

use crate::errors::{Location, SceneError};
use std::ops::Range;
use toml_edit::{Document, Item, Table, TableLike, Value};

/// One step of a key path: a key, or an index into an array (of tables).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Seg {
    /// A key of a table.
    Key(String),
    /// An element of an array or an array of tables, 0-based.
    Index(usize),
}

/// A key path from the document root.
pub(crate) type KeyPath = Vec<Seg>;

/// `[Key(a), Index(i), Key(b)]` from `("a", i, "b")`, the shape of most paths here.
pub(crate) fn path_in(table: &str, index: usize, key: &str) -> KeyPath {
    vec![
        Seg::Key(table.into()),
        Seg::Index(index),
        Seg::Key(key.into()),
    ]
}

/// `[Key(a), Key(b), …]`.
pub(crate) fn keys(parts: &[&str]) -> KeyPath {
    parts.iter().map(|k| Seg::Key((*k).into())).collect()
}

/// The scene text with its spans.
pub(crate) struct Source<'t> {
    /// The file as the user named it, for messages.
    pub name: String,
    /// The text.
    text: &'t str,
    /// The parsed document, spans intact.
    doc: Document<&'t str>,
    /// Byte offset of the start of each line.
    line_starts: Vec<usize>,
}

/// A node of the document: items hold tables, arrays of tables and values.
#[derive(Clone, Copy)]
enum Node<'a> {
    Item(&'a Item),
    Table(&'a Table),
    Value(&'a Value),
}

impl<'a> Node<'a> {
    fn span(self) -> Option<Range<usize>> {
        match self {
            Node::Item(i) => i.span(),
            Node::Table(t) => t.span(),
            Node::Value(v) => v.span(),
        }
    }

    fn table_like(self) -> Option<&'a dyn TableLike> {
        match self {
            Node::Item(i) => i.as_table_like(),
            Node::Table(t) => Some(t),
            Node::Value(v) => v.as_inline_table().map(|t| t as &dyn TableLike),
        }
    }

    /// The child at `seg`, with the span of its key where it has one.
    fn child(self, seg: &Seg) -> Option<(Option<Range<usize>>, Node<'a>)> {
        match seg {
            Seg::Key(k) => {
                let (key, item) = self.table_like()?.get_key_value(k)?;
                Some((key.span(), Node::Item(item)))
            }
            Seg::Index(i) => match self {
                Node::Item(Item::ArrayOfTables(a)) => a.get(*i).map(|t| (None, Node::Table(t))),
                Node::Item(Item::Value(Value::Array(a))) | Node::Value(Value::Array(a)) => {
                    a.get(*i).map(|v| (None, Node::Value(v)))
                }
                _ => None,
            },
        }
    }
}

/// Whether `offset` falls in `span` (an empty span counts at its start).
fn contains(span: &Option<Range<usize>>, offset: usize) -> bool {
    span.as_ref()
        .is_some_and(|s| s.start <= offset && offset < s.end.max(s.start + 1))
}

impl<'t> Source<'t> {
    /// Parses `text` for its spans; a syntax error becomes [`SceneError::Syntax`].
    pub fn parse(name: &str, text: &'t str) -> Result<Self, SceneError> {
        let line_starts: Vec<usize> = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        match Document::parse(text) {
            Ok(doc) => Ok(Source {
                name: name.to_owned(),
                text,
                doc,
                line_starts,
            }),
            Err(e) => {
                let span = e.span().unwrap_or(0..0);
                // toml_edit's message may run over several lines; the first is the gist.
                let mut gist = e.message().lines().next().unwrap_or("").trim().to_owned();
                if gist == "duplicate key" {
                    if let Some(key) = text.get(span.clone()) {
                        gist = format!("duplicate key `{key}`: a key may be set once per table");
                    }
                }
                Err(SceneError::Syntax {
                    location: offset_location(name, text, &line_starts, span.start),
                    message: format!("invalid TOML: {gist}"),
                })
            }
        }
    }

    /// The 1-based line and column of a byte offset.
    pub fn location(&self, offset: usize) -> Location {
        offset_location(&self.name, self.text, &self.line_starts, offset)
    }

    /// Walks `path` as far as it exists; returns the spans of the deepest key and node reached
    /// and whether the whole path was found.
    fn walk(&self, path: &[Seg]) -> (Option<Range<usize>>, Option<Range<usize>>, bool) {
        let mut node = Node::Item(self.doc.as_item());
        let (mut key_span, mut node_span) = (None, None);
        for seg in path {
            match node.child(seg) {
                Some((k, child)) => {
                    node = child;
                    if k.is_some() {
                        key_span = k;
                    }
                    if let Some(s) = child.span() {
                        node_span = Some(s);
                    }
                }
                None => return (key_span, node_span, false),
            }
        }
        (key_span, node_span, true)
    }

    /// Where the value at `path` is; if it is absent, where its table is; else the file.
    pub fn value_location(&self, path: &[Seg]) -> Location {
        let (key, node, _) = self.walk(path);
        let span = node.or(key);
        self.span_location(span)
    }

    /// Where the key at `path` is written; if it is absent, where its table is.
    pub fn key_location(&self, path: &[Seg]) -> Location {
        let (key, node, found) = self.walk(path);
        let span = if found { key.or(node) } else { node.or(key) };
        self.span_location(span)
    }

    fn span_location(&self, span: Option<Range<usize>>) -> Location {
        match span {
            Some(s) => self.location(s.start),
            None => Location::file(self.name.clone()),
        }
    }

    /// The key path a byte offset falls in, or `None` outside every key and table.
    pub fn path_at(&self, offset: usize) -> Option<KeyPath> {
        let mut path = Vec::new();
        find(Node::Item(self.doc.as_item()), offset, &mut path).then_some(path)
    }

    /// The keys of a top-level table in the order the file first writes them.
    pub fn table_order(&self, table: &str) -> Vec<String> {
        self.doc
            .get(table)
            .and_then(Item::as_table_like)
            .map(|t| t.iter().map(|(k, _)| k.to_owned()).collect())
            .unwrap_or_default()
    }
}

/// The 1-based line and column of byte `offset` in `text` (columns count characters).
fn offset_location(name: &str, text: &str, line_starts: &[usize], offset: usize) -> Location {
    let offset = offset.min(text.len());
    let line = line_starts.partition_point(|&s| s <= offset).max(1);
    let start = line_starts[line - 1];
    let column = match text.get(start..offset) {
        Some(s) => s.chars().count() + 1,
        None => offset - start + 1,
    };
    Location {
        file: name.to_owned(),
        line: Some(crate::errors::count(line)),
        column: Some(crate::errors::count(column)),
    }
}

/// Depth-first search for the key or table whose span holds `offset`; pushes its path.
fn find(node: Node<'_>, offset: usize, path: &mut KeyPath) -> bool {
    if let Node::Value(Value::Array(a)) = node {
        for (i, v) in a.iter().enumerate() {
            if v.is_inline_table() && contains(&v.span(), offset) {
                path.push(Seg::Index(i));
                find(Node::Value(v), offset, path);
                return true;
            }
        }
        return false;
    }
    let Some(table) = node.table_like() else {
        return false;
    };
    for (k, item) in table.iter() {
        path.push(Seg::Key(k.to_owned()));
        if contains(&table.key(k).and_then(|key| key.span()), offset) {
            return true;
        }
        let hit = match item {
            Item::Value(v) if contains(&v.span(), offset) => {
                // Inside an inline table or an array of them, go deeper; else this key.
                find(Node::Value(v), offset, path);
                true
            }
            Item::Table(t) => contains(&t.span(), offset) || find(Node::Table(t), offset, path),
            Item::ArrayOfTables(a) => a.iter().enumerate().any(|(i, t)| {
                path.push(Seg::Index(i));
                let hit = contains(&t.span(), offset) || find(Node::Table(t), offset, path);
                if !hit {
                    path.pop();
                }
                hit
            }),
            _ => false,
        };
        if hit {
            return true;
        }
        path.pop();
    }
    false
}

/// Whether a key can be written bare in TOML (else it is quoted in messages).
fn is_bare(key: &str) -> bool {
    !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// The table a path is in (`[[light]] #2`, `[material.red]`, `[render]`; empty at the top
/// level) and the rest of the path as a dotted key. Array entries are numbered from 1.
pub(crate) fn describe(path: &[Seg]) -> (String, String) {
    let key_of = |rest: &[Seg]| {
        // Array positions are in the table's name (`[[light]] #2`), not in the key.
        rest.iter()
            .filter_map(|s| match s {
                Seg::Key(k) if is_bare(k) => Some(k.clone()),
                Seg::Key(k) => Some(format!("{k:?}")),
                Seg::Index(_) => None,
            })
            .collect::<Vec<_>>()
            .join(".")
    };
    match path {
        [Seg::Key(t), Seg::Index(i), rest @ ..] if t == "light" || t == "object" => {
            (format!("[[{t}]] #{}", i + 1), key_of(rest))
        }
        [Seg::Key(t), Seg::Key(name), rest @ ..] if t == "material" => {
            let name = if is_bare(name) {
                name.clone()
            } else {
                format!("{name:?}")
            };
            (format!("[material.{name}]"), key_of(rest))
        }
        [Seg::Key(t), rest @ ..] if !rest.is_empty() && (t == "camera" || t == "render") => {
            (format!("[{t}]"), key_of(rest))
        }
        _ => (String::new(), key_of(path)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str =
        "[render]\nwidth = 10\n\n[[light]]\ntype = \"point\"\n\n[[light]]\ncolr = 1\n";

    /// Line and column are 1-based; the column counts characters.
    #[test]
    fn offsets_to_lines() {
        let s = Source::parse("s.toml", TEXT).unwrap();
        let l = s.location(TEXT.find("width").unwrap() + 8);
        assert_eq!((l.line, l.column), (Some(2), Some(9)));
    }

    /// The second `[[light]]`'s key is found by path and back again by offset.
    #[test]
    fn path_round_trip() {
        let s = Source::parse("s.toml", TEXT).unwrap();
        let path = path_in("light", 1, "colr");
        let l = s.key_location(&path);
        assert_eq!((l.line, l.column), (Some(8), Some(1)));
        let offset = TEXT.find("colr").unwrap();
        assert_eq!(s.path_at(offset), Some(path.clone()));
        assert_eq!(
            describe(&path),
            ("[[light]] #2".to_string(), "colr".to_string())
        );
    }

    /// A syntax error names its line.
    #[test]
    fn syntax_error_has_a_line() {
        let e = Source::parse("s.toml", "a = 1\nb = [1,\n").err().unwrap();
        let loc = e.location().unwrap();
        assert_eq!(loc.file, "s.toml");
        assert!(loc.line.is_some_and(|l| l >= 2), "{e}");
    }
}
