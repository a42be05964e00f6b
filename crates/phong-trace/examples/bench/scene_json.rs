//! Builds a `phong_model::Scene` from a benchmark scene JSON (`bench/scenes/*.json`, format
//! `phong-scene/1`): its camera, lights and materials, and either the analytic spheres and
//! plane or the OBJ mesh it names. (The TOML loader lives in `phong-scene`; the benchmark must
//! not depend on it.)

use crate::obj;
use phong_model::{
    AmbientLight, Attenuation, Camera, DirectionalLight, Light, Material, Object, OutputTransform,
    Plane, PointLight, RenderSettings, Scene, SpecularModel, Sphere, SpotCone, SpotLight, Vec3,
};
use serde_json::Value;
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

fn vec3(v: &Value, key: &str) -> Result<Vec3, String> {
    let a = v[key]
        .as_array()
        .ok_or_else(|| format!("`{key}` is not an array"))?;
    let f = |i: usize| a.get(i).and_then(Value::as_f64).map(|x| x as f32);
    match (f(0), f(1), f(2)) {
        (Some(x), Some(y), Some(z)) => Ok(Vec3::new(x, y, z)),
        _ => Err(format!("`{key}` is not three numbers")),
    }
}

fn num(v: &Value, key: &str) -> Result<f32, String> {
    v[key]
        .as_f64()
        .map(|x| x as f32)
        .ok_or_else(|| format!("`{key}` is not a number"))
}

fn light(l: &Value) -> Result<Light, String> {
    let diffuse = vec3(l, "diffuse")?;
    let specular = vec3(l, "specular")?;
    let attenuation = || -> Result<Attenuation, String> {
        let a = vec3(l, "attenuation")?;
        Ok(Attenuation {
            coefficients: [a.x, a.y, a.z],
            range: None,
        })
    };
    Ok(match l["type"].as_str() {
        Some("point") => Light::Point(PointLight {
            position: vec3(l, "position")?,
            diffuse,
            specular,
            ambient: Vec3::ZERO,
            attenuation: attenuation()?,
        }),
        Some("spot") => Light::Spot(SpotLight {
            position: vec3(l, "position")?,
            direction: vec3(l, "direction")?.normalize(),
            diffuse,
            specular,
            ambient: Vec3::ZERO,
            attenuation: attenuation()?,
            cone: SpotCone::new(num(l, "cutoff_deg")?.to_radians()),
        }),
        Some("directional") => Light::Directional(DirectionalLight {
            direction: vec3(l, "direction")?.normalize(),
            diffuse,
            specular,
            ambient: Vec3::ZERO,
        }),
        other => return Err(format!("unknown light type {other:?}")),
    })
}

/// The scene of `path`: analytic spheres and planes if `analytic`, else its OBJ mesh.
pub fn load(path: &Path, analytic: bool) -> Result<Scene, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc: Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let cam = &doc["camera"];
    let camera = Camera {
        eye: vec3(cam, "eye")?,
        target: vec3(cam, "target")?,
        up: vec3(cam, "up")?,
        fov: num(cam, "fov_y_deg")?.to_radians(),
    };
    let settings = RenderSettings {
        width: num(cam, "width")? as u32,
        height: num(cam, "height")? as u32,
        background: vec3(&doc, "background")?,
        output: OutputTransform::Linear,
        specular: SpecularModel::Phong,
        samples: 1,
        shadows: Some(true),
        max_depth: 1,
        ..RenderSettings::default()
    };
    let mut lights = vec![Light::Ambient(AmbientLight {
        color: vec3(&doc, "ambient")?,
    })];
    for l in doc["lights"].as_array().ok_or("no `lights`")? {
        lights.push(light(l)?);
    }
    let mut materials = Vec::new();
    let mut index = HashMap::new();
    for (name, m) in doc["materials"].as_object().ok_or("no `materials`")? {
        index.insert(name.clone(), materials.len() as u32);
        materials.push(Material {
            name: name.clone(),
            ambient: vec3(m, "ka")?,
            diffuse: vec3(m, "kd")?,
            specular: vec3(m, "ks")?,
            shininess: num(m, "shininess")?,
            ..Material::default()
        });
    }
    let material = |v: &Value| -> Result<u32, String> {
        let name = v["material"].as_str().ok_or("no `material`")?;
        index
            .get(name)
            .copied()
            .ok_or_else(|| format!("unknown material {name}"))
    };
    let mut objects = Vec::new();
    if analytic {
        let a = &doc["analytic"];
        for s in a["spheres"].as_array().ok_or("no analytic spheres")? {
            objects.push(Object::Sphere(Sphere {
                center: vec3(s, "center")?,
                radius: num(s, "radius")?,
                material: material(s)?,
                two_sided: true,
            }));
        }
        for p in a["planes"].as_array().ok_or("no analytic planes")? {
            objects.push(Object::Plane(Plane {
                point: vec3(p, "point")?,
                normal: vec3(p, "normal")?.normalize(),
                material: material(p)?,
                two_sided: true,
            }));
        }
    } else {
        let file = doc["mesh"].as_str().ok_or("no `mesh`")?;
        let obj_path = path.with_file_name(file);
        let mesh = obj::load(&obj_path, &index)?;
        objects.push(Object::Mesh(Arc::new(mesh)));
    }
    Ok(Scene {
        camera,
        settings,
        lights,
        materials,
        objects,
    })
}
