//! Whitted-style recursion around the one normative formula (`phong_model::shade`):
//!
//! ```text
//! I_total = I + kr ⊙ trace(reflect(d, n)) + kt ⊙ trace(refract(d, n, ior))
//! ```
//!
//! `max_depth` is the most surfaces one path may hit: a hit at depth `d < max_depth` spawns the
//! secondary rays at depth `d + 1`. Total internal reflection adds `kt` to the reflected ray's
//! weight. Directions use the shading normal; ray origins are offset along the geometric
//! normal by `eps = 1e-4 · max(1, max_abs_component(p))`, to the side the new ray goes.
//!
//! `scene.settings.terms` ([`phong_model::TermMask`]) applies at the camera ray's first hit
//! (depth 1) only: the local terms through `shade_masked`, `kr` under its reflection flag, `kt`
//! under its transmission flag (also where total internal reflection sends `kt` along the mirror
//! ray). Deeper hits use the whole model. The whole-model mask takes the unmasked path.

use crate::accel::Accel;
use crate::ray::{offset_epsilon, Ray};
use crate::surface::SurfaceHit;
use glam::Vec3;
use phong_model::{
    shade, shade_masked, Color, LightSample, Scene, ShadingMaterial, SurfacePoint, TermMask,
};
use std::cell::Cell;

/// Rays cast besides the primary ones, counted per worker and summed after the frame.
#[derive(Debug, Default)]
pub(crate) struct Counters {
    /// Shadow rays.
    pub shadow: Cell<u64>,
    /// Reflection and refraction rays.
    pub secondary: Cell<u64>,
}

impl Counters {
    fn bump(c: &Cell<u64>) {
        c.set(c.get() + 1);
    }
}

/// The scene, its geometry and the switches that every shading call reads.
pub(crate) struct Shader<'a> {
    /// The scene (lights, materials, settings).
    pub scene: &'a Scene,
    /// Its geometry.
    pub accel: &'a Accel,
    /// Hard shadows on or off.
    pub shadows: bool,
}

/// The shadow ray of `sample` at `s`: from `p + eps·n_f` (the geometric normal flipped to the
/// light's side) along `l`, ending `eps` short of the light (never for a directional one).
#[inline]
pub(crate) fn shadow_ray(s: &SurfaceHit, sample: &LightSample) -> Ray {
    let eps = offset_epsilon(s.position);
    let n = s.geometric_normal;
    let n_f = if n.dot(sample.l) < 0.0 { -n } else { n };
    Ray::segment(s.position + eps * n_f, sample.l, sample.distance - eps)
}

/// A secondary ray from `p` along `dir`, its origin offset by `eps` along `n_geom` to the
/// side `dir` goes.
#[inline]
pub(crate) fn secondary_ray(p: Vec3, dir: Vec3, n_geom: Vec3, eps: f32) -> Ray {
    let side = if dir.dot(n_geom) < 0.0 {
        -n_geom
    } else {
        n_geom
    };
    Ray::new(p + eps * side, dir)
}

/// The refracted direction for incoming `d` at a surface with outward normal `n_o`, or `None`
/// for total internal reflection: entering where `d·n_o < 0` (`η = 1/ior`, `n = n_o`), else
/// leaving (`η = ior`, `n = −n_o`); `cos_i = −d·n`, `k = 1 − η²(1 − cos_i²)`,
/// `t = η·d + (η·cos_i − √k)·n`.
pub(crate) fn refract(d: Vec3, n_o: Vec3, ior: f32) -> Option<Vec3> {
    let (eta, n) = if d.dot(n_o) < 0.0 {
        (1.0 / ior, n_o)
    } else {
        (ior, -n_o)
    };
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    (k >= 0.0).then(|| (eta * d + (eta * cos_i - k.sqrt()) * n).normalize_or(d))
}

/// The mirror direction `d − 2(d·n)n`.
pub(crate) fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    (d - 2.0 * d.dot(n) * n).normalize_or(d)
}

impl Shader<'_> {
    /// The radiance arriving along `ray` whose hit would be the `depth`-th surface of its path.
    pub fn trace(&self, ray: &Ray, depth: u32, counters: &Counters) -> Color {
        match self.accel.intersect(ray) {
            None => self.scene.settings.background,
            Some(hit) => {
                let s = self.accel.surface(ray, &hit);
                self.shade_hit(ray, &s, depth, counters, |_, _| None)
            }
        }
    }

    /// The surface point `shade` reads at `s` seen along `ray`.
    pub fn surface_point(ray: &Ray, s: &SurfaceHit) -> SurfacePoint {
        SurfacePoint {
            position: s.position,
            normal: s.shading_normal,
            view: -ray.dir,
            two_sided: s.two_sided,
        }
    }

    /// The material coefficients at `s` (its texture maps where it has a texture coordinate).
    pub fn material(&self, s: &SurfaceHit) -> ShadingMaterial {
        let m = &self.scene.materials[s.material as usize];
        match s.uv {
            Some(uv) => m.at(uv),
            None => m.untextured(),
        }
    }

    /// The mask in force at a hit of `depth`: the scene's at the camera ray's first hit, `None`
    /// (the whole model) deeper or where the scene's mask is the whole model.
    #[inline]
    pub fn mask_at(&self, depth: u32) -> Option<&TermMask> {
        let terms = &self.scene.settings.terms;
        (depth == 1 && !terms.is_all()).then_some(terms)
    }

    /// What a camera ray that misses shows: the background, unless the mask drops emission
    /// (which owns it).
    #[inline]
    pub fn primary_background(&self) -> Color {
        match self.mask_at(1) {
            Some(m) if !m.emission => Color::ZERO,
            _ => self.scene.settings.background,
        }
    }

    /// The weights of the mirror and refracted rays at a hit of material `m`, arriving along
    /// `dir` with shading normal `n`, under `mask`: `(kr [+ kt under total internal
    /// reflection], Some((kt, refracted direction)))`.
    #[inline]
    pub fn secondary_weights(
        m: &phong_model::Material,
        dir: Vec3,
        n: Vec3,
        mask: Option<&TermMask>,
    ) -> (Color, Option<(Color, Vec3)>) {
        let (keep_r, keep_t) = mask.map_or((true, true), |m| (m.reflection, m.transmission));
        let kr = if keep_r { m.reflect } else { Vec3::ZERO };
        let kt = if keep_t { m.transmit } else { Vec3::ZERO };
        let mut reflect_weight = kr;
        let mut refracted = None;
        if kt != Vec3::ZERO {
            match refract(dir, n, m.ior) {
                Some(t) => refracted = Some((kt, t)),
                None => reflect_weight += kt,
            }
        }
        (reflect_weight, refracted)
    }

    /// `I_total` at the `depth`-th surface `s` of a path arriving along `ray`.
    ///
    /// `known(j, sample)` may answer light `j`'s visibility from shadow rays already cast (a
    /// packet); where it returns `None` a shadow ray is cast here.
    pub fn shade_hit(
        &self,
        ray: &Ray,
        s: &SurfaceHit,
        depth: u32,
        counters: &Counters,
        mut known: impl FnMut(usize, &LightSample) -> Option<bool>,
    ) -> Color {
        let point = Self::surface_point(ray, s);
        let settings = &self.scene.settings;
        let mut visible = |j: usize, sample: &LightSample| {
            if !self.shadows {
                return true;
            }
            known(j, sample).unwrap_or_else(|| {
                Counters::bump(&counters.shadow);
                !self.accel.occluded(&shadow_ray(s, sample))
            })
        };
        let material = self.material(s);
        let mask = self.mask_at(depth);
        let local = match mask {
            None => shade(
                &point,
                &material,
                &self.scene.lights,
                settings.specular,
                &mut visible,
            ),
            Some(mask) => shade_masked(
                &point,
                &material,
                &self.scene.lights,
                settings.specular,
                mask,
                &mut visible,
            ),
        };
        if depth >= settings.max_depth {
            return local;
        }
        let m = &self.scene.materials[s.material as usize];
        let (reflect_weight, refracted) =
            Self::secondary_weights(m, ray.dir, s.shading_normal, mask);
        let eps = offset_epsilon(s.position);
        let mut total = local;
        if reflect_weight != Vec3::ZERO {
            let r = reflect(ray.dir, s.shading_normal);
            Counters::bump(&counters.secondary);
            let ray = secondary_ray(s.position, r, s.geometric_normal, eps);
            total += reflect_weight * self.trace(&ray, depth + 1, counters);
        }
        if let Some((kt, t)) = refracted {
            Counters::bump(&counters.secondary);
            let ray = secondary_ray(s.position, t, s.geometric_normal, eps);
            total += kt * self.trace(&ray, depth + 1, counters);
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Straight down onto a horizontal mirror, the ray comes straight back up; at 45° it
    /// leaves at 45° on the other side.
    #[test]
    fn reflection_mirrors_about_the_normal() {
        assert_eq!(reflect(Vec3::NEG_Y, Vec3::Y), Vec3::Y);
        let d = Vec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(d, Vec3::Y);
        assert!((r - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
    }

    /// At normal incidence light goes straight through, entering or leaving.
    #[test]
    fn normal_incidence_goes_straight() {
        let close = |a: Option<Vec3>, b: Vec3| a.is_some_and(|a| (a - b).length() < 1e-6);
        assert!(close(refract(Vec3::NEG_Y, Vec3::Y, 1.5), Vec3::NEG_Y));
        assert!(close(refract(Vec3::Y, Vec3::Y, 1.5), Vec3::Y));
    }

    /// Snell: entering glass (ior 1.5) at 45°, sin θt = sin 45° / 1.5 = 0.4714.
    #[test]
    fn snell_entering() {
        let d = Vec3::new(1.0, -1.0, 0.0).normalize();
        let t = refract(d, Vec3::Y, 1.5).expect("no TIR when entering");
        assert!(
            (t.x - std::f32::consts::FRAC_1_SQRT_2 / 1.5).abs() < 1e-6,
            "{t}"
        );
        assert!(t.y < 0.0);
    }

    /// Leaving glass at 45° exceeds the critical angle asin(1/1.5) = 41.8°: total internal
    /// reflection.
    #[test]
    fn total_internal_reflection() {
        // Inside the glass, going up towards the surface whose outward normal is +y.
        let d = Vec3::new(1.0, 1.0, 0.0).normalize();
        assert_eq!(refract(d, Vec3::Y, 1.5), None);
        // At 30° (below the critical angle) it gets out.
        let d = Vec3::new(0.5, 0.75f32.sqrt(), 0.0);
        assert!(refract(d, Vec3::Y, 1.5).is_some());
    }
}
