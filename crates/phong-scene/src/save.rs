//! Writes a [`Scene`] back to a TOML scene file in the format of `MODEL.md`, so `phong render`
//! loads it again: what the viewer's "save scene" does after the lights and materials were
//! edited.
//!
//! What the resolved scene no longer knows comes from where it was loaded ([`Origin`]):
//! a mesh is world-space triangles, so a mesh that came from a file is written as its
//! `[[object]]` table of the original scene (file, transform, shading, material) or, for a model
//! given instead of a scene, as a reference to that model; a texture map is written as the
//! original material table's `*_map` key. A mesh that came from no file (the demo's generated
//! torus) is written as an OBJ beside the scene. Relative file names are kept when the new file
//! is in the same folder as the old one, and made absolute otherwise.
//!
//! What cannot round-trip: a light's `color`/`intensity` split (the resolved `diffuse`,
//! `specular` and `ambient` colours are written instead, which load to the same light); edits to
//! the materials an OBJ brings from its MTL (the MTL is their source; they are not written);
//! comments and key order of the original file.

use phong_model::{Light, Material, Object, OutputTransform, Scene, SpecularModel, Vec3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use thiserror::Error;
use toml_edit::{value, Array, ArrayOfTables, DocumentMut, Item, Table};

mod files;

use files::{absolute_dir, obj_text, side_file, uniform_material, write_atomic};

/// Where the scene being saved was loaded from.
#[derive(Clone, Copy, Debug)]
pub enum Origin<'a> {
    /// Built in memory (the demo): every mesh is written as an OBJ beside the scene.
    Memory,
    /// A TOML scene file and its text: its mesh objects and texture maps are reused.
    Toml {
        /// The file it was read from (relative names in it are relative to its folder).
        path: &'a Path,
        /// Its text as loaded.
        text: &'a str,
    },
    /// A model (`.obj`) given instead of a scene: its one mesh refers to the model file.
    Model(&'a Path),
}

/// Why a scene could not be saved.
#[derive(Debug, Error)]
pub enum SaveError {
    /// The original scene text no longer parses (it was edited on disk since loading).
    #[error("{file}: cannot reuse the original scene's meshes: {message}")]
    Origin {
        /// The original file.
        file: String,
        /// The parser's message.
        message: String,
    },
    /// The scene has a mesh that neither the original file nor this writer can express.
    #[error("object #{index} (mesh `{name}`): {what}")]
    Mesh {
        /// 1-based object number.
        index: usize,
        /// The mesh's name.
        name: String,
        /// What is wrong.
        what: String,
    },
    /// The file system refused.
    #[error("{file}: could not write: {source}")]
    Io {
        /// The file being written.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
}

/// The `type` of a mesh object.
const FORMAT_MESH: &str = "mesh";
/// The array of object tables.
const FORMAT_OBJECT: &str = "object";
/// The texture-map keys of a material table, copied from the original file.
/// (Only keys the original has are copied, so listing ones a format version lacks is harmless.)
const MAP_KEYS: [&str; 7] = [
    "diffuse_map",
    "specular_map",
    "ambient_map",
    "shininess_map",
    "emission_map",
    "normal_map",
    "normal_scale",
];

/// Saves `scene` to `path` (atomically: a temporary file renamed over it), with any generated
/// mesh written as `STEM.meshN.obj` beside it.
pub fn save(path: &Path, scene: &Scene, origin: Origin<'_>) -> Result<(), SaveError> {
    let (text, side_files) = to_toml(path, scene, origin)?;
    for (file, obj) in &side_files {
        write_atomic(file, obj.as_bytes())?;
    }
    write_atomic(path, text.as_bytes())
}

/// The TOML text of `scene` as it would be saved to `path`, and the OBJ files (path, text) that
/// must be written beside it for meshes that came from no file.
pub fn to_toml(
    path: &Path,
    scene: &Scene,
    origin: Origin<'_>,
) -> Result<(String, Vec<(PathBuf, String)>), SaveError> {
    let out_dir = absolute_dir(path);
    let (src_doc, src_dir) = match origin {
        Origin::Toml { path: p, text } => {
            let doc = text.parse::<DocumentMut>().map_err(|e| SaveError::Origin {
                file: p.display().to_string(),
                message: e.to_string(),
            })?;
            (Some(doc), Some(absolute_dir(p)))
        }
        Origin::Model(p) => (None, Some(absolute_dir(p))),
        Origin::Memory => (None, None),
    };
    let rebase = |name: &str| -> String {
        match &src_dir {
            Some(dir) if *dir != out_dir && Path::new(name).is_relative() => {
                dir.join(name).display().to_string()
            }
            _ => name.to_owned(),
        }
    };
    let src_meshes: Vec<Table> = src_doc
        .as_ref()
        .and_then(|d| d.get("object"))
        .and_then(Item::as_array_of_tables)
        .map(|a| {
            a.iter()
                .filter(|t| t.get("type").and_then(Item::as_str) == Some(FORMAT_MESH))
                .cloned()
                .collect()
        })
        .unwrap_or_default();
    let src_materials = src_doc
        .as_ref()
        .and_then(|d| d.get("material"))
        .and_then(Item::as_table);

    let mut doc = DocumentMut::new();
    doc.insert("camera", Item::Table(camera_table(scene)));
    doc.insert("render", Item::Table(render_table(scene)));
    let mut lights = ArrayOfTables::new();
    for light in &scene.lights {
        lights.push(light_table(light));
    }
    doc.insert("light", Item::ArrayOfTables(lights));

    // The materials written: those a sphere, plane or generated mesh refers to, plus the
    // original file's own (kept even when unused); not the ones a mesh's MTL brought.
    let names = material_names(&scene.materials);
    let mut written = vec![false; scene.materials.len()];
    if let Some(table) = src_materials {
        for (i, m) in scene.materials.iter().enumerate() {
            written[i] |= table.contains_key(&m.name);
        }
    }
    let mut objects = ArrayOfTables::new();
    let mut side_files = Vec::new();
    let mut meshes_seen = 0;
    for (i, object) in scene.objects.iter().enumerate() {
        let mut t = Table::new();
        match object {
            Object::Sphere(s) => {
                t.insert("type", value("sphere"));
                t.insert("center", vec3(s.center));
                t.insert("radius", num(s.radius));
                t.insert("material", value(&names[s.material as usize]));
                t.insert("two_sided", value(s.two_sided));
                written[s.material as usize] = true;
            }
            Object::Plane(p) => {
                t.insert("type", value("plane"));
                t.insert("point", vec3(p.point));
                t.insert("normal", vec3(p.normal));
                t.insert("material", value(&names[p.material as usize]));
                t.insert("two_sided", value(p.two_sided));
                written[p.material as usize] = true;
            }
            Object::Mesh(m) => {
                let source = src_meshes.get(meshes_seen).cloned();
                meshes_seen += 1;
                t = match (source, origin) {
                    (Some(mut table), _) => {
                        if let Some(file) = table.get("file").and_then(Item::as_str) {
                            let file = rebase(file);
                            table.insert("file", value(file));
                        }
                        table.insert("two_sided", value(m.two_sided));
                        table.insert("shading", value(m.shading.name()));
                        table
                    }
                    (None, Origin::Model(model)) => {
                        let mut table = Table::new();
                        table.insert("type", value(FORMAT_MESH));
                        table.insert("file", value(model.display().to_string()));
                        table.insert("two_sided", value(m.two_sided));
                        table.insert("shading", value(m.shading.name()));
                        table
                    }
                    (None, _) => {
                        let material = uniform_material(i, m)?;
                        written[material as usize] = true;
                        let file = side_file(path, side_files.len() + 1);
                        side_files.push((file.clone(), obj_text(m)));
                        let name = file.file_name().map(|n| n.to_string_lossy().into_owned());
                        let mut table = Table::new();
                        table.insert("type", value(FORMAT_MESH));
                        table.insert("file", value(name.unwrap_or_default()));
                        table.insert("material", value(&names[material as usize]));
                        table.insert("two_sided", value(m.two_sided));
                        table.insert("shading", value(m.shading.name()));
                        table
                    }
                };
            }
        }
        objects.push(t);
    }

    let mut materials = Table::new();
    for (i, m) in scene.materials.iter().enumerate() {
        if written[i] {
            let original = src_materials
                .and_then(|t| t.get(&m.name))
                .and_then(Item::as_table);
            let mut table = material_table(m);
            for key in MAP_KEYS {
                match original.and_then(|t| t.get(key)) {
                    Some(item) => match item.as_str() {
                        Some(file) => table.insert(key, value(rebase(file))),
                        None => table.insert(key, item.clone()),
                    },
                    None => None,
                };
            }
            materials.insert(&names[i], Item::Table(table));
        }
    }
    doc.insert("material", Item::Table(materials));
    doc.insert(FORMAT_OBJECT, Item::ArrayOfTables(objects));
    Ok((doc.to_string(), side_files))
}

/// A unique name per material: its own, with `_2`, `_3`… where two share one.
fn material_names(materials: &[Material]) -> Vec<String> {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    materials
        .iter()
        .map(|m| {
            let n = seen.entry(m.name.as_str()).or_insert(0);
            *n += 1;
            if *n == 1 {
                m.name.clone()
            } else {
                format!("{}_{}", m.name, n)
            }
        })
        .collect()
}

/// `[camera]`, fov in degrees.
fn camera_table(scene: &Scene) -> Table {
    let c = &scene.camera;
    let mut t = Table::new();
    t.insert("eye", vec3(c.eye));
    t.insert("target", vec3(c.target));
    t.insert("up", vec3(c.up));
    t.insert("fov", num(c.fov.to_degrees()));
    t
}

/// `[render]` (the term mask is the viewer's, not the file's, and is not written).
fn render_table(scene: &Scene) -> Table {
    let r = &scene.settings;
    let mut t = Table::new();
    t.insert("width", value(i64::from(r.width)));
    t.insert("height", value(i64::from(r.height)));
    t.insert("background", vec3(r.background));
    let output = match r.output {
        OutputTransform::Srgb => "srgb",
        OutputTransform::Linear => "linear",
    };
    t.insert("output", value(output));
    let specular = match r.specular {
        SpecularModel::Phong => "phong",
        SpecularModel::Blinn => "blinn",
    };
    t.insert("specular", value(specular));
    t.insert("samples", value(i64::from(r.samples)));
    if let Some(on) = r.shadows {
        t.insert("shadows", value(on));
    }
    t.insert("max_depth", value(i64::from(r.max_depth)));
    t
}

/// One `[[light]]`, its colours written resolved (`diffuse`, `specular`, `ambient`).
fn light_table(light: &Light) -> Table {
    let mut t = Table::new();
    t.insert("type", value(light.type_name()));
    let (ld, ls, la) = light.colors();
    match light {
        Light::Ambient(a) => {
            t.insert("color", vec3(a.color));
            return t;
        }
        Light::Point(p) => {
            t.insert("position", vec3(p.position));
        }
        Light::Directional(d) => {
            t.insert("direction", vec3(d.direction));
        }
        Light::Spot(s) => {
            t.insert("position", vec3(s.position));
            t.insert("direction", vec3(s.direction));
        }
    }
    t.insert("diffuse", vec3(ld));
    t.insert("specular", vec3(ls));
    t.insert("ambient", vec3(la));
    let attenuation = match light {
        Light::Point(p) => Some(p.attenuation),
        Light::Spot(s) => Some(s.attenuation),
        _ => None,
    };
    if let Some(a) = attenuation {
        let mut coefficients = Array::new();
        for c in a.coefficients {
            coefficients.push(f(c));
        }
        t.insert("attenuation", value(coefficients));
        if let Some(range) = a.range {
            t.insert("range", num(range));
        }
    }
    if let Light::Spot(s) = light {
        t.insert("cutoff", num(s.cone.cos_cutoff.acos().to_degrees()));
        if let Some(cos_inner) = s.cone.cos_inner {
            t.insert("inner", num(cos_inner.acos().to_degrees()));
        }
        t.insert("exponent", num(s.cone.exponent));
    }
    t
}

/// One `[material.NAME]`, every coefficient written (`ambient` too, which defaults to `diffuse`).
fn material_table(m: &Material) -> Table {
    let mut t = Table::new();
    t.insert("ambient", vec3(m.ambient));
    t.insert("diffuse", vec3(m.diffuse));
    t.insert("specular", vec3(m.specular));
    t.insert("shininess", num(m.shininess));
    t.insert("emission", vec3(m.emission));
    t.insert("reflect", vec3(m.reflect));
    t.insert("transmit", vec3(m.transmit));
    t.insert("ior", num(m.ior));
    t
}

/// An `f32` as the shortest decimal that reads back to the same `f32` (`0.1`, not
/// `0.10000000149011612`): the loader parses it as `f64` and rounds to the nearest `f32`.
fn f(x: f32) -> f64 {
    x.to_string().parse().unwrap_or(f64::from(x))
}

/// A number item.
fn num(x: f32) -> Item {
    value(f(x))
}

/// `[x, y, z]`.
fn vec3(v: Vec3) -> Item {
    let mut a = Array::new();
    for c in v.to_array() {
        a.push(f(c));
    }
    value(a)
}
