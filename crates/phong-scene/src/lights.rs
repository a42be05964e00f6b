//! `[[light]]` tables to [`phong_model::Light`]s, with the defaults and checks of `MODEL.md`:
//!
//! - `color` (1,1,1) and `intensity` 1; `diffuse` and `specular` default to `color·intensity`,
//!   the per-light `ambient` to black. An explicit `diffuse`/`specular` is used as written
//!   (intensity scales `color` only).
//! - `attenuation = [a, b, c]` (default `[1, 0, 0]`): all ≥ 0, not all 0. `range` > 0.
//! - Spot: `cutoff` (degrees, required) in (0, 90]; `inner` (degrees, optional) in [0, cutoff),
//!   where `inner ≥ cutoff` is a warning and the soft edge is dropped; `exponent` ≥ 0 (default 0).
//!   The cone keeps cosines, so degrees are converted exactly once, here.
//! - A key that does not apply to the light's type (`cutoff` on a point light) is an error.

use crate::deser::LIGHT_TYPES;
use crate::errors::{SceneError, Warning};
use crate::format::{LightDef, LightType};
use crate::locate::path_in;
use crate::validate::Check;
use crate::values::{Rgb, Triple};
use glam::Vec3;
use phong_model::{
    AmbientLight, Attenuation, DirectionalLight, Light, PointLight, SpotCone, SpotLight,
};

/// The largest spot cutoff, degrees: a hemisphere.
const MAX_CUTOFF_DEGREES: f32 = 90.0;

/// Resolves every `[[light]]`, in file order; load-time warnings go to `warnings`.
pub(crate) fn resolve_lights(
    check: &Check<'_, '_>,
    defs: &[LightDef],
    warnings: &mut Vec<Warning>,
) -> Result<Vec<Light>, SceneError> {
    defs.iter()
        .enumerate()
        .map(|(i, def)| resolve_light(check, i, def, warnings))
        .collect()
}

/// Fails on the first key the table sets that its type does not take.
pub(crate) fn check_keys(
    check: &Check<'_, '_>,
    table: &str,
    index: usize,
    present: &[&str],
    allowed: &[&str],
    what: &str,
) -> Result<(), SceneError> {
    match present.iter().find(|k| !allowed.contains(k)) {
        Some(k) => Err(check.invalid_key(
            &path_in(table, index, k),
            format!(
                "does not apply to a {what}; a {what} takes {}",
                allowed.join(", ")
            ),
        )),
        None => Ok(()),
    }
}

fn resolve_light(
    check: &Check<'_, '_>,
    i: usize,
    def: &LightDef,
    warnings: &mut Vec<Warning>,
) -> Result<Light, SceneError> {
    let at = |k: &str| path_in("light", i, k);
    let kind = def.kind;
    let what = format!("{} light", kind.name());
    check_keys(check, "light", i, &def.present_keys(), kind.keys(), &what)?;
    let color = opt_color(check, &at("color"), def.color)?.unwrap_or(Vec3::ONE);
    let intensity = match def.intensity {
        Some(x) => check.non_negative(&at("intensity"), x)?,
        None => 1.0,
    };
    let base = color * intensity;
    let diffuse = opt_color(check, &at("diffuse"), def.diffuse)?.unwrap_or(base);
    let specular = opt_color(check, &at("specular"), def.specular)?.unwrap_or(base);
    let ambient = opt_color(check, &at("ambient"), def.ambient)?.unwrap_or(Vec3::ZERO);
    let need = |key: &str, v: Option<Triple>, shape: &str| {
        v.map(|t| t.0).ok_or_else(|| {
            check.invalid(
                &at(key),
                format!("a {what} needs `{key}` = {shape}; the types are {LIGHT_TYPES}"),
            )
        })
    };
    Ok(match kind {
        LightType::Ambient => Light::Ambient(AmbientLight { color: base }),
        LightType::Point => Light::Point(PointLight {
            position: check.vector(
                &at("position"),
                need("position", def.position, "[x, y, z]")?,
            )?,
            diffuse,
            specular,
            ambient,
            attenuation: attenuation(check, i, def)?,
        }),
        LightType::Directional => Light::Directional(DirectionalLight {
            direction: check.direction(
                &at("direction"),
                need(
                    "direction",
                    def.direction,
                    "[x, y, z] (the way the light travels)",
                )?,
            )?,
            diffuse,
            specular,
            ambient,
        }),
        LightType::Spot => {
            let position = check.vector(
                &at("position"),
                need("position", def.position, "[x, y, z]")?,
            )?;
            let direction = check.direction(
                &at("direction"),
                need("direction", def.direction, "[x, y, z] (the cone axis)")?,
            )?;
            Light::Spot(SpotLight {
                position,
                direction,
                diffuse,
                specular,
                ambient,
                attenuation: attenuation(check, i, def)?,
                cone: cone(check, i, def, warnings)?,
            })
        }
    })
}

/// An optional colour, checked.
pub(crate) fn opt_color(
    check: &Check<'_, '_>,
    path: &[crate::locate::Seg],
    c: Option<Rgb>,
) -> Result<Option<Vec3>, SceneError> {
    c.map(|c| check.color(path, c.0)).transpose()
}

/// `attenuation` and `range`, checked.
fn attenuation(check: &Check<'_, '_>, i: usize, def: &LightDef) -> Result<Attenuation, SceneError> {
    let mut att = Attenuation::default();
    if let Some(Triple(v)) = def.attenuation {
        let path = path_in("light", i, "attenuation");
        if !v.is_finite() || v.min_element() < 0.0 {
            return Err(check.invalid(
                &path,
                format!(
                    "must be 3 finite numbers ≥ 0 [a, b, c] (att = 1/(a + b·d + c·d²)), got {v}"
                ),
            ));
        }
        if v == Vec3::ZERO {
            return Err(check.invalid(
                &path,
                "must not be all zero: att = 1/(a + b·d + c·d²) would divide by zero; \
                 [1, 0, 0] is no attenuation, [0, 0, 1] the inverse-square law",
            ));
        }
        att.coefficients = v.to_array();
    }
    if let Some(r) = def.range {
        att.range = Some(check.positive(&path_in("light", i, "range"), r)?);
    }
    Ok(att)
}

/// The spot cone: `cutoff`, `inner` and `exponent`, degrees turned into cosines.
fn cone(
    check: &Check<'_, '_>,
    i: usize,
    def: &LightDef,
    warnings: &mut Vec<Warning>,
) -> Result<SpotCone, SceneError> {
    let at = |k: &str| path_in("light", i, k);
    let cutoff = def.cutoff.ok_or_else(|| {
        check.invalid(
            &at("cutoff"),
            "a spot light needs `cutoff`, the cone's half-angle in degrees, in (0, 90]",
        )
    })?;
    if !(cutoff.is_finite() && cutoff > 0.0 && cutoff <= MAX_CUTOFF_DEGREES) {
        return Err(check.invalid(
            &at("cutoff"),
            format!("must be in (0, 90] degrees (the cone's half-angle), got {cutoff}"),
        ));
    }
    let mut cone = SpotCone::new(cutoff.to_radians());
    if let Some(inner) = def.inner {
        if !(inner.is_finite() && inner >= 0.0) {
            return Err(check.invalid(
                &at("inner"),
                format!("must be in [0, cutoff) degrees (the soft edge's inner cone), got {inner}"),
            ));
        }
        if inner >= cutoff {
            warnings.push(check.warning(
                &at("inner"),
                format!(
                    "inner ({inner}°) is not below cutoff ({cutoff}°), so the soft edge is dropped \
                     and the cone has a hard edge; set inner below cutoff for a soft edge"
                ),
            ));
        } else {
            cone.cos_inner = Some(inner.to_radians().cos());
        }
    }
    if let Some(e) = def.exponent {
        cone.exponent = check.non_negative(&at("exponent"), e)?;
    }
    Ok(cone)
}
