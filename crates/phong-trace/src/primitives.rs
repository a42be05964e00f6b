//! The primitives as the traversal stores them, and their intersection routines, written once
//! over [`Real`] so one ray and eight rays compute bit-identical parameters.
//!
//! - Triangles: Möller–Trumbore with the edges precomputed (`v0`, `e1 = v1 − v0`,
//!   `e2 = v2 − v0`), no back-face culling.
//! - Spheres: the numerically stable quadratic of *Ray Tracing Gems* ch. 7 (the discriminant
//!   from the distance of the centre to the ray, the two roots from `q` without cancellation).
//! - Planes: `t = ((p₀ − o)·n) / (d·n)`; they are infinite, so they stay outside the BVH.

use crate::lanes::{Real, V3};

/// One primitive of a BVH leaf, in leaf order: a triangle (`v0`, `e1`, `e2`) or, for an id at
/// or above the triangle count, a sphere (`v0` = centre, `e1[0]` = radius²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub(crate) struct LeafPrim {
    /// The first vertex, or the sphere's centre.
    pub v0: [f32; 3],
    /// `v1 − v0`, or `[r², 0, 0]` for a sphere.
    pub e1: [f32; 3],
    /// `v2 − v0` (unused for a sphere).
    pub e2: [f32; 3],
    /// The global primitive id.
    pub id: u32,
}

impl LeafPrim {
    /// A triangle from its three vertices.
    pub fn triangle(id: u32, a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Self {
        LeafPrim {
            v0: a,
            e1: [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            e2: [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
            id,
        }
    }

    /// A sphere from its centre and radius.
    pub fn sphere(id: u32, center: [f32; 3], radius: f32) -> Self {
        LeafPrim {
            v0: center,
            e1: [radius * radius, 0.0, 0.0],
            e2: [0.0; 3],
            id,
        }
    }
}

/// An infinite plane, tested outside the BVH.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PlaneData {
    /// A point on the plane.
    pub point: [f32; 3],
    /// The unit normal.
    pub normal: [f32; 3],
    /// The global primitive id.
    pub id: u32,
}

/// Möller–Trumbore: `(inside, t, u, v)`. `inside` says the ray's line crosses the triangle
/// (`u, v ≥ 0`, `u + v ≤ 1`; false for a ray parallel to it); the caller checks `t` against
/// its interval. Every operation is exactly rounded and in a fixed order.
#[inline(always)]
pub(crate) fn triangle<R: Real>(
    o: &V3<R>,
    d: &V3<R>,
    v0: &V3<R>,
    e1: &V3<R>,
    e2: &V3<R>,
) -> (R::Mask, R, R, R) {
    let zero = R::splat(0.0);
    let one = R::splat(1.0);
    let p = d.cross(e2);
    let det = e1.dot(&p);
    // det = 0 gives inv = ±∞ and u = ±∞ or NaN, which the range tests below reject.
    let inv = one / det;
    let s = o.sub(v0);
    let u = s.dot(&p) * inv;
    let q = s.cross(e1);
    let v = d.dot(&q) * inv;
    let t = e2.dot(&q) * inv;
    let inside = u.ge(zero) & u.le(one) & v.ge(zero) & (u + v).le(one);
    (inside, t, u, v)
}

/// The stable ray–sphere test: `(real, t)`, `t` the nearer root above `tmin` (else the
/// farther). `real` is false where the line misses the sphere; the caller checks `t`.
#[inline(always)]
pub(crate) fn sphere<R: Real>(o: &V3<R>, d: &V3<R>, c: &V3<R>, r2: R, tmin: R) -> (R::Mask, R) {
    let zero = R::splat(0.0);
    let f = o.sub(c);
    let a = d.dot(d);
    let b = -f.dot(d);
    // The point of the line closest to the centre is f + (b/a)·d; its distance decides.
    let g = f.add_scaled(d, b / a);
    let disc = r2 - g.dot(&g);
    let real = disc.ge(zero);
    let root = (a * R::select(real, disc, zero)).sqrt();
    // q has the sign of b, so b + sign(b)·root never cancels.
    let q = b + root.copysign(b);
    let c0 = f.dot(&f) - r2;
    let t0 = c0 / q;
    let t1 = q / a;
    let near = t0.min(t1);
    let far = t0.max(t1);
    (real, R::select(near.gt(tmin), near, far))
}

/// The ray–plane parameter `((p₀ − o)·n) / (d·n)`: NaN or ±∞ for a ray parallel to the
/// plane, which the caller's interval test rejects.
#[inline(always)]
pub(crate) fn plane<R: Real>(o: &V3<R>, d: &V3<R>, point: &V3<R>, normal: &V3<R>) -> R {
    point.sub(o).dot(normal) / d.dot(normal)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32) -> V3<f32> {
        V3 { x, y, z }
    }

    /// A ray down the z axis through the unit right triangle at z = −2, aimed at (0.25, 0.5):
    /// t = 2 and the barycentrics are u = 0.25 (towards v1 = x), v = 0.5 (towards v2 = y).
    #[test]
    fn triangle_barycentrics() {
        let (inside, t, u, w) = triangle(
            &v(0.25, 0.5, 0.0),
            &v(0.0, 0.0, -1.0),
            &v(0.0, 0.0, -2.0),
            &v(1.0, 0.0, 0.0),
            &v(0.0, 1.0, 0.0),
        );
        assert!(inside);
        assert_eq!((t, u, w), (2.0, 0.25, 0.5));
    }

    /// Outside the hypotenuse (u + v = 1.5) the triangle is missed.
    #[test]
    fn triangle_miss() {
        let (inside, ..) = triangle(
            &v(0.75, 0.75, 0.0),
            &v(0.0, 0.0, -1.0),
            &v(0.0, 0.0, -2.0),
            &v(1.0, 0.0, 0.0),
            &v(0.0, 1.0, 0.0),
        );
        assert!(!inside);
    }

    /// From 5 units in front of a unit sphere the roots are 4 and 6; from its centre the
    /// nearer root above tmin = 0 is the exit at 1.
    #[test]
    fn sphere_roots() {
        let c = v(0.0, 0.0, 0.0);
        let (real, t) = sphere(&v(0.0, 0.0, 5.0), &v(0.0, 0.0, -1.0), &c, 1.0, 0.0);
        assert!(real);
        assert_eq!(t, 4.0);
        let (real, t) = sphere(&c, &v(0.0, 0.0, -1.0), &c, 1.0, 0.0);
        assert!(real);
        assert_eq!(t, 1.0);
    }

    /// A ray passing 2 units from the centre of a unit sphere misses it.
    #[test]
    fn sphere_miss() {
        let (real, _) = sphere(
            &v(2.0, 0.0, 5.0),
            &v(0.0, 0.0, -1.0),
            &v(0.0, 0.0, 0.0),
            1.0,
            0.0,
        );
        assert!(!real);
    }

    /// The plane y = −1 seen along (0, −1, 0) from the origin is 1 away; along x it is never hit.
    #[test]
    fn plane_parameter() {
        let p = v(0.0, -1.0, 0.0);
        let n = v(0.0, 1.0, 0.0);
        assert_eq!(plane(&v(0.0, 0.0, 0.0), &v(0.0, -1.0, 0.0), &p, &n), 1.0);
        assert!(!plane(&v(0.0, 0.0, 0.0), &v(1.0, 0.0, 0.0), &p, &n).is_finite());
    }
}
