//! The SIMD twin of [`phong_model::shade()`]: the same formula on sixteen points at once, every
//! light type, the lights taken in the same order.
//!
//! ```text
//! I = ke + Σ_ambient ka ⊙ La
//!        + Σ_lights att · spot · ( ka ⊙ La_j + V_j · ( kd ⊙ Ld_j · max(0, n·l) + ks ⊙ Ls_j · S ) )
//! ```
//!
//! Where the scalar code skips a light for a point (`att·spot ≤ 0`, a back face, `n·l ≤ 0`),
//! this code adds a masked 0 instead, and skips the light only when no lane needs it. `pow` is
//! [`crate::simd::math::pow0`], or repeated squaring ([`crate::simd::math::powi`]) where the
//! exponent is whole and the same in every lane; the light loop's dot products are fused
//! ([`crate::simd::V3::dot_fused`]); `1/d`, the attenuation's reciprocal and Blinn's
//! `1/|l + v|` come from [`Lanes::rsqrt`] and [`Lanes::recip`] (about 2⁻²² relative on AVX2,
//! exact on the portable lanes). The differences from the scalar function are those and `f32`
//! rounding (fused multiply-adds, sums regrouped), bounded by `tests/simd_shade.rs`.

use crate::simd::math::{pow0, pow_whole_or, powi, whole, whole_exponent};
use crate::simd::portable::Portable;
use crate::simd::{LaneMask, Lanes, Level, LANES, V3};
use phong_model::{Attenuation, Light, ShadingMaterial, SpecularModel, SurfacePoint, TermMask};
use std::ops::{Add, Mul, Neg, Sub};

/// Sixteen shading points in structure-of-arrays form (arrays, for callers and tests that
/// fill lanes one by one; [`Points8::geometry`] and [`Points8::material`] load them).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Points8 {
    /// `p`, world space, `[x, y, z]` of the sixteen points.
    pub position: [[f32; LANES]; 3],
    /// `n` as the surface defines it (unit; flipped towards the viewer here where two-sided).
    pub normal: [[f32; LANES]; 3],
    /// `v`, unit, from p towards the eye.
    pub view: [[f32; LANES]; 3],
    /// Two-sided lighting per point.
    pub two_sided: [bool; LANES],
    /// `ka`.
    pub ambient: [[f32; LANES]; 3],
    /// `kd`.
    pub diffuse: [[f32; LANES]; 3],
    /// `ks`.
    pub specular: [[f32; LANES]; 3],
    /// `ke`.
    pub emission: [[f32; LANES]; 3],
    /// `α`.
    pub shininess: [f32; LANES],
}

/// The geometry of sixteen points: position, surface normal, view vector, sidedness.
#[derive(Clone, Copy)]
pub struct Geom8<V: Lanes> {
    /// `p`.
    pub p: V3<V>,
    /// `n` as the surface defines it, unit.
    pub n: V3<V>,
    /// `v`, unit.
    pub v: V3<V>,
    /// Two-sided lighting.
    pub two_sided: V::Mask,
}

/// The material coefficients of sixteen points.
#[derive(Clone, Copy)]
pub struct Mat8<V: Lanes> {
    /// `ka`.
    pub ka: V3<V>,
    /// `kd`.
    pub kd: V3<V>,
    /// `ks`.
    pub ks: V3<V>,
    /// `ke`.
    pub ke: V3<V>,
    /// `α`.
    pub alpha: V,
}

impl<V: Lanes> Mat8<V> {
    /// The same material in every lane.
    #[inline(always)]
    pub fn splat(m: &phong_model::ShadingMaterial) -> Self {
        Mat8 {
            ka: V3::splat(m.ambient),
            kd: V3::splat(m.diffuse),
            ks: V3::splat(m.specular),
            ke: V3::splat(m.emission),
            alpha: V::splat(m.shininess),
        }
    }

    /// Per lane, `a`'s material where `mask` is set, else `b`'s.
    #[inline(always)]
    pub fn select(mask: V::Mask, a: &Self, b: &Self) -> Self {
        Mat8 {
            ka: V3::select(mask, a.ka, b.ka),
            kd: V3::select(mask, a.kd, b.kd),
            ks: V3::select(mask, a.ks, b.ks),
            ke: V3::select(mask, a.ke, b.ke),
            alpha: V::select(mask, a.alpha, b.alpha),
        }
    }
}

/// One material's coefficients times one light's colours: what the light loop weighs and adds
/// for a group of sixteen samples of that material. They are the same products the loop forms
/// from [`Mat8::splat`] of the material (one `f32` multiply a channel), made once a frame
/// instead of once a group and light ([`crate::material_lights`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightProducts {
    /// `ka ⊙ La_j` (for an ambient light `ka ⊙ La`).
    pub ambient: glam::Vec3,
    /// `kd ⊙ Ld_j`.
    pub diffuse: glam::Vec3,
    /// `ks ⊙ Ls_j`.
    pub specular: glam::Vec3,
    /// Whether the light has an ambient colour `La_j` (a point, directional or spot light's
    /// ambient term is added only then, as without the table).
    pub has_ambient: bool,
}

impl LightProducts {
    /// The products of material `m` and `light`.
    pub fn new(m: &ShadingMaterial, light: &Light) -> Self {
        let (ld, ls, la) = light.colors();
        LightProducts {
            ambient: m.ambient * la,
            diffuse: m.diffuse * ld,
            specular: m.specular * ls,
            has_ambient: la != glam::Vec3::ZERO,
        }
    }
}

/// Light `j`'s colours times a group's coefficients, where [`shade8_masked`] adds them: from
/// the frame's table ([`LightProducts`], for a group of one material) or formed from the light's
/// own colours (the same products, one multiply a channel), only where a term needs one.
#[derive(Clone, Copy)]
enum Colors<'a> {
    Table(&'a LightProducts),
    Light {
        ld: glam::Vec3,
        ls: glam::Vec3,
        la: glam::Vec3,
    },
}

impl<'a> Colors<'a> {
    /// The table's entry where there is one, else `light`'s colours.
    #[inline(always)]
    fn of(table: Option<&'a LightProducts>, light: &Light) -> Self {
        match table {
            Some(p) => Colors::Table(p),
            None => {
                let (ld, ls, la) = light.colors();
                Colors::Light { ld, ls, la }
            }
        }
    }

    /// Whether the light has an ambient colour (`La_j`, or an ambient light's `La`).
    #[inline(always)]
    fn has_ambient(&self) -> bool {
        match self {
            Colors::Table(p) => p.has_ambient,
            Colors::Light { la, .. } => *la != glam::Vec3::ZERO,
        }
    }

    /// `ka ⊙ La_j`.
    #[inline(always)]
    fn ambient<V: Lanes>(&self, m: &Mat8<V>) -> V3<V> {
        match self {
            Colors::Table(p) => V3::splat(p.ambient),
            Colors::Light { la, .. } => m.ka.mul(V3::splat(*la)),
        }
    }

    /// `kd ⊙ Ld_j`.
    #[inline(always)]
    fn diffuse<V: Lanes>(&self, m: &Mat8<V>) -> V3<V> {
        match self {
            Colors::Table(p) => V3::splat(p.diffuse),
            Colors::Light { ld, .. } => m.kd.mul(V3::splat(*ld)),
        }
    }

    /// `ks ⊙ Ls_j`.
    #[inline(always)]
    fn specular<V: Lanes>(&self, m: &Mat8<V>) -> V3<V> {
        match self {
            Colors::Table(p) => V3::splat(p.specular),
            Colors::Light { ls, .. } => m.ks.mul(V3::splat(*ls)),
        }
    }
}

/// What [`shade8_masked`] may be given per light besides the lights themselves; each slice is
/// empty (not used) or holds one entry per light.
#[derive(Clone, Copy, Debug, Default)]
pub struct PerLight<'a> {
    /// Per light, the cosine below which the group's material cannot have a specular term
    /// above [`crate::spec_floor::NEGLIGIBLE`]: where every lane's `r·v` (or `n·h`) is at or
    /// below it, the power is skipped and the term is 0 — a difference below `2⁻³²` per light.
    pub floors: &'a [f32],
    /// Per light, [`LightProducts`] of the group's one material: the `m` given with them must
    /// be [`Mat8::splat`] of that material. The result is the same bits as without them.
    pub products: &'a [LightProducts],
    /// Per light, whether to skip it: spot lights whose cone every point lies outside of
    /// ([`crate::spot_cull`]), which add nothing (the same bits as testing the cone).
    pub skip: &'a [bool],
}

impl PerLight<'_> {
    /// Nothing per light: every light is evaluated in full.
    pub const NONE: PerLight<'static> = PerLight {
        floors: &[],
        products: &[],
        skip: &[],
    };
}

/// Writes `v` into lane `lane` of the three coordinate arrays `dst`.
#[inline(always)]
fn put3(dst: &mut [[f32; LANES]; 3], lane: usize, v: glam::Vec3) {
    dst[0][lane] = v.x;
    dst[1][lane] = v.y;
    dst[2][lane] = v.z;
}

impl Points8 {
    /// Lane `lane` holds `point` with material `m`.
    #[inline(always)]
    pub fn set_lane(&mut self, lane: usize, point: &SurfacePoint, m: &ShadingMaterial) {
        put3(&mut self.position, lane, point.position);
        put3(&mut self.normal, lane, point.normal);
        put3(&mut self.view, lane, point.view);
        self.two_sided[lane] = point.two_sided;
        self.set_material(lane, m);
    }

    /// Lane `lane`'s normal is `n`.
    #[inline(always)]
    pub fn set_normal(&mut self, lane: usize, n: glam::Vec3) {
        put3(&mut self.normal, lane, n);
    }

    /// Lane `lane`'s material is `m`.
    #[inline(always)]
    pub fn set_material(&mut self, lane: usize, m: &ShadingMaterial) {
        put3(&mut self.ambient, lane, m.ambient);
        put3(&mut self.diffuse, lane, m.diffuse);
        put3(&mut self.specular, lane, m.specular);
        put3(&mut self.emission, lane, m.emission);
        self.shininess[lane] = m.shininess;
    }

    /// The geometry lanes.
    #[inline(always)]
    pub fn geometry<V: Lanes>(&self) -> Geom8<V> {
        Geom8 {
            p: V3::load(&self.position),
            n: V3::load(&self.normal),
            v: V3::load(&self.view),
            two_sided: V::Mask::from_bools(self.two_sided),
        }
    }

    /// The material lanes.
    #[inline(always)]
    pub fn material<V: Lanes>(&self) -> Mat8<V> {
        Mat8 {
            ka: V3::load(&self.ambient),
            kd: V3::load(&self.diffuse),
            ks: V3::load(&self.specular),
            ke: V3::load(&self.emission),
            alpha: V::load(&self.shininess),
        }
    }
}

/// `V_j` of [`shade8_masked`]: `visible(j, n, l, lit)` per lane, for light `j`. Closures
/// `FnMut(usize, &V3, &V3, Mask) -> V` are one; the back ends' own implementations (structs with
/// an `#[inline(always)]` method) are always inlined into the SIMD code that calls them, which a
/// closure, compiled apart without the caller's CPU features when the compiler declines to
/// inline it, is not.
pub trait Visibility<V: Lanes> {
    /// `V_j` in `[0, 1]` per lane, read only in the lanes of `lit`.
    fn visible(&mut self, j: usize, n: &V3<V>, l: &V3<V>, lit: V::Mask) -> V;
}

impl<V: Lanes, F: FnMut(usize, &V3<V>, &V3<V>, V::Mask) -> V> Visibility<V> for F {
    #[inline(always)]
    fn visible(&mut self, j: usize, n: &V3<V>, l: &V3<V>, lit: V::Mask) -> V {
        self(j, n, l, lit)
    }
}

/// Local illumination: every light visible (`V_j = 1`).
pub struct Unshadowed;

impl<V: Lanes> Visibility<V> for Unshadowed {
    #[inline(always)]
    fn visible(&mut self, _: usize, _: &V3<V>, _: &V3<V>, _: V::Mask) -> V {
        V::splat(1.0)
    }
}

/// `1/d` and `(a + b·d + c·d²)⁻¹·window` for the distances `d = √d2`, from a reciprocal
/// square root and a reciprocal ([`Lanes::rsqrt`], [`Lanes::recip`]): no division.
#[inline(always)]
fn distance_terms<V: Lanes>(att: &Attenuation, d2: V) -> (V, V) {
    let inv_d = d2.rsqrt();
    (inv_d, attenuation(att, d2, inv_d))
}

/// Whether `att`'s factor ([`attenuation`]) is a number `≥ 0` at every distance: `a > 0` (so
/// `a + b·d + c·d² ≥ a`, never 0), `b, c ≥ 0`, and no range (whose window is 0 beyond it). A
/// lane with `n·l > 0` (a number) then needs no `factor > 0` test: where its factor is 0
/// (underflow, or `q` overflowing to infinity, where the scalar `1/q` is 0 too) its terms add 0.
#[inline(always)]
fn positive(att: &Attenuation) -> bool {
    let [a, b, c] = att.coefficients;
    a > 0.0 && b >= 0.0 && c >= 0.0 && att.range.is_none()
}

/// The attenuation of [`distance_terms`] from `d2` and its `inv_d = 1/√d2`.
#[inline(always)]
fn attenuation<V: Lanes>(att: &Attenuation, d2: V, inv_d: V) -> V {
    let [a, b, c] = att.coefficients;
    let d = d2 * inv_d;
    let q = (V::splat(c).mul_add(d, V::splat(b))).mul_add(d, V::splat(a));
    // `q` clamped to the largest finite `f32` (`min` takes it for NaN too): the reciprocal's
    // Newton step makes NaN of `1/∞`, and a lane's factor is then a number, 0 where the
    // scalar `1/q` is 0 ([`positive`] relies on it). Finite `q` is unchanged.
    let mut f = q.min(V::splat(f32::MAX)).recip();
    if let Some(range) = att.range {
        let ratio = d * V::splat(1.0 / range);
        let ratio2 = ratio * ratio;
        let window = (V::splat(1.0) - ratio2 * ratio2)
            .max(V::splat(0.0))
            .min(V::splat(1.0));
        f = f * (window * window);
    }
    f
}

/// Evaluates the formula at sixteen points.
///
/// `visible(j, n, l, lit)` is `V_j` for light `j` per lane, in `[0, 1]` (shadow maps filter it,
/// so it may be fractional): asked only when `lit` (front face, `n·l > 0`, and `att·spot > 0`,
/// or for a light whose attenuation is positive at every distance inside its cone, where a
/// factor that underflowed to 0 adds 0) has a lane, and read only in those lanes; `n` is the
/// normal turned towards the viewer. Return `V::splat(1.0)` for local illumination.
///
/// The lights run in order, as the scalar code's do, but every term goes into one sum, from
/// `ke` on, light by light (the scalar code sums each term over the lights, then adds the
/// terms: the same sum regrouped), each as `(kd ⊙ Ld_j)·w_j` (for `kd ⊙ (Ld_j·w_j)`), and
/// `r·v` is `2(n·l)(n·v) − l·v`, and for point and spot lights `n·l` and `l·v` are
/// `(n·(x_L − p))/d` and `((x_L − p)·v)/d`: equal in exact arithmetic, different in the last
/// bits.
#[inline(always)]
pub fn shade8<V: Lanes>(
    g: &Geom8<V>,
    m: &Mat8<V>,
    lights: &[Light],
    model: SpecularModel,
    visible: &mut impl Visibility<V>,
) -> V3<V> {
    shade8_masked(g, m, lights, model, &TermMask::ALL, PerLight::NONE, visible)
}

/// [`shade8`] keeping only the terms of `mask` (the twin of [`phong_model::shade_masked`]):
/// lights the mask drops are skipped (and `visible` is not asked for them), and only the kept
/// terms are summed. With [`TermMask::ALL`] (a constant the compiler folds) it is `shade8`.
///
/// `per` gives, where it has them, each light's specular floor ([`crate::spec_floor`]), the
/// products of the group's one material with its colours, and whether to skip it
/// ([`PerLight`]).
#[inline(always)]
pub fn shade8_masked<V: Lanes>(
    g: &Geom8<V>,
    m: &Mat8<V>,
    lights: &[Light],
    model: SpecularModel,
    mask: &TermMask,
    per: PerLight,
    visible: &mut impl Visibility<V>,
) -> V3<V> {
    let PerLight {
        floors,
        products,
        skip,
    } = per;
    let zero = V::splat(0.0);
    let black = V3::splat(glam::Vec3::ZERO);
    let (p, v) = (g.p, g.v);
    // facing_normal: flip where n·v < 0 on a two-sided surface; a one-sided back face is not lit.
    let raw_ndv = g.n.dot(v);
    let back = raw_ndv.lt(zero);
    let flip = back & g.two_sided;
    let n = V3::select(flip, g.n.neg(), g.n);
    let n_dot_v = V::select(flip, -raw_ndv, raw_ndv);
    let front = !(back & !g.two_sided);
    let has_spec = !(m.ks.x.eq(zero) & m.ks.y.eq(zero) & m.ks.z.eq(zero));
    let any_spec = has_spec.any();
    // A group on one material with a whole shininess (most scenes' materials) raises to it by
    // repeated squaring: a few multiplies instead of a logarithm and an exponential.
    let whole_alpha = if any_spec {
        whole_exponent(m.alpha)
    } else {
        None
    };
    // One accumulator for every term (light j's `ka ⊙ La_j`, `kd ⊙ Ld_j` and `ks ⊙ Ls_j` are
    // products of constants on a group of one material): three registers per eight lanes
    // instead of nine, so the light loop spills less.
    let mut acc = if mask.emission { m.ke } else { black };
    for (j, light) in lights.iter().enumerate() {
        if !mask.keeps_light(j) || skip.get(j) == Some(&true) {
            continue;
        }
        // `n·l` and `l·v`, for point and spot lights from the unnormalized `p → light` vector
        // times `1/d`: the dot products then run beside the reciprocal square root instead of
        // after it, off the loop's longest dependency chain.
        //
        // The light direction is `l = to · inv` (`inv = 1/d`; 1 for a directional light),
        // formed where it is used: local illumination with Phong's `r·v` never needs it.
        //
        // `gate`: the lanes the light can reach, where that is not every lane with `n·l > 0`
        // (`None`). A directional light reaches every point it faces, and so does a point
        // light whose attenuation is positive at every distance (`a > 0`, no range): where
        // `n·l` is a number, `1/(a + b·d + c·d²)` is positive (or underflows to 0, which adds
        // 0). A spot light with such an attenuation reaches its cone. Otherwise the gate is
        // `factor > 0`, as in the scalar code (false for NaN too: a light exactly at p).
        let (to, inv, factor, n_dot_l, l_dot_v, gate) = match light {
            Light::Ambient(_) => {
                if mask.ambient {
                    acc = Colors::of(products.get(j), light).ambient(m).add(acc);
                }
                continue;
            }
            Light::Directional(d) => {
                let l = V3::splat(-d.direction);
                (
                    l,
                    V::splat(1.0),
                    V::splat(1.0),
                    n.dot_fused(l),
                    l.dot_fused(v),
                    None,
                )
            }
            Light::Point(pt) => {
                let to = V3::splat(pt.position).sub(p);
                let (inv_d, f) = distance_terms(&pt.attenuation, to.dot_fused(to));
                let (ndt, tdv) = (n.dot_fused(to), to.dot_fused(v));
                // An `if`, not `bool::then` with a closure: a closure is compiled without this
                // function's CPU features, and the compare could become a call.
                let gate = if positive(&pt.attenuation) {
                    None
                } else {
                    Some(f.gt(zero))
                };
                (to, inv_d, f, ndt * inv_d, tdv * inv_d, gate)
            }
            Light::Spot(s) => {
                let to = V3::splat(s.position).sub(p);
                // The cone first: most groups lie outside a narrow spot's, and skip the rest.
                let d2 = to.dot_fused(to);
                let inv_d = d2.rsqrt();
                let cos_gamma = -to.scale(inv_d).dot_fused(V3::splat(s.direction));
                let inside = !cos_gamma.lt(V::splat(s.cone.cos_cutoff));
                if !inside.any() {
                    continue;
                }
                let f = attenuation(&s.attenuation, d2, inv_d);
                let (ndt, tdv) = (n.dot_fused(to), to.dot_fused(v));
                let e = s.cone.exponent;
                let mut spot = match whole(e) {
                    Some(0) => V::splat(1.0),
                    Some(k) => powi(cos_gamma.max(zero), k),
                    None => pow0(cos_gamma.max(zero), V::splat(e)),
                };
                if let Some(cos_inner) = s.cone.cos_inner {
                    spot = spot * smoothstep8(s.cone.cos_cutoff, cos_inner, cos_gamma);
                }
                let factor = V::select(inside, spot * f, zero);
                let gate = if positive(&s.attenuation) {
                    inside
                } else {
                    factor.gt(zero)
                };
                (to, inv_d, factor, ndt * inv_d, tdv * inv_d, Some(gate))
            }
        };
        if let Some(g) = gate {
            if !g.any() {
                continue;
            }
        }
        let colors = Colors::of(products.get(j), light);
        if mask.ambient && colors.has_ambient() {
            let f = V::select(factor.gt(zero), factor, zero);
            acc = colors.ambient(m).mul_add_scalar(f, acc);
        }
        let faced = front & n_dot_l.gt(zero);
        let lit = match gate {
            Some(g) => g & faced,
            None => faced,
        };
        if !lit.any() {
            continue;
        }
        let vis = visible.visible(j, &n, &to.scale(inv), lit);
        let lit = lit & vis.gt(zero);
        if !lit.any() {
            continue;
        }
        let fv = factor * vis;
        if mask.diffuse {
            let dw = V::select(lit, fv * n_dot_l, zero);
            acc = colors.diffuse(m).mul_add_scalar(dw, acc);
        }
        if any_spec && mask.specular {
            let cos = match model {
                SpecularModel::Phong => {
                    let two_ndl = n_dot_l + n_dot_l;
                    two_ndl.mul_add(n_dot_v, -l_dot_v)
                }
                SpecularModel::Blinn => {
                    let h = to.scale(inv).add(v);
                    (n_dot_l + n_dot_v) * h.dot_fused(h).rsqrt()
                }
            };
            let spec_lanes = lit & has_spec & cos.gt(zero);
            // Most groups of sixteen see a given light's highlight in no lane, or one too faint
            // to count (under the floor): skip the power. (`α = 0` makes S = 1 even where
            // r·v ≤ 0: 0⁰ = 1; its floor is 0.)
            let zero_alpha = lit & has_spec & m.alpha.eq(zero);
            let spec_lanes = spec_lanes | zero_alpha;
            let worth = match floors.get(j) {
                Some(&f) => (spec_lanes & cos.gt(V::splat(f))) | zero_alpha,
                None => spec_lanes,
            };
            if worth.any() {
                let s = pow_whole_or(cos.max(zero), m.alpha, whole_alpha);
                let sw = V::select(spec_lanes, fv * s, zero);
                acc = colors.specular(m).mul_add_scalar(sw, acc);
            }
        }
    }
    acc
}

/// [`shade8`] on the best lanes this CPU has (AVX2+FMA, else portable), as arrays of the
/// red, green and blue of the sixteen points.
pub fn shade_points(pts: &Points8, lights: &[Light], model: SpecularModel) -> [[f32; LANES]; 3] {
    shade_points_at(Level::detect(), pts, lights, model)
}

/// [`shade8`] on the lanes of `level` (falling back to portable where `level` is not
/// available on this CPU).
pub fn shade_points_at(
    level: Level,
    pts: &Points8,
    lights: &[Light],
    model: SpecularModel,
) -> [[f32; LANES]; 3] {
    #[cfg(target_arch = "x86_64")]
    if level == Level::Avx2 && Level::detect() == Level::Avx2 {
        // SAFETY: AVX2 and FMA were just detected.
        return unsafe { shade_points_avx2(pts, lights, model) };
    }
    let _ = level;
    let (g, m) = (pts.geometry::<Portable>(), pts.material::<Portable>());
    let c = shade8::<Portable>(&g, &m, lights, model, &mut Unshadowed);
    [c.x.to_array(), c.y.to_array(), c.z.to_array()]
}

/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn shade_points_avx2(
    pts: &Points8,
    lights: &[Light],
    model: SpecularModel,
) -> [[f32; LANES]; 3] {
    use crate::simd::avx2::Avx;
    let (g, m) = (pts.geometry::<Avx>(), pts.material::<Avx>());
    let c = shade8::<Avx>(&g, &m, lights, model, &mut Unshadowed);
    [c.x.to_array(), c.y.to_array(), c.z.to_array()]
}

/// GLSL's smoothstep on lanes, as [`phong_model::light::smoothstep`] computes it.
#[inline(always)]
fn smoothstep8<V: Lanes>(edge0: f32, edge1: f32, x: V) -> V {
    let t = ((x - V::splat(edge0)) / V::splat(edge1 - edge0))
        .max(V::splat(0.0))
        .min(V::splat(1.0));
    t * t * (V::splat(3.0) - V::splat(2.0) * t)
}

/// Keeps the scalar helper in view: the SIMD smoothstep above must equal it lane by lane.
#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::light::smoothstep;

    /// The soft spot edge agrees with the model's scalar smoothstep at a few cosines, exactly
    /// (same operations in the same order).
    #[test]
    fn smoothstep_matches_scalar() {
        let (e0, e1) = (0.8f32, 0.9f32);
        for x in [0.7f32, 0.8, 0.83, 0.85, 0.899, 0.95] {
            let got = smoothstep8(e0, e1, Portable::splat(x)).0[0];
            assert_eq!(got, smoothstep(e0, e1, x), "x = {x}");
        }
    }
}

/// The light loop with a material's [`LightProducts`] computes the same bits as without them,
/// on the portable lanes and on AVX2: random groups of one material under ambient, point,
/// directional and spot lights (some with an ambient colour), both specular models, the whole
/// model and two term masks.
#[cfg(test)]
mod product_tests {
    use super::*;
    use crate::test_rng::Rng;
    use glam::Vec3;
    use phong_model::light::SpotCone;
    use phong_model::{AmbientLight, DirectionalLight, PointLight, SpotLight};

    /// A float in `lo..hi`.
    fn f(r: &mut Rng, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (r.next() >> 40) as f32 / (1u64 << 24) as f32
    }

    fn v3(r: &mut Rng, lo: f32, hi: f32) -> Vec3 {
        Vec3::new(f(r, lo, hi), f(r, lo, hi), f(r, lo, hi))
    }

    fn unit(r: &mut Rng) -> Vec3 {
        v3(r, -1.0, 1.0).normalize_or(Vec3::Y)
    }

    fn lights(r: &mut Rng) -> Vec<Light> {
        let attenuation = |r: &mut Rng| Attenuation {
            coefficients: [f(r, 0.2, 1.0), f(r, 0.0, 0.3), f(r, 0.0, 0.1)],
            range: None,
        };
        // A per-light ambient colour on about half the lights.
        let la = |r: &mut Rng| {
            if r.next().is_multiple_of(2) {
                v3(r, 0.0, 0.2)
            } else {
                Vec3::ZERO
            }
        };
        let mut lights = vec![Light::Ambient(AmbientLight {
            color: v3(r, 0.0, 0.3),
        })];
        for _ in 0..2 {
            lights.push(Light::Point(PointLight {
                position: v3(r, -4.0, 4.0),
                diffuse: v3(r, 0.0, 2.0),
                specular: v3(r, 0.0, 2.0),
                ambient: la(r),
                attenuation: attenuation(r),
            }));
            lights.push(Light::Directional(DirectionalLight {
                direction: unit(r),
                diffuse: v3(r, 0.0, 2.0),
                specular: v3(r, 0.0, 2.0),
                ambient: la(r),
            }));
            let position = v3(r, -4.0, 4.0);
            lights.push(Light::Spot(SpotLight {
                position,
                direction: (-position + unit(r)).normalize_or(Vec3::NEG_Y),
                diffuse: v3(r, 0.0, 2.0),
                specular: v3(r, 0.0, 2.0),
                ambient: la(r),
                attenuation: attenuation(r),
                cone: SpotCone::new(f(r, 20.0, 80.0).to_radians()),
            }));
        }
        lights
    }

    fn group(r: &mut Rng) -> (Points8, ShadingMaterial) {
        let m = ShadingMaterial {
            ambient: v3(r, 0.0, 1.0),
            diffuse: v3(r, 0.0, 1.0),
            specular: if r.next().is_multiple_of(5) {
                Vec3::ZERO
            } else {
                v3(r, 0.0, 1.0)
            },
            shininess: [0.0, 1.5, 32.0, 100.3][(r.next() % 4) as usize],
            emission: v3(r, 0.0, 0.1),
        };
        let mut pts = Points8::default();
        for lane in 0..crate::simd::LANES {
            let point = SurfacePoint {
                position: v3(r, -2.0, 2.0),
                normal: unit(r),
                view: unit(r),
                two_sided: !r.next().is_multiple_of(3),
            };
            pts.set_lane(lane, &point, &m);
        }
        (pts, m)
    }

    /// The bits of `c`.
    fn bits<V: Lanes>(c: V3<V>) -> Vec<u32> {
        [c.x, c.y, c.z]
            .iter()
            .flat_map(|v| v.to_array().map(f32::to_bits))
            .collect()
    }

    /// One random case: a group of one material under some lights.
    struct Case<'a> {
        pts: Points8,
        m: ShadingMaterial,
        lights: &'a [Light],
        model: SpecularModel,
        mask: &'a TermMask,
        products: &'a [LightProducts],
    }

    /// The case shaded without and with the products, on lanes `V`.
    #[inline(always)]
    fn both<V: Lanes>(c: &Case) -> [Vec<u32>; 2] {
        let (g, mat) = (c.pts.geometry::<V>(), Mat8::<V>::splat(&c.m));
        let with = PerLight {
            products: c.products,
            ..PerLight::NONE
        };
        [PerLight::NONE, with].map(|per| {
            bits(shade8_masked(
                &g,
                &mat,
                c.lights,
                c.model,
                c.mask,
                per,
                &mut Unshadowed,
            ))
        })
    }

    /// [`both`] on AVX2.
    ///
    /// # Safety
    /// The CPU must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn both_avx2(c: &Case) -> [Vec<u32>; 2] {
        both::<crate::simd::avx2::Avx>(c)
    }

    /// `lights` with a range too far to matter on every point and spot light: the window is
    /// exactly 1, and [`positive`] is false, so every light takes the `factor > 0` gate.
    fn gated(lights: &[Light]) -> Vec<Light> {
        let far = |a: &Attenuation| Attenuation {
            range: Some(1e30),
            ..*a
        };
        lights
            .iter()
            .map(|l| match l {
                Light::Point(p) => Light::Point(PointLight {
                    attenuation: far(&p.attenuation),
                    ..p.clone()
                }),
                Light::Spot(s) => Light::Spot(SpotLight {
                    attenuation: far(&s.attenuation),
                    ..s.clone()
                }),
                other => other.clone(),
            })
            .collect()
    }

    /// The case shaded with its lights and with their [`gated`] twins, on lanes `V`.
    #[inline(always)]
    fn gates<V: Lanes>(c: &Case, twins: &[Light]) -> [Vec<u32>; 2] {
        let (g, mat) = (c.pts.geometry::<V>(), Mat8::<V>::splat(&c.m));
        [c.lights, twins].map(|lights| {
            bits(shade8_masked(
                &g,
                &mat,
                lights,
                c.model,
                c.mask,
                PerLight::NONE,
                &mut Unshadowed,
            ))
        })
    }

    /// [`gates`] on AVX2.
    ///
    /// # Safety
    /// The CPU must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn gates_avx2(c: &Case, twins: &[Light]) -> [Vec<u32>; 2] {
        gates::<crate::simd::avx2::Avx>(c, twins)
    }

    /// Lights whose attenuation is positive at every distance skip the `factor > 0` test
    /// (a directional light always did): the same bits as with the test, for random groups,
    /// a light far enough for `a + b·d + c·d²` to overflow, and a light on a sample point.
    #[test]
    fn positive_attenuation_changes_no_bit() {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        for k in 0..2000 {
            let mut lights = lights(&mut r);
            let (pts, m) = group(&mut r);
            // `q` overflows: d ≈ 1.4·10¹⁸, c·d² ≈ 10⁴⁶.
            lights.push(Light::Point(PointLight {
                position: Vec3::new(1e18, 1e18, 0.0),
                diffuse: v3(&mut r, 0.5, 2.0),
                specular: v3(&mut r, 0.5, 2.0),
                ambient: v3(&mut r, 0.0, 0.2),
                attenuation: Attenuation {
                    coefficients: [1.0, 0.0, 1e10],
                    range: None,
                },
            }));
            // On lane 0's point: d = 0.
            let on = pts.geometry::<Portable>().p;
            lights.push(Light::Point(PointLight {
                position: Vec3::new(on.x.to_array()[0], on.y.to_array()[0], on.z.to_array()[0]),
                diffuse: v3(&mut r, 0.5, 2.0),
                specular: v3(&mut r, 0.5, 2.0),
                ambient: v3(&mut r, 0.0, 0.2),
                attenuation: Attenuation::default(),
            }));
            let twins = gated(&lights);
            let case = Case {
                pts,
                m,
                lights: &lights,
                model: [SpecularModel::Phong, SpecularModel::Blinn][k % 2],
                mask: &TermMask::ALL,
                products: &[],
            };
            let [plain, twin] = gates::<Portable>(&case, &twins);
            assert_eq!(plain, twin, "portable lanes, group {k}");
            #[cfg(target_arch = "x86_64")]
            if Level::detect() == Level::Avx2 {
                // SAFETY: AVX2 and FMA were just detected.
                let [plain, twin] = unsafe { gates_avx2(&case, &twins) };
                assert_eq!(plain, twin, "AVX2 lanes, group {k}");
            }
        }
    }

    #[test]
    fn products_change_no_bit() {
        let mut r = Rng(0x2545_f491_4f6c_dd1d);
        let masks = [
            TermMask::ALL,
            TermMask {
                diffuse: false,
                ..TermMask::ALL
            },
            TermMask {
                specular: false,
                light: Some(1),
                ..TermMask::ALL
            },
        ];
        for k in 0..3000 {
            let lights = lights(&mut r);
            let (pts, m) = group(&mut r);
            let products: Vec<_> = lights.iter().map(|l| LightProducts::new(&m, l)).collect();
            let case = Case {
                pts,
                m,
                lights: &lights,
                model: [SpecularModel::Phong, SpecularModel::Blinn][k % 2],
                mask: &masks[k % 3],
                products: &products,
            };
            let [plain, with] = both::<Portable>(&case);
            assert_eq!(plain, with, "portable lanes, group {k}");
            #[cfg(target_arch = "x86_64")]
            if Level::detect() == Level::Avx2 {
                // SAFETY: AVX2 and FMA were just detected.
                let [plain, with] = unsafe { both_avx2(&case) };
                assert_eq!(plain, with, "AVX2 lanes, group {k}");
            }
        }
    }
}
