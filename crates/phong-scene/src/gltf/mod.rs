//! glTF 2.0 (`.gltf` with external or embedded buffers and images, and binary `.glb`) into
//! phong meshes, materials, lights and a camera, through the `gltf` crate.
//!
//! The `gltf` crate parses and validates the JSON, its validation run by [`document`] less the
//! errors glTF 2.0 does not make errors (an accessor without `bufferView`, …), with light
//! repairs of JSON its schema cannot read ([`repair`]); everything it does not check is
//! checked here: accessors are read by hand with every range checked
//! ([`accessor`]), indices against the vertex count, values for finiteness, the node hierarchy
//! for cycles ([`nodes`]), and the triangle count against the [`Limits`] before any vertex is
//! read. The crate is also run under `catch_unwind`: a panic inside it is reported as a broken
//! file, never passed on. What is mapped and how: [`material`] (metallic-roughness → Phong),
//! [`punctual`] (lights and cameras), [`geometry`] (primitives and transforms), [`tangents`]
//! (MikkTSpace for normal maps).

mod accessor;
mod document;
mod geometry;
mod images;
mod material;
mod nodes;
mod punctual;
mod repair;
pub(crate) mod tangents;

pub use images::MAX_TEXTURE_SIDE;
pub use material::{shininess, specular, DIELECTRIC_F0, MAX_SHININESS, MIN_SHININESS};
pub use punctual::{INVERSE_SQUARE, LUMENS_PER_WATT};

use crate::errors::{Location, Warning};
use crate::obj::{ObjError, NO_MATERIAL};
use geometry::Part;
use glam::{Vec2, Vec4};
use material::UvPlan;
use phong_model::{Camera, Light, Limits, Material, Mesh};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// Bytes of memory one vertex attribute element may take, for the element limit.
const BYTES_PER_ELEMENT: u64 = 16;

/// What the caller asks of one load.
pub(crate) struct GltfOptions<'a> {
    /// The file as messages name it.
    pub display: &'a str,
    /// The limits in force.
    pub limits: &'a Limits,
    /// Triangles already loaded by the scene, counted against the limit.
    pub triangles_before: u64,
    /// Whether to convert the file's materials (not when the scene overrides them).
    pub materials: bool,
    /// Which of the file's `cameras` to use (`None`: the first one a node places).
    pub camera: Option<usize>,
    /// Keep one-sided and `doubleSided` primitives in separate meshes (else one mesh).
    pub split_sides: bool,
}

/// A loaded glTF: meshes (material indices into `materials`, or [`NO_MATERIAL`]), lights,
/// the chosen camera with its aspect ratio, and what looked wrong.
#[derive(Debug, Default)]
pub(crate) struct GltfModel {
    pub meshes: Vec<Mesh>,
    pub materials: Vec<Material>,
    pub lights: Vec<Light>,
    pub camera: Option<(Camera, Option<f32>)>,
    pub warnings: Vec<Warning>,
}

/// Loads `path` (see the module documentation).
pub(crate) fn load_gltf(path: &Path, options: &GltfOptions<'_>) -> Result<GltfModel, ObjError> {
    let file = options.display;
    let broken = |m: String| ObjError::Broken(Location::file(file), m);
    let bytes = std::fs::read(path).map_err(ObjError::Io)?;
    let base = path.parent();
    let result = catch_unwind(AssertUnwindSafe(|| parse(&bytes, base, options)));
    match result {
        Ok(r) => r.map_err(|e| match e {
            Failure::Broken(m) => broken(m),
            Failure::Limit(l) => ObjError::Limit(l),
        }),
        Err(_) => Err(broken(
            "is malformed: the gltf crate failed on it (it panicked); no scene was built".into(),
        )),
    }
}

/// Why [`parse`] stopped.
enum Failure {
    Broken(String),
    Limit(phong_model::LimitError),
}

impl From<String> for Failure {
    fn from(m: String) -> Self {
        Failure::Broken(m)
    }
}

/// The whole load, inside `catch_unwind`.
fn parse(
    bytes: &[u8],
    base: Option<&Path>,
    options: &GltfOptions<'_>,
) -> Result<GltfModel, Failure> {
    let file = options.display;
    let document::Parsed {
        document,
        buffers: data,
        mut notes,
    } = document::parse(bytes, base)?;
    let limits = options.limits;
    let max_elements = (limits.max_memory_bytes / BYTES_PER_ELEMENT)
        .min(limits.max_triangles.saturating_mul(3)) as usize;
    let instances = nodes::walk(&document)?;
    let meshes: Vec<gltf::Mesh<'_>> = document.meshes().collect();
    let mut total = 0u64;
    for (m, _, _) in &instances.meshes {
        for p in meshes[*m].primitives() {
            total = total.saturating_add(geometry::triangle_count(&p));
        }
    }
    limits
        .check_triangles(options.triangles_before.saturating_add(total))
        .map_err(Failure::Limit)?;
    let mut images = images::Images::new(document.as_json(), base, &data, limits);
    let mut materials = Vec::new();
    let mut plans = Vec::new();
    let mut sided = Vec::new();
    for m in document.materials() {
        sided.push(m.double_sided());
        if options.materials {
            let (mat, plan) = material::convert(&m, &mut images, &mut notes)?;
            plans.push(plan);
            materials.push(mat);
        } else {
            plans.push(UvPlan::default());
        }
    }
    let mut one_sided = Vec::new();
    let mut two_sided = Vec::new();
    for (m, node, world) in &instances.meshes {
        for p in meshes[*m].primitives() {
            let where_ = format!("mesh {m} (node {node}) primitive {}", p.index());
            let index = p.material().index();
            let plan = index
                .and_then(|i| plans.get(i))
                .copied()
                .unwrap_or_default();
            let Some(mut part) =
                geometry::primitive(&where_, &p, &plan, &data, max_elements, &mut notes)?
            else {
                continue;
            };
            if !geometry::transform(&mut part, world) {
                continue;
            }
            let double = index.and_then(|i| sided.get(i)).copied().unwrap_or(false);
            if double || !options.split_sides {
                two_sided.push(part);
            } else {
                one_sided.push(part);
            }
        }
    }
    let mut out = GltfModel {
        materials,
        ..GltfModel::default()
    };
    for (parts, sided) in [(one_sided, false), (two_sided, true)] {
        if let Some(mut mesh) = merge(parts, file, options.materials) {
            mesh.two_sided = sided;
            out.meshes.push(mesh);
        }
    }
    for (l, node, world) in &instances.lights {
        let light = document
            .lights()
            .and_then(|mut ls| ls.nth(*l))
            .ok_or_else(|| format!("node {node} names light {l}, which does not exist"))?;
        if !known_light_type(&document, *l) {
            notes.push(format!(
                "light {l} (node {node}) is of a type KHR_lights_punctual does not define; \
                 it is left out"
            ));
            continue;
        }
        out.lights.push(punctual::light(&light, world)?);
    }
    out.camera = pick_camera(&document, &instances, options.camera, &mut notes)?;
    out.warnings = notes.into_iter().map(|m| Warning::new(file, m)).collect();
    Ok(out)
}

/// Whether light `l` has a type the `gltf` crate knows (validation lets unknown ones through
/// for phong to skip; the crate's `Light::kind` would panic on them).
fn known_light_type(document: &gltf::Document, l: usize) -> bool {
    let lights = document
        .as_json()
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref());
    lights
        .and_then(|ls| ls.lights.get(l))
        .is_some_and(|light| matches!(light.type_, gltf::json::validation::Checked::Valid(_)))
}

/// The camera `wanted` (an index into the file's `cameras`), else the first one a node places.
fn pick_camera(
    document: &gltf::Document,
    instances: &nodes::Instances,
    wanted: Option<usize>,
    notes: &mut Vec<String>,
) -> Result<Option<(Camera, Option<f32>)>, String> {
    let cameras: Vec<gltf::Camera<'_>> = document.cameras().collect();
    if let Some(n) = wanted {
        let count = cameras.len();
        if n >= count {
            let numbered = match count {
                0 => "has no cameras".to_owned(),
                1 => "has 1 camera, numbered 0".to_owned(),
                _ => format!("has {count} cameras, numbered 0 to {}", count - 1),
            };
            return Err(format!("{numbered}; camera {n} does not exist"));
        }
        let Some((_, _, world)) = instances.cameras.iter().find(|(c, _, _)| *c == n) else {
            return Err(format!("camera {n} is placed by no node of the scene"));
        };
        return punctual::camera(&cameras[n], world).map(Some);
    }
    for (c, _, world) in &instances.cameras {
        match cameras.get(*c).map(|cam| punctual::camera(cam, world)) {
            Some(Ok(cam)) => return Ok(Some(cam)),
            Some(Err(e)) => notes.push(format!("{e}; the model is framed instead")),
            None => {}
        }
    }
    Ok(None)
}

/// Merges parts into one mesh (`None` if there are none). Every part has normals (they were
/// made flat where missing); texture coordinates and tangents are zero where a part lacks them.
fn merge(parts: Vec<Part>, file: &str, materials: bool) -> Option<Mesh> {
    if parts.is_empty() {
        return None;
    }
    let any_uvs = parts.iter().any(|p| p.uvs.is_some());
    let any_tangents = parts.iter().any(|p| p.tangents.is_some());
    let mut mesh = Mesh {
        name: file.to_owned(),
        ..Mesh::default()
    };
    for part in parts {
        let base = mesh.positions.len() as u32;
        let count = part.positions.len();
        mesh.positions.extend(&part.positions);
        mesh.normals.extend(&part.normals);
        if any_uvs {
            match part.uvs {
                Some(uv) => mesh.uvs.extend(uv),
                None => mesh.uvs.extend(std::iter::repeat_n(Vec2::ZERO, count)),
            }
        }
        if any_tangents {
            match part.tangents {
                Some(t) => mesh.tangents.extend(t),
                None => mesh.tangents.extend(std::iter::repeat_n(Vec4::ZERO, count)),
            }
        }
        let material = match part.material {
            Some(i) if materials => i as u32,
            _ => NO_MATERIAL,
        };
        mesh.triangle_materials
            .extend(std::iter::repeat_n(material, part.triangles.len()));
        mesh.triangles
            .extend(part.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    Some(mesh)
}
