//! From the parsed file ([`crate::format`]) to a [`phong_model::Scene`]: defaults applied,
//! every value checked with its line, degrees turned into radians, files loaded relative to the
//! scene. `[camera]`, `[render]` and `[material.NAME]` are resolved here, lights in
//! [`crate::lights`], objects in [`crate::objects`].
//!
//! Defaults: the camera of `MODEL.md`'s example (eye `[0, 1, 5]`, target the origin, up +y,
//! fov 45°); `[render]` from `RenderSettings::default()` (800×600, black background, sRGB,
//! Phong, 1 sample, shadows left to the back end, depth 5); a material's `ambient` is its
//! `diffuse`, `diffuse` 0.8, `specular` 0, `shininess` 32, `ior` 1.5.

use crate::errors::{SceneError, Warning};
use crate::format::{MaterialDef, OutputDef, SceneFile, SpecularDef};
use crate::lights::{opt_color, resolve_lights};
use crate::locate::{keys, Source};
use crate::texture::{Encoding, TextureCache};
use crate::validate::Check;
use crate::LoadOptions;
use glam::Vec3;
use phong_model::material::{DEFAULT_DIFFUSE, DEFAULT_IOR, DEFAULT_SHININESS};
use phong_model::{
    Camera, LimitError, Limits, Material, OutputTransform, RenderSettings, Scene, SpecularModel,
};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// The widest vertical field of view, degrees (exclusive: tan(90°) is infinite).
const MAX_FOV_DEGREES: f32 = 180.0;
/// `|f × up|` below this means `up` is parallel to the view direction.
const PARALLEL_EPSILON: f32 = 1e-6;

/// The state of one scene resolution.
pub(crate) struct Resolver<'a, 's, 't> {
    /// Errors and warnings located in the scene file.
    pub check: Check<'s, 't>,
    /// The scene's folder: file names in it are relative to this.
    pub dir: &'a Path,
    /// The limits in force.
    pub limits: &'a Limits,
    /// Textures loaded so far.
    pub textures: TextureCache,
    /// Load-time warnings.
    pub warnings: Vec<Warning>,
    /// Every material so far: the file's, then the default and the meshes' own.
    pub materials: Vec<Material>,
    /// The file's materials by name.
    pub names: HashMap<String, u32>,
    /// The index of `Material::default()` once an object needed it.
    pub default_material: Option<u32>,
    /// Triangles loaded so far, for the limit.
    pub triangles: u64,
}

/// Resolves a parsed scene file.
pub(crate) fn resolve(
    src: &Source<'_>,
    file: SceneFile,
    dir: &Path,
    options: &LoadOptions,
) -> Result<(Scene, Vec<Warning>), SceneError> {
    let mut r = Resolver {
        check: Check { src },
        dir,
        limits: &options.limits,
        textures: TextureCache::default(),
        warnings: Vec::new(),
        materials: Vec::new(),
        names: HashMap::new(),
        default_material: None,
        triangles: 0,
    };
    let camera = r.camera(file.camera.unwrap_or_default())?;
    let settings = r.settings(file.render.unwrap_or_default())?;
    let lights = resolve_lights(&r.check, &file.light, &mut r.warnings)?;
    // Materials keep the order the file writes them in.
    let order = src.table_order("material");
    let mut defs: Vec<(String, MaterialDef)> = file.material.into_iter().collect();
    defs.sort_by_key(|(name, _)| order.iter().position(|n| n == name).unwrap_or(usize::MAX));
    for (name, def) in &defs {
        let m = r.material(name, def)?;
        r.names.insert(name.clone(), r.materials.len() as u32);
        r.materials.push(m);
    }
    let mut objects = Vec::with_capacity(file.object.len());
    for (i, def) in file.object.iter().enumerate() {
        objects.push(r.object(i, def)?);
    }
    if r.materials.is_empty() {
        r.materials.push(Material::default());
    }
    let scene = Scene {
        camera,
        settings,
        lights,
        materials: r.materials,
        objects,
    };
    options
        .limits
        .check_scene(&scene)
        .map_err(|source| SceneError::Limit {
            location: crate::errors::Location::file(src.name.clone()),
            context: String::new(),
            key: String::new(),
            limit: Box::new(source),
        })?;
    Ok((scene, r.warnings))
}

impl Resolver<'_, '_, '_> {
    /// `[camera]`.
    fn camera(&self, def: crate::format::CameraDef) -> Result<Camera, SceneError> {
        let c = &self.check;
        let base = Camera::default();
        let at = |k: &str| keys(&["camera", k]);
        let eye = match def.eye {
            Some(v) => c.vector(&at("eye"), v.0)?,
            None => base.eye,
        };
        let target = match def.target {
            Some(v) => c.vector(&at("target"), v.0)?,
            None => base.target,
        };
        let up = match def.up {
            Some(v) => c.direction(&at("up"), v.0)?,
            None => base.up,
        };
        let fov = match def.fov {
            Some(f) if f.is_finite() && f > 0.0 && f < MAX_FOV_DEGREES => f.to_radians(),
            Some(f) => {
                return Err(c.invalid(
                    &at("fov"),
                    format!("must be in (0, 180) degrees (the vertical field of view), got {f}"),
                ))
            }
            None => base.fov,
        };
        let Some(forward) = (target - eye).try_normalize() else {
            return Err(c.invalid(
                &at("target"),
                format!("must differ from eye {eye}: the camera looks from eye at target"),
            ));
        };
        if forward.cross(up).length() < PARALLEL_EPSILON {
            return Err(c.invalid(
                &at("up"),
                format!("must not be parallel to the view direction {forward}; [0, 1, 0] is usual"),
            ));
        }
        Ok(Camera {
            eye,
            target,
            up,
            fov,
        })
    }

    /// `[render]`, with the image checked against the limits.
    fn settings(&self, def: crate::format::RenderDef) -> Result<RenderSettings, SceneError> {
        let c = &self.check;
        let at = |k: &str| keys(&["render", k]);
        let mut s = RenderSettings::default();
        for (key, value) in [
            ("width", def.width),
            ("height", def.height),
            ("samples", def.samples),
            ("max_depth", def.max_depth),
        ] {
            if value == Some(0) {
                let why = match key {
                    "samples" => "samples per pixel",
                    "max_depth" => "1 shades the first hit alone",
                    _ => "pixels",
                };
                return Err(c.invalid(&at(key), format!("must be at least 1 ({why}), got 0")));
            }
        }
        s.width = def.width.unwrap_or(s.width);
        s.height = def.height.unwrap_or(s.height);
        s.samples = def.samples.unwrap_or(s.samples);
        s.max_depth = def.max_depth.unwrap_or(s.max_depth);
        s.shadows = def.shadows;
        if let Some(b) = def.background {
            s.background = c.color(&at("background"), b.0)?;
        }
        if let Some(o) = def.output {
            s.output = match o {
                OutputDef::Srgb => OutputTransform::Srgb,
                OutputDef::Linear => OutputTransform::Linear,
            };
        }
        if let Some(m) = def.specular {
            s.specular = match m {
                SpecularDef::Phong => SpecularModel::Phong,
                SpecularDef::Blinn => SpecularModel::Blinn,
            };
        }
        if let Err(e) = self.limits.check_image(s.width, s.height, s.samples) {
            return Err(self.limit(&at(self.image_key(&s, &e)), e));
        }
        Ok(s)
    }

    /// Which `[render]` key a refused image is the fault of.
    fn image_key(&self, s: &RenderSettings, e: &LimitError) -> &'static str {
        if e.what.contains("samples") {
            "samples"
        } else if s.height > self.limits.max_side && s.width <= self.limits.max_side {
            "height"
        } else {
            "width"
        }
    }

    /// A limit error at the key `path`.
    pub fn limit(&self, path: &[crate::locate::Seg], source: LimitError) -> SceneError {
        let (context, key) = crate::locate::describe(path);
        SceneError::Limit {
            location: self.check.src.value_location(path),
            context,
            key,
            limit: Box::new(source),
        }
    }

    /// One `[material.NAME]`.
    fn material(&mut self, name: &str, def: &MaterialDef) -> Result<Material, SceneError> {
        let at = |k: &str| keys(&["material", name, k]);
        let c = &self.check;
        let diffuse = opt_color(c, &at("diffuse"), def.diffuse)?.unwrap_or(DEFAULT_DIFFUSE);
        let mut m = Material {
            name: name.to_owned(),
            ambient: opt_color(c, &at("ambient"), def.ambient)?.unwrap_or(diffuse),
            diffuse,
            specular: opt_color(c, &at("specular"), def.specular)?.unwrap_or(Vec3::ZERO),
            shininess: match def.shininess {
                Some(s) => c.non_negative(&at("shininess"), s)?,
                None => DEFAULT_SHININESS,
            },
            emission: opt_color(c, &at("emission"), def.emission)?.unwrap_or(Vec3::ZERO),
            reflect: opt_color(c, &at("reflect"), def.reflect)?.unwrap_or(Vec3::ZERO),
            transmit: opt_color(c, &at("transmit"), def.transmit)?.unwrap_or(Vec3::ZERO),
            ior: match def.ior {
                Some(n) => c.positive(&at("ior"), n)?,
                None => DEFAULT_IOR,
            },
            ..Material::default()
        };
        m.diffuse_map = self.map(&at("diffuse_map"), &def.diffuse_map, Encoding::Srgb)?;
        m.specular_map = self.map(&at("specular_map"), &def.specular_map, Encoding::Srgb)?;
        m.ambient_map = self.map(&at("ambient_map"), &def.ambient_map, Encoding::Srgb)?;
        m.shininess_map = self.map(&at("shininess_map"), &def.shininess_map, Encoding::Linear)?;
        Ok(m)
    }

    /// A texture map named by a key, relative to the scene's folder.
    fn map(
        &mut self,
        path: &[crate::locate::Seg],
        name: &Option<String>,
        encoding: Encoding,
    ) -> Result<Option<Arc<phong_model::Texture>>, SceneError> {
        let Some(name) = name else {
            return Ok(None);
        };
        let file = self.dir.join(name);
        self.textures.load(&file, encoding).map(Some).map_err(|e| {
            self.check
                .invalid(path, format!("`{}`: {e}", file.display()))
        })
    }
}
