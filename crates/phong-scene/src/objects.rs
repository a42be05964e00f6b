//! `[[object]]` tables to [`phong_model::Object`]s: spheres, planes, and meshes loaded from OBJ
//! files relative to the scene and moved into world space.
//!
//! ```toml
//! [[object]]
//! type = "sphere"           # sphere: center, radius
//! center = [0.0, 0.0, 0.0]
//! radius = 1.0
//! material = "red"          # optional: else the file's `default` material, else the built-in
//! two_sided = true          # default
//! ```
//!
//! A mesh uses its own MTL (or glTF) materials unless `material` is set, which then covers
//! every face. A `.gltf`/`.glb` mesh is all its scene's primitives in one mesh, placed by its
//! node hierarchy and then by the object's transform; its lights and cameras are not used (the
//! scene file has its own), and its `doubleSided` gives way to the object's `two_sided`.

use crate::deser::OBJECT_TYPES;
use crate::errors::SceneError;
use crate::format::{ObjectDef, ObjectType, ShadingDef};
use crate::gltf::{load_gltf, GltfOptions};
use crate::lights::check_keys;
use crate::locate::{path_in, Seg};
use crate::obj::{load_obj, ObjError, ObjModel, ObjOptions, NO_MATERIAL};
use crate::resolve::Resolver;
use crate::transform::ObjectTransform;
use glam::Vec3;
use phong_model::{Material, Object, Plane, ShadingMode, Sphere};
use std::sync::Arc;

/// The name objects without `material` look for among the file's materials.
const DEFAULT_MATERIAL: &str = "default";

impl Resolver<'_, '_, '_> {
    /// One `[[object]]`.
    pub(crate) fn object(&mut self, i: usize, def: &ObjectDef) -> Result<Object, SceneError> {
        let at = |k: &str| path_in("object", i, k);
        let kind = def.kind;
        let what = kind.name();
        check_keys(
            &self.check,
            "object",
            i,
            &def.present_keys(),
            kind.keys(),
            what,
        )?;
        let material = match &def.material {
            Some(name) => Some(self.named_material(&at("material"), name)?),
            None => None,
        };
        let two_sided = def.two_sided.unwrap_or(true);
        let need = |key: &str, present: bool, shape: &str| {
            if present {
                Ok(())
            } else {
                Err(self.check.invalid(
                    &at(key),
                    format!("a {what} needs `{key}` = {shape}; the types are {OBJECT_TYPES}"),
                ))
            }
        };
        match kind {
            ObjectType::Sphere => {
                need("center", def.center.is_some(), "[x, y, z]")?;
                need("radius", def.radius.is_some(), "a positive number")?;
                let center = def.center.map_or(Vec3::ZERO, |c| c.0);
                Ok(Object::Sphere(Sphere {
                    center: self.check.vector(&at("center"), center)?,
                    radius: self
                        .check
                        .positive(&at("radius"), def.radius.unwrap_or_default())?,
                    material: material.unwrap_or_else(|| self.default_material()),
                    two_sided,
                }))
            }
            ObjectType::Plane => {
                need("point", def.point.is_some(), "[x, y, z]")?;
                need("normal", def.normal.is_some(), "[x, y, z]")?;
                let point = def.point.map_or(Vec3::ZERO, |c| c.0);
                let normal = def.normal.map_or(Vec3::ZERO, |c| c.0);
                Ok(Object::Plane(Plane {
                    point: self.check.vector(&at("point"), point)?,
                    normal: self.check.direction(&at("normal"), normal)?,
                    material: material.unwrap_or_else(|| self.default_material()),
                    two_sided,
                }))
            }
            ObjectType::Mesh => self.mesh(i, def, material, two_sided),
        }
    }

    /// The index of the file's material `name`, or an error listing the defined ones.
    fn named_material(&self, path: &[Seg], name: &str) -> Result<u32, SceneError> {
        if let Some(&i) = self.names.get(name) {
            return Ok(i);
        }
        let mut defined: Vec<&str> = self.names.keys().map(String::as_str).collect();
        defined.sort_unstable();
        let valid = if defined.is_empty() {
            format!("the file defines no materials; add a [material.{name}] table")
        } else {
            format!("the defined materials are {}", defined.join(", "))
        };
        Err(self
            .check
            .invalid(path, format!("material `{name}` is not defined; {valid}")))
    }

    /// The material of objects that name none: the file's `default`, else the built-in one.
    fn default_material(&mut self) -> u32 {
        if let Some(&i) = self.names.get(DEFAULT_MATERIAL) {
            return i;
        }
        *self.default_material.get_or_insert_with(|| {
            self.materials.push(Material::default());
            self.materials.len() as u32 - 1
        })
    }

    /// A mesh object: its file loaded, transformed and given its materials.
    fn mesh(
        &mut self,
        i: usize,
        def: &ObjectDef,
        material: Option<u32>,
        two_sided: bool,
    ) -> Result<Object, SceneError> {
        let at = |k: &str| path_in("object", i, k);
        let Some(name) = &def.file else {
            return Err(self.check.invalid(
                &at("file"),
                "a mesh needs `file` = \"model.obj\" (OBJ+MTL, relative to the scene file)",
            ));
        };
        let transform = self.transform(i, def)?;
        let file = self.dir.join(name);
        let shown = file.display().to_string();
        let ext = file
            .extension()
            .map(|e| e.to_string_lossy().to_lowercase())
            .unwrap_or_default();
        let model = match ext.as_str() {
            "obj" => {
                let options = ObjOptions {
                    display: &shown,
                    limits: self.limits,
                    triangles_before: self.triangles,
                    materials: material.is_none(),
                };
                load_obj(&file, &options, &mut self.textures)
            }
            "gltf" | "glb" => {
                let options = GltfOptions {
                    display: &shown,
                    limits: self.limits,
                    triangles_before: self.triangles,
                    materials: material.is_none(),
                    camera: None,
                    split_sides: false,
                };
                gltf_mesh(&file, &options)
            }
            _ => {
                return Err(self.check.invalid(
                    &at("file"),
                    format!(
                        "`{shown}`: unsupported mesh format; expected .obj (OBJ+MTL), .gltf or .glb"
                    ),
                ))
            }
        }
        .map_err(|e| match e {
            ObjError::Io(e) => self
                .check
                .invalid(&at("file"), format!("cannot read `{shown}`: {e}")),
            ObjError::Limit(e) => self.limit(&at("file"), e),
            ObjError::Broken(location, message) => self
                .check
                .invalid(&at("file"), format!("{location}: {message}")),
        })?;
        self.warnings.extend(model.warnings);
        let mut mesh = model.mesh;
        self.triangles += mesh.triangles.len() as u64;
        let offset = self.materials.len() as u32;
        let uses_default = mesh.triangle_materials.contains(&NO_MATERIAL);
        match material {
            Some(m) => mesh.triangle_materials.fill(m),
            None => {
                self.materials.extend(model.materials);
                let default = if uses_default {
                    self.default_material()
                } else {
                    NO_MATERIAL
                };
                for m in &mut mesh.triangle_materials {
                    *m = if *m == NO_MATERIAL {
                        default
                    } else {
                        *m + offset
                    };
                }
            }
        }
        transform.apply(&mut mesh);
        mesh.shading = match def.shading {
            Some(ShadingDef::Flat) => ShadingMode::Flat,
            Some(ShadingDef::Gouraud) => ShadingMode::Gouraud,
            Some(ShadingDef::Phong) | None => ShadingMode::Phong,
        };
        mesh.two_sided = two_sided;
        Ok(Object::Mesh(Arc::new(mesh)))
    }

    /// `scale`, `rotate` and `translate`, checked.
    fn transform(&self, i: usize, def: &ObjectDef) -> Result<ObjectTransform, SceneError> {
        let at = |k: &str| path_in("object", i, k);
        let mut t = ObjectTransform::default();
        if let Some(s) = def.scale {
            let s = self.check.vector(&at("scale"), s.0)?;
            if s.x == 0.0 || s.y == 0.0 || s.z == 0.0 {
                return Err(self.check.invalid(
                    &at("scale"),
                    format!("must not be zero in any axis (it would flatten the mesh), got {s}"),
                ));
            }
            t.scale = s;
        }
        if let Some(r) = def.rotate {
            t.rotate_degrees = self.check.vector(&at("rotate"), r.0)?;
        }
        if let Some(p) = def.translate {
            t.translate = self.check.vector(&at("translate"), p.0)?;
        }
        Ok(t)
    }
}

/// A glTF file as one mesh with its materials, the shape an OBJ load has.
fn gltf_mesh(file: &std::path::Path, options: &GltfOptions<'_>) -> Result<ObjModel, ObjError> {
    let mut model = load_gltf(file, options)?;
    if !model.lights.is_empty() || model.camera.is_some() {
        model.warnings.push(crate::errors::Warning::new(
            options.display,
            "its lights and cameras are not used in a scene file (only its meshes)",
        ));
    }
    match model.meshes.pop() {
        Some(mesh) if !mesh.triangles.is_empty() => Ok(ObjModel {
            mesh,
            materials: model.materials,
            warnings: model.warnings,
        }),
        _ => Err(ObjError::Broken(
            crate::errors::Location::file(options.display),
            "has no triangles to draw (no mesh primitive in its scene)".into(),
        )),
    }
}
