//! Wavefront OBJ (+MTL) into one [`phong_model::Mesh`] and its materials, through `tobj`.
//!
//! The text is cleaned first ([`crate::obj_text`]), so bad numbers and bad indices are errors
//! with a line number and `tobj` never sees them; the triangle count is checked against the
//! [`phong_model::Limits`] before `tobj` builds anything. `tobj` then triangulates (fans) and
//! builds one index per vertex. Every index it returns is checked again, and every model of the
//! file is merged into one mesh with a material per triangle.
//!
//! Normals: where the file has `vn` for a face's vertices they are used (normalized), else the
//! mesh is flat (`Mesh::normals` empty). A file that mixes both gets flat faces where normals
//! are missing (those triangles get their own vertices with the face normal).
//!
//! Materials come from every `mtllib` (relative to the OBJ; several names on one line and
//! `\ `-escaped spaces are understood). A missing MTL, or a `usemtl` name no MTL defines, is a
//! warning; those faces get the default material.

use crate::errors::{Location, Warning};
use crate::mtl::{clean_mtl, to_material, Origin};
use crate::obj_text::clean_obj;
use crate::texture::TextureCache;
use glam::{Vec2, Vec3};
use phong_model::{LimitError, Limits, Material, Mesh};
use std::cell::RefCell;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// The material index of a triangle that has none (the caller gives it the default).
pub(crate) const NO_MATERIAL: u32 = u32::MAX;

/// A loaded OBJ: the mesh (material indices into `materials`, or [`NO_MATERIAL`]), its
/// materials and what looked wrong.
#[derive(Debug)]
pub(crate) struct ObjModel {
    pub mesh: Mesh,
    pub materials: Vec<Material>,
    pub warnings: Vec<Warning>,
}

/// Why an OBJ did not load.
#[derive(Debug)]
pub(crate) enum ObjError {
    /// The file could not be read.
    Io(std::io::Error),
    /// Its triangles (with those loaded before) exceed the limits.
    Limit(LimitError),
    /// It is broken: where and why.
    Broken(Location, String),
}

/// What the caller asks of one load.
pub(crate) struct ObjOptions<'a> {
    /// The file as messages name it.
    pub display: &'a str,
    /// The limits in force.
    pub limits: &'a Limits,
    /// Triangles already loaded by the scene, counted against the limit.
    pub triangles_before: u64,
    /// Whether to read the MTL files (not when the scene overrides the material).
    pub materials: bool,
}

/// Loads `path` (see the module documentation).
pub(crate) fn load_obj(
    path: &Path,
    options: &ObjOptions<'_>,
    textures: &mut TextureCache,
) -> Result<ObjModel, ObjError> {
    let file = options.display;
    let bytes = std::fs::read(path).map_err(ObjError::Io)?;
    // OBJ is ASCII in practice; stray Latin-1 in a comment must not stop the load.
    let raw = String::from_utf8_lossy(&bytes);
    let clean = clean_obj(&raw).map_err(|e| {
        ObjError::Broken(
            Location::line(file, crate::errors::count(e.line)),
            e.message,
        )
    })?;
    options
        .limits
        .check_triangles(options.triangles_before.saturating_add(clean.triangles))
        .map_err(ObjError::Limit)?;
    if clean.triangles == 0 {
        let what = if clean.skipped_elements > 0 {
            format!("only {} line or point elements", clean.skipped_elements)
        } else {
            "no `f` statements".to_owned()
        };
        return Err(ObjError::Broken(
            Location::file(file),
            format!("has no faces ({what}); a mesh needs faces of 3 or more vertices (`f 1 2 3`)"),
        ));
    }
    let mut warnings: Vec<Warning> = clean
        .notes
        .iter()
        .map(|(line, m)| match line {
            0 => Warning::new(file, m.clone()),
            l => Warning::new(format!("{file}:{l}"), m.clone()),
        })
        .collect();
    if clean.skipped_elements > 0 {
        warnings.push(Warning::new(
            file,
            format!(
                "{} line, point or degenerate face elements ignored (phong draws faces only)",
                clean.skipped_elements
            ),
        ));
    }
    let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let libraries = RefCell::new(Libraries::default());
    let tobj_options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..tobj::LoadOptions::default()
    };
    let (models, _) = tobj::load_obj_buf(
        &mut Cursor::new(clean.text.as_bytes()),
        &tobj_options,
        |p| {
            let mut libs = libraries.borrow_mut();
            if options.materials {
                libs.load(&dir, p, file, &clean.mtllib);
            }
            // Everything from this call, indexed from 0 (tobj offsets by what came before).
            let mats = libs.last_call.take().unwrap_or_default();
            let names = mats
                .iter()
                .enumerate()
                .map(|(i, m)| (m.name.clone(), i))
                .collect();
            Ok((mats, names))
        },
    )
    .map_err(|e| ObjError::Broken(Location::file(file), format!("cannot be parsed: {e}")))?;
    let libs = libraries.into_inner();
    warnings.extend(libs.warnings);
    let mut materials = Vec::with_capacity(libs.materials.len());
    for (m, origin) in libs.materials.iter().zip(&libs.origins) {
        materials.push(
            to_material(m, origin, textures, &mut warnings).map_err(|e| match e {
                ObjError::Broken(at, message) => ObjError::Broken(
                    Location::file(file),
                    format!("its material library {at}: {message}"),
                ),
                other => other,
            })?,
        );
    }
    if options.materials {
        let mut reported = Vec::new();
        for (name, line) in &clean.usemtl {
            if !materials.iter().any(|m| &m.name == name) && !reported.contains(name) {
                warnings.push(Warning::new(
                    format!("{file}:{line}"),
                    format!(
                        "material `{name}` is used but no MTL file defines it; \
                         its faces get the default material (diffuse 0.8)"
                    ),
                ));
                reported.push(name.clone());
            }
        }
    }
    let mut mesh = merge(&models, materials.len(), file, &mut warnings)?;
    if materials.iter().any(|m| m.normal_map.is_some()) {
        add_tangents(&mut mesh, file, &mut warnings);
    }
    Ok(ObjModel {
        mesh,
        materials,
        warnings,
    })
}

/// The MTL files one OBJ loads, in `mtllib` order.
#[derive(Default)]
struct Libraries {
    materials: Vec<tobj::Material>,
    origins: Vec<Origin>,
    warnings: Vec<Warning>,
    /// What the current `mtllib` call hands to tobj.
    last_call: Option<Vec<tobj::Material>>,
}

impl Libraries {
    /// Loads the file(s) one `mtllib` statement names.
    fn load(&mut self, dir: &Path, arg: &Path, obj: &str, lines: &[(String, usize)]) {
        let arg = arg.to_string_lossy().into_owned();
        let line = lines.iter().find(|(a, _)| *a == arg).map_or(0, |(_, l)| *l);
        let mut call = Vec::new();
        for candidate in library_names(dir, &arg) {
            let path = dir.join(&candidate);
            let shown = path.display().to_string();
            let text = match std::fs::read(&path) {
                Ok(b) => String::from_utf8_lossy(&b).into_owned(),
                Err(e) => {
                    self.warnings.push(Warning::new(
                        format!("{obj}:{line}"),
                        format!(
                            "material library `{shown}` cannot be read ({e}); \
                             the model gets default materials"
                        ),
                    ));
                    continue;
                }
            };
            let clean = clean_mtl(&text);
            for (l, note) in &clean.notes {
                self.warnings
                    .push(Warning::new(format!("{shown}:{l}"), note.clone()));
            }
            // The cleaned text only holds statements tobj parses without error.
            let Ok((mats, _)) = tobj::load_mtl_buf(&mut Cursor::new(clean.text.as_bytes())) else {
                self.warnings.push(Warning::new(
                    shown.clone(),
                    "cannot be parsed; the model gets default materials",
                ));
                continue;
            };
            for (i, m) in mats.into_iter().enumerate() {
                let line = clean.names.get(i).map_or(0, |(_, l)| *l);
                self.origins.push(Origin {
                    file: shown.clone(),
                    dir: path.parent().unwrap_or(Path::new("")).to_path_buf(),
                    line,
                    multipliers: clean.multipliers.get(i).copied().unwrap_or_default(),
                });
                call.push(m.clone());
                self.materials.push(m);
            }
        }
        self.last_call = Some(call);
    }
}

/// The file names an `mtllib` argument means: itself if that file exists, else each
/// blank-separated name (several libraries on one line), where `\ ` is a space in a name.
fn library_names(dir: &Path, arg: &str) -> Vec<PathBuf> {
    if dir.join(arg).is_file() {
        return vec![PathBuf::from(arg)];
    }
    let mut names = Vec::new();
    let mut name = String::new();
    let mut chars = arg.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&' ') => {
                name.push(' ');
                chars.next();
            }
            c if c.is_whitespace() => {
                if !name.is_empty() {
                    names.push(PathBuf::from(std::mem::take(&mut name)));
                }
            }
            c => name.push(c),
        }
    }
    if !name.is_empty() {
        names.push(PathBuf::from(name));
    }
    names
}

/// The part of one tobj model that goes into the merged mesh.
struct Part {
    positions: Vec<Vec3>,
    normals: Option<Vec<Vec3>>,
    uvs: Option<Vec<Vec2>>,
    triangles: Vec<[u32; 3]>,
    material: u32,
}

/// Checks every tobj model and merges them into one mesh.
fn merge(
    models: &[tobj::Model],
    material_count: usize,
    file: &str,
    warnings: &mut Vec<Warning>,
) -> Result<Mesh, ObjError> {
    let broken = |m: &str| ObjError::Broken(Location::file(file), m.to_owned());
    let mut parts = Vec::with_capacity(models.len());
    for model in models {
        let m = &model.mesh;
        let n = m.positions.len() / 3;
        if m.positions.len() % 3 != 0 || m.indices.len() % 3 != 0 {
            return Err(broken("the parser returned a malformed mesh"));
        }
        if let Some(bad) = m.indices.iter().find(|&&i| i as usize >= n) {
            return Err(broken(&format!(
                "face index {bad} is out of range (the part `{}` has {n} vertices)",
                model.name
            )));
        }
        let positions: Vec<Vec3> = m.positions.chunks_exact(3).map(Vec3::from_slice).collect();
        let mut normals = (m.normals.len() == 3 * n && n > 0).then(|| {
            m.normals
                .chunks_exact(3)
                .map(|c| Vec3::from_slice(c).normalize_or_zero())
                .collect::<Vec<_>>()
        });
        if normals.as_ref().is_some_and(|v| v.contains(&Vec3::ZERO)) {
            warnings.push(Warning::new(
                file,
                format!(
                    "part `{}` has zero-length normals; it is shaded flat",
                    model.name
                ),
            ));
            normals = None;
        } else if normals.is_none() && !m.normals.is_empty() {
            warnings.push(Warning::new(
                file,
                format!(
                    "part `{}` has normals on some vertices only; it is shaded flat",
                    model.name
                ),
            ));
        }
        let uvs = (m.texcoords.len() == 2 * n && n > 0)
            .then(|| m.texcoords.chunks_exact(2).map(Vec2::from_slice).collect());
        let material = match m.material_id {
            Some(i) if i < material_count => i as u32,
            _ => NO_MATERIAL,
        };
        parts.push(Part {
            positions,
            normals,
            uvs,
            triangles: m
                .indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
            material,
        });
    }
    let any_normals = parts.iter().any(|p| p.normals.is_some());
    let any_uvs = parts.iter().any(|p| p.uvs.is_some());
    let mut mesh = Mesh {
        name: file.to_owned(),
        two_sided: true,
        ..Mesh::default()
    };
    for mut part in parts {
        if any_normals && part.normals.is_none() {
            flatten(&mut part);
        }
        let base = mesh.positions.len() as u32;
        let count = part.positions.len();
        mesh.positions.extend(&part.positions);
        if let Some(n) = part.normals {
            mesh.normals.extend(n);
        }
        if any_uvs {
            match part.uvs {
                Some(uv) => mesh.uvs.extend(uv),
                None => mesh.uvs.extend(std::iter::repeat_n(Vec2::ZERO, count)),
            }
        }
        mesh.triangle_materials
            .extend(std::iter::repeat_n(part.material, part.triangles.len()));
        mesh.triangles
            .extend(part.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    if mesh.triangles.is_empty() {
        return Err(broken(
            "has no faces after triangulation; a mesh needs faces of 3 or more vertices",
        ));
    }
    Ok(mesh)
}

/// Gives every triangle of a part without normals its own 3 vertices and the face normal, so it
/// can sit in a mesh that has normals.
fn flatten(part: &mut Part) {
    let mut positions = Vec::with_capacity(part.triangles.len() * 3);
    let mut normals = Vec::with_capacity(part.triangles.len() * 3);
    let mut uvs = Vec::with_capacity(part.triangles.len() * 3);
    for (k, t) in part.triangles.iter_mut().enumerate() {
        let [a, b, c] = t.map(|i| part.positions[i as usize]);
        // A degenerate triangle has no normal; any unit vector will do, it covers no pixel.
        let n = (b - a).cross(c - a).try_normalize().unwrap_or(Vec3::Y);
        for &i in t.iter() {
            positions.push(part.positions[i as usize]);
            normals.push(n);
            if let Some(uv) = &part.uvs {
                uvs.push(uv[i as usize]);
            }
        }
        let first = 3 * k as u32;
        *t = [first, first + 1, first + 2];
    }
    part.positions = positions;
    part.normals = Some(normals);
    if part.uvs.is_some() {
        part.uvs = Some(uvs);
    }
}

/// MikkTSpace tangents for a mesh whose materials have normal maps (they need normals and
/// texture coordinates; without them the maps are not applied, with a warning).
fn add_tangents(mesh: &mut Mesh, file: &str, warnings: &mut Vec<Warning>) {
    if !mesh.has_uvs() {
        warnings.push(Warning::new(
            file,
            "its materials have bump/norm maps but it has no texture coordinates (`vt`); \
             the maps are not applied",
        ));
        return;
    }
    if !mesh.has_normals() {
        let mut part = Part {
            positions: std::mem::take(&mut mesh.positions),
            normals: None,
            uvs: Some(std::mem::take(&mut mesh.uvs)),
            triangles: std::mem::take(&mut mesh.triangles),
            material: 0,
        };
        flatten(&mut part);
        mesh.positions = part.positions;
        mesh.normals = part.normals.unwrap_or_default();
        mesh.uvs = part.uvs.unwrap_or_default();
        mesh.triangles = part.triangles;
    }
    let mut part = crate::gltf::tangents::Part {
        positions: std::mem::take(&mut mesh.positions),
        normals: std::mem::take(&mut mesh.normals),
        uvs: Some(std::mem::take(&mut mesh.uvs)),
        tangents: None,
        triangles: std::mem::take(&mut mesh.triangles),
        material: None,
    };
    crate::gltf::tangents::generate(&mut part);
    mesh.positions = part.positions;
    mesh.normals = part.normals;
    mesh.uvs = part.uvs.unwrap_or_default();
    mesh.tangents = part.tangents.unwrap_or_default();
    mesh.triangles = part.triangles;
}
