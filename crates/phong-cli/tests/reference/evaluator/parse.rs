//! Parsing a scene document (`toml::Table`) into the evaluator's scene, with MODEL.md's defaults.
//!
//! Written from MODEL.md alone (no phong crate is used), so that a misreading of the contract by
//! the loader shows up as a disagreement instead of being shared. Only spheres and planes are
//! supported: that is what the reference scenes use. Unknown keys are errors here too, so a typo
//! in a reference scene cannot silently fall back to a default on one side only.

use super::fields::{
    array_of_tables, check_keys, opt_bool, opt_int, opt_num, opt_str, opt_vec, req_dir, req_num,
    req_vec, table,
};
use super::scene::{
    err, Camera, Light, LocalLight, Material, Object, Render, Result, Scene, SceneError, Shape,
    Source, Spot,
};
use super::vec3::V3;
use toml::{Table, Value};

/// MODEL.md: kd defaults to (0.8, 0.8, 0.8).
const DEFAULT_DIFFUSE: V3 = V3::new(0.8, 0.8, 0.8);
/// MODEL.md: α defaults to 32.
const DEFAULT_SHININESS: f64 = 32.0;
/// MODEL.md: ior defaults to 1.5.
const DEFAULT_IOR: f64 = 1.5;
/// MODEL.md: `max_depth` defaults to 5.
const DEFAULT_MAX_DEPTH: u32 = 5;
/// MODEL.md: attenuation `[1, 0, 0]` (none) by default.
const DEFAULT_ATTENUATION: [f64; 3] = [1.0, 0.0, 0.0];
/// MODEL.md: the spot cut-off must lie in (0, 90] degrees.
const MAX_CUTOFF_DEG: f64 = 90.0;

/// Parses a whole scene document.
pub fn parse_scene(text: &str) -> Result<Scene> {
    let doc: Table = text.parse().map_err(|e| SceneError(format!("TOML: {e}")))?;
    check_keys(
        &doc,
        &["camera", "render", "light", "material", "object"],
        "top level",
    )?;
    let camera = parse_camera(table(&doc, "camera", "top level")?)?;
    let render = parse_render(table(&doc, "render", "top level")?)?;
    let mut lights = Vec::new();
    for entry in array_of_tables(&doc, "light")? {
        lights.push(parse_light(entry)?);
    }
    let materials = match doc.get("material") {
        None => Table::new(),
        Some(Value::Table(t)) => t.clone(),
        Some(_) => return err("`material` must be a table of tables"),
    };
    let mut objects = Vec::new();
    for entry in array_of_tables(&doc, "object")? {
        objects.push(parse_object(entry, &materials)?);
    }
    Ok(Scene {
        camera,
        render,
        lights,
        objects,
    })
}

fn parse_camera(t: &Table) -> Result<Camera> {
    check_keys(t, &["eye", "target", "up", "fov"], "[camera]")?;
    Ok(Camera {
        eye: req_vec(t, "eye", "[camera]")?,
        target: req_vec(t, "target", "[camera]")?,
        up: req_vec(t, "up", "[camera]")?,
        fov_deg: req_num(t, "fov", "[camera]")?,
    })
}

fn parse_render(t: &Table) -> Result<Render> {
    const CTX: &str = "[render]";
    check_keys(
        t,
        &[
            "width",
            "height",
            "background",
            "output",
            "specular",
            "samples",
            "shadows",
            "max_depth",
        ],
        CTX,
    )?;
    let blinn = match opt_str(t, "specular", CTX)?.unwrap_or("phong") {
        "phong" => false,
        "blinn" => true,
        other => return err(format!("{CTX}: unknown specular model `{other}`")),
    };
    // Several samples are spread over the pixel in a pattern MODEL.md leaves open, so the
    // evaluator can only reproduce the one-sample (pixel centre) image exactly.
    let samples = opt_int(t, "samples", CTX)?.unwrap_or(1);
    if samples != 1 {
        return err(format!("{CTX}: the evaluator supports samples = 1 only"));
    }
    let max_depth = opt_int(t, "max_depth", CTX)?.map_or(Ok(DEFAULT_MAX_DEPTH), |d| {
        u32::try_from(d)
            .ok()
            .filter(|&d| d >= 1)
            .ok_or_else(|| SceneError(format!("{CTX}: bad max_depth {d}")))
    })?;
    let dim = |key: &str| -> Result<u32> {
        let v =
            opt_int(t, key, CTX)?.ok_or_else(|| SceneError(format!("{CTX}: `{key}` missing")))?;
        u32::try_from(v)
            .ok()
            .filter(|&v| v > 0)
            .ok_or_else(|| SceneError(format!("{CTX}: bad {key} {v}")))
    };
    Ok(Render {
        width: dim("width")?,
        height: dim("height")?,
        background: opt_vec(t, "background", CTX)?.unwrap_or(V3::ZERO),
        blinn,
        shadows: opt_bool(t, "shadows", CTX)?.unwrap_or(true),
        max_depth,
    })
}

fn parse_light(t: &Table) -> Result<Light> {
    let kind = opt_str(t, "type", "[[light]]")?.unwrap_or("");
    let ctx = format!("[[light]] type = \"{kind}\"");
    let ctx = ctx.as_str();
    let common = ["type", "color", "intensity"];
    let per_light = ["diffuse", "specular", "ambient"];
    let positional = ["position", "attenuation", "range"];
    let allowed: Vec<&str> = match kind {
        "ambient" => common.to_vec(),
        "directional" => [&common[..], &per_light, &["direction"]].concat(),
        "point" => [&common[..], &per_light, &positional].concat(),
        "spot" => [
            &common[..],
            &per_light,
            &positional,
            &["direction", "cutoff", "inner", "exponent"],
        ]
        .concat(),
        other => return err(format!("[[light]]: unknown type `{other}`")),
    };
    check_keys(t, &allowed, ctx)?;
    let color = opt_vec(t, "color", ctx)?.unwrap_or(V3::ONE);
    let intensity = opt_num(t, "intensity", ctx)?.unwrap_or(1.0);
    let scaled = color * intensity;
    if kind == "ambient" {
        return Ok(Light::Ambient(scaled));
    }
    let source = if kind == "directional" {
        Source::Direction(req_dir(t, "direction", ctx)?)
    } else {
        Source::Position(req_vec(t, "position", ctx)?)
    };
    let attenuation = match opt_vec(t, "attenuation", ctx)? {
        None => DEFAULT_ATTENUATION,
        Some(a) => {
            let abc = a.to_array();
            if abc.iter().any(|&k| k < 0.0) || abc.iter().all(|&k| k == 0.0) {
                return err(format!("{ctx}: attenuation must be ≥ 0 and not all zero"));
            }
            abc
        }
    };
    let spot = if kind == "spot" {
        let cutoff = req_num(t, "cutoff", ctx)?;
        if !(cutoff > 0.0 && cutoff <= MAX_CUTOFF_DEG) {
            return err(format!("{ctx}: cutoff must be in (0, 90]"));
        }
        let inner = opt_num(t, "inner", ctx)?;
        if inner.is_some_and(|i| i.is_nan() || i >= cutoff) {
            return err(format!("{ctx}: inner must be < cutoff"));
        }
        Some(Spot {
            axis: req_dir(t, "direction", ctx)?,
            cos_cutoff: cutoff.to_radians().cos(),
            cos_inner: inner.map(|i| i.to_radians().cos()),
            exponent: opt_num(t, "exponent", ctx)?.unwrap_or(0.0),
        })
    } else {
        None
    };
    Ok(Light::Local(LocalLight {
        source,
        ambient: opt_vec(t, "ambient", ctx)?.unwrap_or(V3::ZERO),
        diffuse: opt_vec(t, "diffuse", ctx)?.unwrap_or(scaled),
        specular: opt_vec(t, "specular", ctx)?.unwrap_or(scaled),
        attenuation,
        range: opt_num(t, "range", ctx)?,
        spot,
    }))
}

/// Parses one `[material.NAME]` table with every MODEL.md default.
pub fn parse_material(t: &Table, ctx: &str) -> Result<Material> {
    check_keys(
        t,
        &[
            "ambient",
            "diffuse",
            "specular",
            "shininess",
            "emission",
            "reflect",
            "transmit",
            "ior",
        ],
        ctx,
    )?;
    let diffuse = opt_vec(t, "diffuse", ctx)?.unwrap_or(DEFAULT_DIFFUSE);
    Ok(Material {
        // MODEL.md: ka defaults to the material's own kd.
        ambient: opt_vec(t, "ambient", ctx)?.unwrap_or(diffuse),
        diffuse,
        specular: opt_vec(t, "specular", ctx)?.unwrap_or(V3::ZERO),
        shininess: opt_num(t, "shininess", ctx)?.unwrap_or(DEFAULT_SHININESS),
        emission: opt_vec(t, "emission", ctx)?.unwrap_or(V3::ZERO),
        reflect: opt_vec(t, "reflect", ctx)?.unwrap_or(V3::ZERO),
        transmit: opt_vec(t, "transmit", ctx)?.unwrap_or(V3::ZERO),
        ior: opt_num(t, "ior", ctx)?.unwrap_or(DEFAULT_IOR),
    })
}

fn parse_object(t: &Table, materials: &Table) -> Result<Object> {
    let kind = opt_str(t, "type", "[[object]]")?.unwrap_or("");
    let ctx = format!("[[object]] type = \"{kind}\"");
    let ctx = ctx.as_str();
    let shape = match kind {
        "sphere" => {
            check_keys(
                t,
                &["type", "center", "radius", "material", "two_sided"],
                ctx,
            )?;
            let radius = req_num(t, "radius", ctx)?;
            if radius.is_nan() || radius <= 0.0 {
                return err(format!("{ctx}: radius must be > 0"));
            }
            Shape::Sphere {
                center: req_vec(t, "center", ctx)?,
                radius,
            }
        }
        "plane" => {
            check_keys(
                t,
                &["type", "point", "normal", "material", "two_sided"],
                ctx,
            )?;
            Shape::Plane {
                point: req_vec(t, "point", ctx)?,
                normal: req_dir(t, "normal", ctx)?,
            }
        }
        other => return err(format!("[[object]]: the evaluator has no `{other}`")),
    };
    let material = match opt_str(t, "material", ctx)? {
        None => parse_material(&Table::new(), "default material")?,
        Some(name) => match materials.get(name) {
            Some(Value::Table(m)) => parse_material(m, &format!("[material.{name}]"))?,
            _ => return err(format!("{ctx}: no material `{name}`")),
        },
    };
    Ok(Object {
        shape,
        material,
        two_sided: opt_bool(t, "two_sided", ctx)?.unwrap_or(true),
    })
}
