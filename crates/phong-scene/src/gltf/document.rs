//! The bytes of a `.gltf` or `.glb` into a checked [`gltf::Document`] and its buffers.
//!
//! The `gltf` crate's validation is run by hand (not by `Gltf::from_slice`) so that three
//! things the glTF 2.0 specification allows, and the crate 1.4 refuses, can be let through:
//! an accessor without `bufferView` (it reads as zeros, then `sparse`; [`super::accessor`]), a
//! texture without `source` (an extension would supply the image: the map is left out with a
//! warning; [`super::images`]) and a light of a type this crate does not know (skipped with a
//! warning). Every other validation error still refuses the file, so every index the crate's
//! wrappers follow unchecked has been checked. JSON that the crate's schema cannot read but a
//! light repair can ([`super::repair`]) is read repaired, with a warning.
//!
//! Buffers are read here too, but a buffer that cannot be had is an error only when an
//! accessor or image reads it ([`super::accessor::view_bytes`]): a file may declare buffers it
//! never uses (a placeholder without `uri`, an unreachable `http:` one).

use super::accessor::Buffer;
use super::repair;
use gltf::json::{self, validation::Validate};
use std::borrow::Cow;
use std::path::Path;

/// The size of a GLB header: magic, version, length.
const GLB_HEADER: usize = 12;

/// A file's JSON text and its GLB `BIN` chunk, if any.
type Split<'b> = (Cow<'b, [u8]>, Option<Vec<u8>>);

/// A parsed file: the document, its buffers (indexed like `document.buffers()`) and what
/// looked wrong.
pub(crate) struct Parsed {
    pub document: gltf::Document,
    pub buffers: Vec<Buffer>,
    pub notes: Vec<String>,
}

/// Parses, repairs where needed, validates and reads the buffers of `bytes` (see the module
/// documentation); `base` is the folder relative URIs are read from.
pub(crate) fn parse(bytes: &[u8], base: Option<&Path>) -> Result<Parsed, String> {
    let mut notes = Vec::new();
    let (text, blob) = split(bytes, &mut notes)?;
    let root = match json::deserialize::from_slice::<json::Root>(&text) {
        Ok(root) => root,
        Err(e) => repair::repaired(&text, &mut notes).ok_or_else(|| invalid(e.into()))?,
    };
    attribute_indices(&root)?;
    validate(&root)?;
    let document = gltf::Document::from_json_without_validation(root);
    let buffers = buffers(&document, blob, base);
    Ok(Parsed {
        document,
        buffers,
        notes,
    })
}

/// The error message of a file the `gltf` crate refuses.
fn invalid(e: gltf::Error) -> String {
    format!("is not valid glTF: {e}")
}

/// The JSON text and the GLB's `BIN` chunk (a `.gltf` is all JSON). A GLB's header is checked
/// first (the `gltf` crate subtracts the header size from the declared length unchecked), and
/// bytes after the declared length are ignored with a warning (the crate would read them as a
/// chunk).
fn split<'b>(bytes: &'b [u8], notes: &mut Vec<String>) -> Result<Split<'b>, String> {
    if !bytes.starts_with(b"glTF") {
        return Ok((Cow::Borrowed(bytes), None));
    }
    let declared = bytes
        .get(8..GLB_HEADER)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
    let declared = match declared {
        Some(n) if n >= GLB_HEADER => n,
        _ => {
            return Err(
                "is a GLB whose header is truncated or declares a length under 12 bytes".into(),
            )
        }
    };
    let slice = match bytes.get(..declared) {
        Some(s) if declared < bytes.len() => {
            notes.push(format!(
                "{} bytes after the GLB's declared length ({declared}) are ignored",
                bytes.len() - declared
            ));
            s
        }
        // Shorter than declared: the crate reports the length it could not read.
        _ => bytes,
    };
    let glb = gltf::Glb::from_slice(slice).map_err(invalid)?;
    Ok((glb.json, glb.bin.map(Cow::into_owned)))
}

/// Every accessor a primitive names exists: the gltf crate's validation indexes them
/// unchecked (a file naming a missing POSITION accessor would make it panic).
fn attribute_indices(root: &json::Root) -> Result<(), String> {
    let count = root.accessors.len();
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            for (semantic, index) in &primitive.attributes {
                if index.value() >= count {
                    return Err(format!(
                        "mesh {m} primitive {p}: attribute {semantic:?} names accessor {}, \
                         but there are {count}",
                        index.value()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The `gltf` crate's validation, less the errors phong handles itself ([`tolerated`]).
fn validate(root: &json::Root) -> Result<(), String> {
    let mut errors = Vec::new();
    root.validate(root, json::Path::new, &mut |path, error| {
        let path = path();
        if !tolerated(path.as_str(), error) {
            errors.push((path, error));
        }
    });
    if errors.is_empty() {
        Ok(())
    } else {
        Err(invalid(gltf::Error::Validation(errors)))
    }
}

/// Whether a validation error is one the specification allows and phong handles: a missing
/// `accessors[i].bufferView` (zeros), a missing `textures[i].source` (the map is left out), a
/// primitive without `POSITION` (skipped with a warning, as extensions may supply positions)
/// or an unknown `lights[i].type` of `KHR_lights_punctual` (the light is skipped).
fn tolerated(path: &str, error: json::validation::Error) -> bool {
    use json::validation::Error::{Invalid, Missing};
    let missing = [
        "accessors[#].bufferView",
        "textures[#].source",
        "meshes[#].primitives[#].attributes[\"POSITION\"]",
    ];
    let invalid = ["extensions.khrLightsPunctual.lights[#].type"];
    let patterns: &[&str] = match error {
        Missing => &missing,
        Invalid => &invalid,
        _ => &[],
    };
    patterns.iter().any(|p| matches_pattern(path, p))
}

/// Whether `path` is `pattern` with each `#` standing for a non-empty run of digits.
fn matches_pattern(path: &str, pattern: &str) -> bool {
    let mut rest = path;
    for (k, literal) in pattern.split('#').enumerate() {
        if k > 0 {
            let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
            if digits == 0 {
                return false;
            }
            rest = &rest[digits..];
        }
        match rest.strip_prefix(literal) {
            Some(r) => rest = r,
            None => return false,
        }
    }
    rest.is_empty()
}

/// The bytes of every buffer, or why a buffer cannot be had (an error when it is read). A
/// buffer is checked to hold its declared `byteLength`.
fn buffers(document: &gltf::Document, blob: Option<Vec<u8>>, base: Option<&Path>) -> Vec<Buffer> {
    let mut blob = blob;
    let mut out = Vec::new();
    for b in document.buffers() {
        let what = format!("buffer {}", b.index());
        let data = match b.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                format!(
                    "{what} has no `uri` and refers to the GLB's BIN chunk, which is missing \
                     or already used"
                )
            }),
            gltf::buffer::Source::Uri(uri) => {
                let shown = if uri.starts_with("data:") {
                    "data: URI"
                } else {
                    uri
                };
                gltf::buffer::Data::from_source(gltf::buffer::Source::Uri(uri), base)
                    .map(|d| d.0)
                    .map_err(|e| format!("{what} `{shown}`: cannot be read: {e}"))
            }
        };
        out.push(data.and_then(|data| {
            if data.len() < b.length() {
                Err(format!(
                    "{what}: holds {} bytes, less than its byteLength {}",
                    data.len(),
                    b.length()
                ))
            } else {
                Ok(data)
            }
        }));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::matches_pattern;

    /// `#` takes digits only, and the whole path must match.
    #[test]
    fn patterns_match_whole_paths_with_indices() {
        assert!(matches_pattern(
            "accessors[12].bufferView",
            "accessors[#].bufferView"
        ));
        assert!(!matches_pattern(
            "accessors[].bufferView",
            "accessors[#].bufferView"
        ));
        assert!(!matches_pattern(
            "accessors[1x].bufferView",
            "accessors[#].bufferView"
        ));
        assert!(!matches_pattern(
            "accessors[1].bufferView.x",
            "accessors[#].bufferView"
        ));
        assert!(!matches_pattern(
            "accessors[1].byteOffset",
            "accessors[#].bufferView"
        ));
    }
}
