//! The `--json` form of `phong explain`: a stable nested structure for tools.
//!
//! Top level: `pixel`, `image`, `samples`, `sample_offset` (of sample 1), `ray`, `hit` (or
//! `null` for a miss), `lights[]`, `emission`, `ambient`, `diffuse`, `specular`, `local`,
//! `reflection{weight, contribution, path}`, `refraction{…}` (or `null`), `sum` (sample 1's
//! radiance), `other_samples[]`, `mean`, `final_linear`, `final_rgb8`, `backend_value{backend,
//! linear, rgb8, agrees}`, `warnings[]`. A `path` has the same fields as the top level from
//! `ray` to `sum`, one bounce deeper. Colours and vectors are `[x, y, z]`; an infinite distance
//! (a directional light) is `null`.

use super::Report;
use phong_model::Vec3;
use phong_trace::explain::{Bounce, HitExplanation, LightExplanation, PathStep, Visibility};
use serde_json::{json, Map, Value};

fn v(c: Vec3) -> Value {
    json!([c.x, c.y, c.z])
}

/// The report as one JSON object.
pub fn report(r: &Report<'_>) -> Value {
    let e = &r.explanation;
    let s = &r.scene.settings;
    let mut top = Map::new();
    top.insert("pixel".into(), json!([e.x, e.y]));
    top.insert("image".into(), json!([s.width, s.height]));
    top.insert("samples".into(), json!(e.samples.len()));
    top.insert("specular_model".into(), json!(s.specular.name()));
    top.insert("output".into(), json!(s.output.name()));
    if let Some(first) = e.samples.first() {
        top.insert(
            "sample_offset".into(),
            json!([first.offset.0, first.offset.1]),
        );
        if let Value::Object(fields) = path(&first.path) {
            top.extend(fields);
        }
    }
    let others: Vec<Value> = e
        .samples
        .iter()
        .skip(1)
        .map(|s| {
            json!({
                "offset": [s.offset.0, s.offset.1],
                "object": s.path.hit.as_ref().map(|h| h.object),
                "radiance": v(s.path.radiance),
            })
        })
        .collect();
    top.insert("other_samples".into(), Value::Array(others));
    top.insert("mean".into(), v(e.color));
    top.insert("final_linear".into(), v(e.color));
    top.insert("final_rgb8".into(), json!(r.rgb8));
    top.insert(
        "backend_value".into(),
        json!({
            "backend": r.backend.name,
            "linear": v(r.backend.linear),
            "rgb8": r.backend.rgb8,
            "agrees": r.agrees(),
        }),
    );
    top.insert("warnings".into(), json!(r.warnings));
    Value::Object(top)
}

/// One ray: `ray`, `depth`, `hit`, the terms, the bounces and `sum`.
fn path(p: &PathStep) -> Value {
    let mut m = Map::new();
    m.insert(
        "ray".into(),
        json!({"origin": v(p.ray.origin), "direction": v(p.ray.dir)}),
    );
    m.insert("depth".into(), json!(p.depth));
    match &p.hit {
        None => {
            m.insert("hit".into(), Value::Null);
            m.insert("background".into(), v(p.radiance));
        }
        Some(h) => hit(h, &mut m),
    }
    m.insert("sum".into(), v(p.radiance));
    Value::Object(m)
}

fn hit(h: &HitExplanation, m: &mut Map<String, Value>) {
    let s = &h.surface;
    let mat = &h.material;
    m.insert(
        "hit".into(),
        json!({
            "object": h.object,
            "triangle": h.triangle,
            "primitive": h.primitive,
            "t": h.t,
            "material": s.material,
            "point": v(s.position),
            "normal": v(h.normal),
            "shading_normal": v(s.shading_normal),
            "geometric_normal": v(s.geometric_normal),
            "uv": s.uv.map(|uv| [uv.x, uv.y]),
            "view": v(h.view),
            "front": h.front,
            "two_sided": s.two_sided,
            "coefficients": {
                "ka": v(mat.ambient), "kd": v(mat.diffuse), "ks": v(mat.specular),
                "shininess": mat.shininess, "ke": v(mat.emission),
            },
            "masked": h.mask.is_some(),
        }),
    );
    m.insert(
        "lights".into(),
        Value::Array(h.lights.iter().map(light).collect()),
    );
    m.insert("emission".into(), v(h.terms.emission));
    m.insert("ambient".into(), v(h.terms.ambient));
    m.insert("diffuse".into(), v(h.terms.diffuse));
    m.insert("specular".into(), v(h.terms.specular));
    m.insert("local".into(), v(h.local));
    m.insert("reflection".into(), bounce(h.reflection.as_ref()));
    m.insert("refraction".into(), bounce(h.refraction.as_ref()));
    m.insert(
        "total_internal_reflection".into(),
        json!(h.total_internal_reflection),
    );
    m.insert("depth_limited".into(), json!(h.depth_limited));
}

fn bounce(b: Option<&Bounce>) -> Value {
    match b {
        None => Value::Null,
        Some(b) => json!({
            "weight": v(b.weight),
            "contribution": v(b.contribution),
            "path": path(&b.path),
        }),
    }
}

fn light(l: &LightExplanation) -> Value {
    let visible = match l.visibility {
        Visibility::NotAsked => json!(null),
        Visibility::ShadowsOff | Visibility::Visible => json!(true),
        Visibility::Blocked(_) => json!(false),
    };
    let blocker = match l.visibility {
        Visibility::Blocked(k) => json!(k),
        _ => Value::Null,
    };
    json!({
        "index": l.index,
        "type": l.kind,
        "kept": l.kept,
        "l": l.sample.map(|s| v(s.l)),
        "d": l.sample.map(|s| s.distance),
        "att": l.attenuation,
        "spot": l.spot,
        "n_dot_l": l.n_dot_l,
        "r_or_h": v(l.r_or_h),
        "cos_specular": l.cos_specular,
        "visible": visible,
        "blocked_by": blocker,
        "ambient": v(l.terms.ambient),
        "diffuse": v(l.terms.diffuse),
        "specular": v(l.terms.specular),
    })
}
