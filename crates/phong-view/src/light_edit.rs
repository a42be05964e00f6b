//! The light editor's model, apart from its widgets: the four light types, a new light of each,
//! and changing a light's type while keeping what the two types share (position, direction,
//! colours, attenuation), so flipping point → spot → point loses nothing the types both have.

use phong_model::{
    AmbientLight, Attenuation, DirectionalLight, Light, PointLight, SpotCone, SpotLight, Vec3,
};

/// The types of `MODEL.md`, in the order the editor lists them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    /// `ambient`.
    Ambient,
    /// `point`.
    Point,
    /// `directional`.
    Directional,
    /// `spot`.
    Spot,
}

/// Every kind, for the editor's type menu.
pub const KINDS: [LightKind; 4] = [
    LightKind::Ambient,
    LightKind::Point,
    LightKind::Directional,
    LightKind::Spot,
];

/// Where a new point or spot light goes when its type had no position (above the origin).
const DEFAULT_POSITION: Vec3 = Vec3::new(0.0, 4.0, 2.0);
/// The way a new directional or spot light points when its type had no direction (down).
const DEFAULT_DIRECTION: Vec3 = Vec3::new(0.0, -1.0, 0.0);
/// A new ambient light's `La` (dim grey, like OpenGL's global ambient).
const DEFAULT_AMBIENT: f32 = 0.2;
/// A new spot light's cutoff half-angle, degrees.
pub const DEFAULT_CUTOFF_DEGREES: f32 = 30.0;

impl LightKind {
    /// The kind of `light`.
    pub fn of(light: &Light) -> LightKind {
        match light {
            Light::Ambient(_) => LightKind::Ambient,
            Light::Point(_) => LightKind::Point,
            Light::Directional(_) => LightKind::Directional,
            Light::Spot(_) => LightKind::Spot,
        }
    }

    /// The name as the scene file spells it.
    pub fn name(self) -> &'static str {
        match self {
            LightKind::Ambient => "ambient",
            LightKind::Point => "point",
            LightKind::Directional => "directional",
            LightKind::Spot => "spot",
        }
    }
}

/// A fresh light of `kind` with the defaults of `MODEL.md` (white, no attenuation).
pub fn new_light(kind: LightKind) -> Light {
    let point = Light::Point(PointLight::new(DEFAULT_POSITION));
    if kind == LightKind::Ambient {
        return Light::Ambient(AmbientLight {
            color: Vec3::splat(DEFAULT_AMBIENT),
        });
    }
    change_kind(&point, kind)
}

/// `light` turned into `kind`, keeping the position, direction, colours and attenuation the
/// old type had, and defaults for what it lacked. An ambient light's colour becomes the
/// diffuse and specular colour, and a light's diffuse colour becomes the ambient `La`.
pub fn change_kind(light: &Light, kind: LightKind) -> Light {
    let (mut diffuse, mut specular, mut ambient) = light.colors();
    if let Light::Ambient(a) = light {
        (diffuse, specular, ambient) = (a.color, a.color, Vec3::ZERO);
    }
    let position = light.position().unwrap_or(DEFAULT_POSITION);
    let direction = match light {
        Light::Directional(d) => d.direction,
        Light::Spot(s) => s.direction,
        _ => DEFAULT_DIRECTION,
    };
    let attenuation = match light {
        Light::Point(p) => p.attenuation,
        Light::Spot(s) => s.attenuation,
        _ => Attenuation::default(),
    };
    match kind {
        LightKind::Ambient => Light::Ambient(AmbientLight { color: diffuse }),
        LightKind::Point => Light::Point(PointLight {
            position,
            diffuse,
            specular,
            ambient,
            attenuation,
        }),
        LightKind::Directional => Light::Directional(DirectionalLight {
            direction,
            diffuse,
            specular,
            ambient,
        }),
        LightKind::Spot => {
            let cone = match light {
                Light::Spot(s) => s.cone,
                _ => SpotCone::new(DEFAULT_CUTOFF_DEGREES.to_radians()),
            };
            Light::Spot(SpotLight {
                position,
                direction,
                diffuse,
                specular,
                ambient,
                attenuation,
                cone,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn warm_point() -> Light {
        Light::Point(PointLight {
            position: Vec3::new(1.0, 2.0, 3.0),
            diffuse: Vec3::new(0.9, 0.5, 0.1),
            specular: Vec3::new(0.3, 0.3, 0.3),
            ambient: Vec3::new(0.01, 0.02, 0.03),
            attenuation: Attenuation {
                coefficients: [1.0, 0.1, 0.01],
                range: Some(9.0),
            },
        })
    }

    #[test]
    fn point_to_spot_keeps_position_colours_and_attenuation() {
        let Light::Spot(s) = change_kind(&warm_point(), LightKind::Spot) else {
            panic!("expected a spot light");
        };
        let Light::Point(p) = warm_point() else {
            unreachable!()
        };
        assert_eq!(s.position, p.position);
        assert_eq!(
            (s.diffuse, s.specular, s.ambient),
            (p.diffuse, p.specular, p.ambient)
        );
        assert_eq!(s.attenuation, p.attenuation);
        // A spot made from a point gets the default 30° cone, pointing down.
        assert!((s.cone.cos_cutoff - 30f32.to_radians().cos()).abs() < 1e-6);
        assert_eq!(s.direction, DEFAULT_DIRECTION);
    }

    #[test]
    fn point_to_spot_and_back_is_the_same_light() {
        let there = change_kind(&warm_point(), LightKind::Spot);
        assert_eq!(change_kind(&there, LightKind::Point), warm_point());
    }

    #[test]
    fn directional_to_spot_keeps_the_direction() {
        let d = Light::Directional(DirectionalLight::new(Vec3::new(1.0, -1.0, 0.0)));
        let Light::Spot(s) = change_kind(&d, LightKind::Spot) else {
            panic!("expected a spot light");
        };
        assert_eq!(s.direction, Vec3::new(1.0, -1.0, 0.0).normalize());
        assert_eq!(s.position, DEFAULT_POSITION);
    }

    #[test]
    fn ambient_colour_becomes_diffuse_and_specular() {
        let a = Light::Ambient(AmbientLight {
            color: Vec3::new(0.2, 0.3, 0.4),
        });
        let p = change_kind(&a, LightKind::Point);
        assert_eq!(
            p.colors(),
            (
                Vec3::new(0.2, 0.3, 0.4),
                Vec3::new(0.2, 0.3, 0.4),
                Vec3::ZERO
            )
        );
        // And back: the diffuse colour is the ambient La again.
        assert_eq!(change_kind(&p, LightKind::Ambient), a);
    }

    #[test]
    fn new_lights_have_their_kind() {
        for kind in KINDS {
            assert_eq!(LightKind::of(&new_light(kind)), kind);
        }
    }
}
