//! `--set-light N:KEY=VALUE`: a scripted edit of one light's parameter before the first frame
//! (what the CI smoke test uses to move a light). `N` counts from 1, as `phong check` and the
//! loader's messages number `[[light]]` tables; `KEY` is a scene-file key of that light's type
//! and `VALUE` is one number or `x,y,z`.

use phong_model::{Light, Vec3};
use thiserror::Error;

/// A parsed `--set-light` edit.
#[derive(Clone, Debug, PartialEq)]
pub struct LightEdit {
    /// 1-based light number.
    pub light: usize,
    /// The key (`position`, `direction`, `diffuse`, `specular`, `ambient`, `color`,
    /// `attenuation`, `range`, `cutoff`, `inner`, `exponent`).
    pub key: String,
    /// The numbers after `=`.
    pub values: Vec<f32>,
}

/// Why a `--set-light` edit was refused.
#[derive(Debug, Error, PartialEq)]
pub enum SetLightError {
    /// Not `N:KEY=VALUE`.
    #[error("--set-light `{0}`: expected N:KEY=VALUE, e.g. 2:position=1,4,3")]
    Syntax(String),
    /// A value that is not a number.
    #[error("--set-light `{spec}`: `{value}` is not a number")]
    Number {
        /// The whole argument.
        spec: String,
        /// The bad part.
        value: String,
    },
    /// No such light.
    #[error("--set-light: light {light} does not exist; the scene has {count} (numbered from 1)")]
    NoLight {
        /// The number given.
        light: usize,
        /// How many lights there are.
        count: usize,
    },
    /// The key does not apply to the light's type or has the wrong number of values.
    #[error("--set-light: light {light} is a {kind} light; `{key}` with {n} value(s) does not apply (valid: {valid})")]
    Key {
        /// The number given.
        light: usize,
        /// The light's type.
        kind: &'static str,
        /// The key given.
        key: String,
        /// How many values were given.
        n: usize,
        /// The keys that would apply.
        valid: &'static str,
    },
}

impl LightEdit {
    /// Parses `N:KEY=V` or `N:KEY=X,Y,Z`.
    pub fn parse(spec: &str) -> Result<LightEdit, SetLightError> {
        let syntax = || SetLightError::Syntax(spec.to_owned());
        let (n, rest) = spec.split_once(':').ok_or_else(syntax)?;
        let (key, values) = rest.split_once('=').ok_or_else(syntax)?;
        let light: usize = n.trim().parse().map_err(|_| syntax())?;
        if light == 0 || key.trim().is_empty() {
            return Err(syntax());
        }
        let values = values
            .split(',')
            .map(|v| {
                v.trim().parse::<f32>().map_err(|_| SetLightError::Number {
                    spec: spec.to_owned(),
                    value: v.to_owned(),
                })
            })
            .collect::<Result<Vec<f32>, _>>()?;
        Ok(LightEdit {
            light,
            key: key.trim().to_owned(),
            values,
        })
    }

    /// Applies the edit to `lights`.
    pub fn apply(&self, lights: &mut [Light]) -> Result<(), SetLightError> {
        let count = lights.len();
        let light = lights
            .get_mut(self.light - 1)
            .ok_or(SetLightError::NoLight {
                light: self.light,
                count,
            })?;
        let v3 = match self.values[..] {
            [x, y, z] => Some(Vec3::new(x, y, z)),
            [g] => Some(Vec3::splat(g)),
            _ => None,
        };
        let one = match self.values[..] {
            [x] => Some(x),
            _ => None,
        };
        let key = self.key.as_str();
        let done = match (light, key) {
            (Light::Ambient(a), "color") => v3.map(|c| a.color = c),
            (Light::Point(p), "position") => v3.map(|v| p.position = v),
            (Light::Spot(s), "position") => v3.map(|v| s.position = v),
            (Light::Directional(d), "direction") => {
                v3.and_then(|v| v.try_normalize()).map(|v| d.direction = v)
            }
            (Light::Spot(s), "direction") => {
                v3.and_then(|v| v.try_normalize()).map(|v| s.direction = v)
            }
            (Light::Point(p), "attenuation") => {
                attenuation(&self.values).map(|a| p.attenuation.coefficients = a)
            }
            (Light::Spot(s), "attenuation") => {
                attenuation(&self.values).map(|a| s.attenuation.coefficients = a)
            }
            (Light::Point(p), "range") => one.map(|r| p.attenuation.range = Some(r)),
            (Light::Spot(s), "range") => one.map(|r| s.attenuation.range = Some(r)),
            (Light::Spot(s), "cutoff") => one.map(|d| s.cone.cos_cutoff = d.to_radians().cos()),
            (Light::Spot(s), "inner") => one.map(|d| s.cone.cos_inner = Some(d.to_radians().cos())),
            (Light::Spot(s), "exponent") => one.map(|e| s.cone.exponent = e),
            (l, "diffuse" | "specular" | "ambient" | "color")
                if !matches!(l, Light::Ambient(_)) =>
            {
                v3.map(|c| set_color(l, key, c))
            }
            _ => None,
        };
        done.ok_or_else(|| {
            let kind = lights_kind(&lights[self.light - 1]);
            SetLightError::Key {
                light: self.light,
                kind: kind.0,
                key: self.key.clone(),
                n: self.values.len(),
                valid: kind.1,
            }
        })
    }
}

/// A light's type name and the keys `--set-light` takes for it.
fn lights_kind(light: &Light) -> (&'static str, &'static str) {
    match light {
        Light::Ambient(_) => ("ambient", "color=R,G,B"),
        Light::Point(_) => (
            "point",
            "position, diffuse, specular, ambient, color (=X,Y,Z), attenuation=A,B,C, range=R",
        ),
        Light::Directional(_) => (
            "directional",
            "direction, diffuse, specular, ambient, color (=X,Y,Z)",
        ),
        Light::Spot(_) => (
            "spot",
            "position, direction, diffuse, specular, ambient, color (=X,Y,Z), attenuation=A,B,C, range, cutoff, inner, exponent",
        ),
    }
}

/// Sets `diffuse`, `specular` or `ambient` of a non-ambient light; `color` sets diffuse and
/// specular together (as the file's `color` does).
fn set_color(light: &mut Light, key: &str, c: Vec3) {
    let (d, s, a) = match light {
        Light::Point(p) => (&mut p.diffuse, &mut p.specular, &mut p.ambient),
        Light::Directional(l) => (&mut l.diffuse, &mut l.specular, &mut l.ambient),
        Light::Spot(l) => (&mut l.diffuse, &mut l.specular, &mut l.ambient),
        Light::Ambient(_) => return,
    };
    match key {
        "diffuse" => *d = c,
        "specular" => *s = c,
        "ambient" => *a = c,
        _ => (*d, *s) = (c, c),
    }
}

/// `[a, b, c]` when all are ≥ 0 and not all 0 (the loader's rule).
fn attenuation(values: &[f32]) -> Option<[f32; 3]> {
    match *values {
        [a, b, c] if a >= 0.0 && b >= 0.0 && c >= 0.0 && a + b + c > 0.0 => Some([a, b, c]),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::{AmbientLight, PointLight};

    fn lights() -> Vec<Light> {
        vec![
            Light::Ambient(AmbientLight {
                color: Vec3::splat(0.1),
            }),
            Light::Point(PointLight::new(Vec3::ZERO)),
        ]
    }

    #[test]
    fn parses_a_position() {
        let e = LightEdit::parse("2:position=1,4.5,-3").expect("valid");
        assert_eq!(e.light, 2);
        assert_eq!(e.key, "position");
        assert_eq!(e.values, vec![1.0, 4.5, -3.0]);
    }

    #[test]
    fn moves_the_numbered_light() {
        let mut l = lights();
        LightEdit::parse("2:position=1,4,3")
            .and_then(|e| e.apply(&mut l))
            .expect("applies");
        assert_eq!(l[1].position(), Some(Vec3::new(1.0, 4.0, 3.0)));
    }

    #[test]
    fn refuses_a_key_the_type_lacks() {
        let mut l = lights();
        let e = LightEdit::parse("1:position=1,4,3").expect("valid syntax");
        let err = e.apply(&mut l).unwrap_err();
        assert!(
            matches!(
                err,
                SetLightError::Key {
                    kind: "ambient",
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn refuses_a_missing_light_and_bad_syntax() {
        let mut l = lights();
        let e = LightEdit::parse("3:position=0,0,0").expect("valid syntax");
        assert_eq!(
            e.apply(&mut l),
            Err(SetLightError::NoLight { light: 3, count: 2 })
        );
        assert!(matches!(
            LightEdit::parse("position=1,2,3"),
            Err(SetLightError::Syntax(_))
        ));
        assert!(matches!(
            LightEdit::parse("1:position=1,x,3"),
            Err(SetLightError::Number { .. })
        ));
    }
}
