//! phong's scene files (TOML) and model loaders (OBJ+MTL), resolved into a
//! [`phong_model::Scene`] that every back end renders.
//!
//! - [`load`] reads a `.toml` scene, an `.obj` model (then a camera frames it and a default
//!   light rig lights it, see [`rig`]) or a `.gltf`/`.glb` (its own camera and lights where it
//!   has them, see `docs/gltf.md`); [`load_str`] reads TOML text.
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
mod gltf;
mod lights;
mod locate;
mod mtl;
mod mtl_maps;
mod obj;
mod obj_text;
mod objects;
mod resolve;
pub mod rig;
pub mod save;
mod summary;
mod texture;
mod transform;
mod validate;
mod values;

pub use check::warnings;
pub use demo::demo_scene;
pub use errors::{Location, SceneError, Warning};
pub use save::{save, Origin, SaveError};
pub use summary::{summary, Summary};

use obj::{load_obj, ObjError, ObjOptions, NO_MATERIAL};
use phong_model::{AmbientLight, Camera, Light, Limits, Material, Mesh, Object, Scene};
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use gltf::{
    shininess as gltf_shininess, specular as gltf_specular, DIELECTRIC_F0, INVERSE_SQUARE,
    LUMENS_PER_WATT, MAX_SHININESS, MAX_TEXTURE_SIDE, MIN_SHININESS,
};

/// How to load: the limits that refuse absurd work up front, and which glTF camera to use.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadOptions {
    /// Resolution, samples and triangle limits, checked while loading.
    pub limits: Limits,
    /// For a `.gltf`/`.glb` given as the scene: the index into its `cameras` to view from
    /// (`None`: the first camera a node places, else the model is framed).
    pub camera: Option<usize>,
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
        "gltf" | "glb" => load_gltf_scene(path, &shown, options),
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
    let model = load_obj(path, &obj_options, &mut textures).map_err(|e| model_error(shown, e))?;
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

/// A model loader's error as a [`SceneError`] naming `shown`.
fn model_error(shown: &str, e: ObjError) -> SceneError {
    match e {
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
    }
}

/// A `.gltf`/`.glb` given instead of a scene: its camera (else the [`rig`]'s framing), its
/// lights plus the rig's ambient (else the whole rig), default render settings with the
/// camera's aspect ratio.
fn load_gltf_scene(path: &Path, shown: &str, options: &LoadOptions) -> Result<Loaded, SceneError> {
    let gltf_options = gltf::GltfOptions {
        display: shown,
        limits: &options.limits,
        triangles_before: 0,
        materials: true,
        camera: options.camera,
        split_sides: true,
    };
    let model = gltf::load_gltf(path, &gltf_options).map_err(|e| model_error(shown, e))?;
    let mut materials = model.materials;
    let mut meshes = model.meshes;
    if meshes
        .iter()
        .any(|m| m.triangle_materials.contains(&NO_MATERIAL))
    {
        let default = materials.len() as u32;
        materials.push(Material::default());
        for m in &mut meshes {
            for t in &mut m.triangle_materials {
                if *t == NO_MATERIAL {
                    *t = default;
                }
            }
        }
    }
    if materials.is_empty() {
        materials.push(Material::default());
    }
    // All geometry as one mesh, for the rig's framing and lamp search.
    let mut all = Mesh::default();
    for m in &meshes {
        let base = all.positions.len() as u32;
        all.positions.extend(&m.positions);
        all.triangles
            .extend(m.triangles.iter().map(|t| t.map(|i| i + base)));
        all.triangle_materials.extend(&m.triangle_materials);
    }
    let bounds = all
        .positions
        .iter()
        .fold(None, |b: Option<(glam::Vec3, glam::Vec3)>, p| {
            Some(b.map_or((*p, *p), |(lo, hi)| (lo.min(*p), hi.max(*p))))
        });
    let mut settings = phong_model::RenderSettings::default();
    let camera = match model.camera {
        Some((camera, aspect)) => {
            if let Some(a) = aspect {
                settings.height = ((settings.width as f32 / a).round() as u32).max(1);
            }
            camera
        }
        None => bounds.map_or(Camera::default(), |(lo, hi)| {
            facing_the_light(rig::frame(lo, hi), &model.lights)
        }),
    };
    let lights = if !model.lights.is_empty() || bounds.is_none() {
        let ambient = Light::Ambient(AmbientLight {
            color: glam::Vec3::splat(rig::AMBIENT),
        });
        std::iter::once(ambient).chain(model.lights).collect()
    } else {
        // The key and fill of the rig: a glTF's emissive materials are small lamps and
        // panels, not the light of the scene as the Cornell box's ceiling lamp is.
        let dark: Vec<Material> = materials
            .iter()
            .map(|m| Material {
                emission: glam::Vec3::ZERO,
                ..m.clone()
            })
            .collect();
        rig::lights(&all, &dark)
    };
    let scene = Scene {
        camera,
        settings,
        lights,
        materials,
        objects: meshes
            .into_iter()
            .map(|m| Object::Mesh(Arc::new(m)))
            .collect(),
    };
    options
        .limits
        .check_scene(&scene)
        .map_err(|source| model_error(shown, ObjError::Limit(source)))?;
    Ok(Loaded {
        scene,
        warnings: model.warnings,
        path: Some(path.to_path_buf()),
    })
}

/// The rig's framing camera (on +z, glTF's front), moved to −z where the file's first light
/// shines from behind the model, so that the lit side is the one shown.
fn facing_the_light(camera: Camera, lights: &[Light]) -> Camera {
    let behind = match lights.first() {
        Some(Light::Point(p)) => p.position.z < camera.target.z,
        Some(Light::Spot(s)) => s.position.z < camera.target.z,
        Some(Light::Directional(d)) => d.direction.z > 0.0,
        _ => false,
    };
    if !behind {
        return camera;
    }
    let mut eye = camera.eye;
    eye.z = 2.0 * camera.target.z - eye.z;
    Camera { eye, ..camera }
}
