//! The human-readable form of `phong explain`: one block per ray, indented per bounce.

use super::Report;
use phong_model::{Scene, SpecularModel, Vec3};
use phong_trace::explain::{HitExplanation, LightExplanation, PathStep, Visibility};
use std::fmt::Write;

/// Spaces per bounce level.
const INDENT: usize = 2;

/// A vector or colour as `(x, y, z)` with four decimals.
pub fn v3(v: Vec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

/// A number with four decimals, or `∞`.
pub fn num(x: f32) -> String {
    if x.is_infinite() {
        "∞".to_owned()
    } else {
        format!("{x:.4}")
    }
}

/// How an object is named in messages: its type and `[[object]] #N`.
pub fn object_name(scene: &Scene, k: usize) -> String {
    let kind = scene.objects.get(k).map_or("object", |o| o.type_name());
    format!("{kind} [[object]] #{}", k + 1)
}

/// The whole report.
pub fn report(r: &Report<'_>) -> String {
    let scene = r.scene;
    let s = &scene.settings;
    let e = &r.explanation;
    let mut out = String::new();
    let samples = e.samples.len();
    let _ = writeln!(
        out,
        "pixel ({}, {}) of {}×{}: {samples} sample{}, {} specular, shadows {}, max_depth {}",
        e.x,
        e.y,
        s.width,
        s.height,
        if samples == 1 { "" } else { "s" },
        s.specular.name(),
        if scene.shadows(true) { "on" } else { "off" },
        s.max_depth
    );
    if let Some(first) = e.samples.first() {
        if samples > 1 {
            let _ = writeln!(
                out,
                "sample 1 of {samples}, at ({:.4}, {:.4}) in the pixel:",
                first.offset.0, first.offset.1
            );
        }
        path(&mut out, scene, &first.path, 0, "camera ray");
        for (k, other) in e.samples.iter().enumerate().skip(1) {
            let what = match &other.path.hit {
                Some(h) => object_name(scene, h.object),
                None => "the background".to_owned(),
            };
            let _ = writeln!(
                out,
                "sample {} at ({:.4}, {:.4}): {} ({what})",
                k + 1,
                other.offset.0,
                other.offset.1,
                v3(other.path.radiance)
            );
        }
    }
    if samples > 1 {
        let _ = writeln!(out, "mean of {samples} samples: {}", v3(e.color));
    }
    let [r8, g8, b8] = r.rgb8;
    let _ = writeln!(
        out,
        "final: linear {} → {} 8-bit ({r8}, {g8}, {b8})",
        v3(e.color),
        s.output.name()
    );
    let b = &r.backend;
    let [br, bg, bb] = b.rgb8;
    let verdict = if r.agrees() {
        "the same".to_owned()
    } else {
        "DIFFERENT from the explanation (back ends agree within 2/255 except at silhouettes)"
            .to_owned()
    };
    let _ = writeln!(
        out,
        "{} back end wrote: linear {} → ({br}, {bg}, {bb}): {verdict}",
        b.name,
        v3(b.linear)
    );
    for w in &r.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}

/// One ray and what it saw, at `level` of indentation.
fn path(out: &mut String, scene: &Scene, p: &PathStep, level: usize, what: &str) {
    let pad = " ".repeat(level * INDENT);
    let _ = writeln!(
        out,
        "{pad}{what}: origin {} direction {}",
        v3(p.ray.origin),
        v3(p.ray.dir)
    );
    match &p.hit {
        None => {
            let _ = writeln!(
                out,
                "{pad}  misses everything: background {}",
                v3(p.radiance)
            );
        }
        Some(h) => hit(out, scene, h, level + 1),
    }
}

/// One hit, at `level`.
fn hit(out: &mut String, scene: &Scene, h: &HitExplanation, level: usize) {
    let pad = " ".repeat(level * INDENT);
    let sf = &h.surface;
    let mat_name = scene
        .materials
        .get(sf.material as usize)
        .map_or("?", |m| m.name.as_str());
    let tri = h
        .triangle
        .map(|t| format!(" triangle {t}"))
        .unwrap_or_default();
    let _ = writeln!(
        out,
        "{pad}hit {}{tri} at t = {}, material `{mat_name}`",
        object_name(scene, h.object),
        num(h.t)
    );
    let uv = sf.uv.map_or("none".to_owned(), |uv| {
        format!("({:.4}, {:.4})", uv.x, uv.y)
    });
    let flipped = if h.normal != sf.shading_normal {
        " (flipped to face the viewer)"
    } else {
        ""
    };
    let _ = writeln!(out, "{pad}point {}, uv {uv}", v3(sf.position));
    let _ = writeln!(
        out,
        "{pad}n {}{flipped}, geometric {}, v {}{}",
        v3(h.normal),
        v3(sf.geometric_normal),
        v3(h.view),
        if h.front {
            ""
        } else {
            ", one-sided back face: emission and ambient only"
        }
    );
    let m = &h.material;
    let _ = writeln!(
        out,
        "{pad}ka {} kd {} ks {} α {} ke {}",
        v3(m.ambient),
        v3(m.diffuse),
        v3(m.specular),
        m.shininess,
        v3(m.emission)
    );
    if let Some(mask) = &h.mask {
        let _ = writeln!(out, "{pad}pass mask here: {mask:?}");
    }
    for l in &h.lights {
        light(out, scene, l, level + 1);
    }
    let _ = writeln!(out, "{pad}emission {}", v3(h.terms.emission));
    let _ = writeln!(
        out,
        "{pad}ambient {} + diffuse {} + specular {}",
        v3(h.terms.ambient),
        v3(h.terms.diffuse),
        v3(h.terms.specular)
    );
    let _ = writeln!(out, "{pad}local {}", v3(h.local));
    if let Some(b) = &h.reflection {
        let tir = if h.total_internal_reflection {
            " (kt added: total internal reflection)"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "{pad}reflection: weight {}{tir} × {} = {}",
            v3(b.weight),
            v3(b.path.radiance),
            v3(b.contribution)
        );
        path(out, scene, &b.path, level + 1, "mirror ray");
    }
    if let Some(b) = &h.refraction {
        let _ = writeln!(
            out,
            "{pad}refraction: weight {} × {} = {}",
            v3(b.weight),
            v3(b.path.radiance),
            v3(b.contribution)
        );
        path(out, scene, &b.path, level + 1, "refracted ray");
    }
    if h.depth_limited {
        let _ = writeln!(
            out,
            "{pad}(max_depth reached: no mirror or refracted ray from here)"
        );
    }
    let _ = writeln!(out, "{pad}sum {}", v3(h.total));
}

/// One light's line and terms, at `level`.
fn light(out: &mut String, scene: &Scene, l: &LightExplanation, level: usize) {
    let pad = " ".repeat(level * INDENT);
    let head = format!("{pad}light {} ({})", l.index + 1, l.kind);
    if !l.kept {
        let _ = writeln!(out, "{head}: left out by the pass");
        return;
    }
    let Some(sample) = l.sample else {
        let _ = writeln!(out, "{head}: ambient {}", v3(l.terms.ambient));
        return;
    };
    let vector = match scene.settings.specular {
        SpecularModel::Phong => "r",
        SpecularModel::Blinn => "h",
    };
    let dot = match scene.settings.specular {
        SpecularModel::Phong => "r·v",
        SpecularModel::Blinn => "n·h",
    };
    let _ = writeln!(
        out,
        "{head}: l {} d {} att {} spot {} n·l {} {vector} {} {dot} {} visible {}",
        v3(sample.l),
        num(sample.distance),
        num(l.attenuation),
        num(l.spot),
        num(l.n_dot_l),
        v3(l.r_or_h),
        num(l.cos_specular),
        visibility(scene, l.visibility)
    );
    let _ = writeln!(
        out,
        "{pad}  ambient {} diffuse {} specular {}",
        v3(l.terms.ambient),
        v3(l.terms.diffuse),
        v3(l.terms.specular)
    );
}

/// A visibility in words.
pub fn visibility(scene: &Scene, v: Visibility) -> String {
    match v {
        Visibility::NotAsked => "not asked (no diffuse or specular possible)".to_owned(),
        Visibility::ShadowsOff => "yes (shadows off)".to_owned(),
        Visibility::Visible => "yes".to_owned(),
        Visibility::Blocked(Some(k)) => format!("no, blocked by {}", object_name(scene, k)),
        Visibility::Blocked(None) => "no, blocked".to_owned(),
    }
}
