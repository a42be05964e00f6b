//! phong's scene files (TOML) and model loaders (OBJ+MTL), resolved into a
//! [`phong_model::Scene`] that every back end renders.
//!
//! - [`load`] reads a `.toml` scene or an `.obj` model (then a camera frames it and a default
//!   light rig lights it, see [`rig`]); [`load_str`] reads TOML text.
//! - [`demo_scene`] is the built-in demo: every light type and material kind, no files needed.
//! - [`warnings`] and [`summary`] are what `phong check` prints.
//!
//! The format is `MODEL.md`'s "Scene files". Beyond it: a colour may be written as one number
//! for a grey (`color = 0.2` is `[0.2, 0.2, 0.2]`), a `scale` as one number or `[x, y, z]`; keys
//! that do not apply to a light's or object's `type` are errors; `[[light]]` and `[[object]]`
//! tables are numbered from 1 in messages. Every error names the file, line, column and key and
//! says what would be valid:
//!
//! ```
//! use phong_scene::{load_str, LoadOptions};
//! use std::path::Path;
//!
//! let text = "[[light]]\ntype = \"point\"\nposition = [0.0, 2.0, 0.0]\ncolr = 1.0\n";
//! let e = load_str(text, Path::new("scene.toml"), &LoadOptions::default()).unwrap_err();
//! assert!(e.to_string().starts_with("scene.toml:4:1: [[light]] #1 key `colr`: unknown key"));
//! ```

mod check;
mod demo;
mod deser;
mod errors;
mod format;
mod lights;
mod locate;
mod mtl;
mod obj;
mod obj_text;
mod objects;
mod resolve;
pub mod rig;
mod summary;
mod texture;
mod transform;
mod validate;
mod values;

pub use check::warnings;
pub use demo::demo_scene;
pub use errors::{Location, SceneError, Warning};
pub use summary::{summary, Summary};

use obj::{load_obj, ObjError, ObjOptions};
use phong_model::{Limits, Scene};
use std::path::{Path, PathBuf};

/// How to load: the limits that refuse absurd work up front.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadOptions {
    /// Resolution, samples and triangle limits, checked while loading.
    pub limits: Limits,
}

/// A loaded scene with its load-time warnings.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The resolved scene.
    pub scene: Scene,
    /// What looked wrong while loading (see also [`warnings`]).
    pub warnings: Vec<Warning>,
    /// The file it came from (`None` for the demo).
    pub path: Option<PathBuf>,
}

/// A UTF-8 byte-order mark, which some editors write and TOML parsers refuse.
const BOM: char = '\u{feff}';

/// Loads a `.toml` scene or an `.obj` model (by extension, case-insensitive). Relative paths
/// inside a scene are relative to its folder.
pub fn load(path: &Path, options: &LoadOptions) -> Result<Loaded, SceneError> {
    let shown = path.display().to_string();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "toml" => {
            let bytes = std::fs::read(path).map_err(|cause| SceneError::Io {
                file: shown.clone(),
                cause,
            })?;
            let text = utf8(&shown, &bytes)?;
            load_str(text.strip_prefix(BOM).unwrap_or(text), path, options)
        }
        "obj" => load_model(path, &shown, options),
        "" => Err(SceneError::Unsupported {
            file: shown,
            found: "(no extension)".into(),
        }),
        other => Err(SceneError::Unsupported {
            file: shown,
            found: format!(".{other}"),
        }),
    }
}

/// Loads a scene from TOML text; `path` names it in messages and anchors relative file names.
pub fn load_str(text: &str, path: &Path, options: &LoadOptions) -> Result<Loaded, SceneError> {
    let name = path.display().to_string();
    let source = locate::Source::parse(&name, text)?;
    let file = deser::scene_file(&source, text)?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let (scene, warnings) = resolve::resolve(&source, file, dir, options)?;
    Ok(Loaded {
        scene,
        warnings,
        path: Some(path.to_path_buf()),
    })
}

/// The text of a scene file, or an error at the first byte that is not UTF-8.
fn utf8<'b>(file: &str, bytes: &'b [u8]) -> Result<&'b str, SceneError> {
    std::str::from_utf8(bytes).map_err(|e| {
        let good = e.valid_up_to();
        // The prefix up to `good` is valid UTF-8 by definition of `valid_up_to`.
        let prefix = std::str::from_utf8(&bytes[..good]).unwrap_or("");
        let line = prefix.matches('\n').count() + 1;
        let column = prefix.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        SceneError::Syntax {
            location: Location {
                file: file.to_owned(),
                line: Some(errors::count(line)),
                column: Some(errors::count(column)),
            },
            message: format!(
                "not UTF-8 text (byte 0x{:02x} at offset {good}); a scene file must be UTF-8 TOML",
                bytes[good]
            ),
        }
    })
}

/// An `.obj` given instead of a scene: the model, framed and lit by the [`rig`].
fn load_model(path: &Path, shown: &str, options: &LoadOptions) -> Result<Loaded, SceneError> {
    let mut textures = texture::TextureCache::default();
    let obj_options = ObjOptions {
        display: shown,
        limits: &options.limits,
        triangles_before: 0,
        materials: true,
    };
    let model = load_obj(path, &obj_options, &mut textures).map_err(|e| match e {
        ObjError::Io(cause) => SceneError::Io {
            file: shown.to_owned(),
            cause,
        },
        ObjError::Limit(source) => SceneError::Limit {
            location: Location::file(shown),
            context: String::new(),
            key: String::new(),
            limit: Box::new(source),
        },
        ObjError::Broken(location, message) => SceneError::Model { location, message },
    })?;
    let scene = rig::model_scene(model.mesh, model.materials);
    options
        .limits
        .check_scene(&scene)
        .map_err(|source| SceneError::Limit {
            location: Location::file(shown),
            context: String::new(),
            key: String::new(),
            limit: Box::new(source),
        })?;
    Ok(Loaded {
        scene,
        warnings: model.warnings,
        path: Some(path.to_path_buf()),
    })
}
