//! The primitives as the traversal stores them, and their intersection routines, written once
//! over [`Real`] so one ray and eight rays compute bit-identical parameters.
//!
//! - Triangles: the watertight edge test of Embree's robust (Plücker) intersector on the three
//!   stored vertices, no back-face culling. Each edge's function is computed from that edge's
//!   two ends alone, `d·((p − q) × (p + q))`, which is exactly the negative for the neighbour
//!   that walks the edge the other way (`q − p` is exactly `−(p − q)`, `q + p` is `p + q`), so
//!   a ray through a shared edge is inside one of the two triangles (both where it is exactly
//!   0) and never slips between them, as Möller–Trumbore's per-triangle rounding let it.
//! - Spheres: the numerically stable quadratic of *Ray Tracing Gems* ch. 7 (the discriminant
//!   from the distance of the centre to the ray, the two roots from `q` without cancellation).
//! - Planes: `t = ((p₀ − o)·n) / (d·n)`; they are infinite, so they stay outside the BVH.

use crate::lanes::{Real, V3};

/// One primitive of a BVH leaf, in leaf order: a triangle (`v0`, `v1`, `v2`, the mesh's own
/// vertices, so triangles that share an edge store its ends bit for bit alike) or, for an id
/// at or above the triangle count, a sphere (`v0` = centre, `v1[0]` = radius²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub(crate) struct LeafPrim {
    /// The first vertex, or the sphere's centre.
    pub v0: [f32; 3],
    /// The second vertex, or `[r², 0, 0]` for a sphere.
    pub v1: [f32; 3],
    /// The third vertex (unused for a sphere).
    pub v2: [f32; 3],
    /// The global primitive id.
    pub id: u32,
}

impl LeafPrim {
    /// A triangle from its three vertices.
    pub fn triangle(id: u32, a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Self {
        LeafPrim {
            v0: a,
            v1: b,
            v2: c,
            id,
        }
    }

    /// A sphere from its centre and radius.
    pub fn sphere(id: u32, center: [f32; 3], radius: f32) -> Self {
        LeafPrim {
            v0: center,
            v1: [radius * radius, 0.0, 0.0],
            v2: [0.0; 3],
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

/// The watertight triangle test: `(inside, t, u, v)`, `u` and `v` the barycentric weights of
/// `p1` and `p2`. `inside` says the ray's line crosses the triangle or its border (every edge
/// function ≥ 0, or every one ≤ 0; false for a ray parallel to it and for a degenerate
/// triangle); the caller checks `t` against its interval. With `A, B, C` the vertices
/// relative to the origin, the edge functions are `W = d·((B − C) × (B + C)) = 2 d·(B × C)`
/// (the weight of `p0`), `U` of edge `C A` and `V` of edge `A B`; they sum to `2 d·N`,
/// `N = (b − a) × (c − a)`, so `u = U/S`, `v = V/S` and `t = (A·N)/(d·N) = 2 A·N / S`. Every
/// operation is exactly rounded and in a fixed order.
#[inline(always)]
pub(crate) fn triangle<R: Real>(
    o: &V3<R>,
    d: &V3<R>,
    p0: &V3<R>,
    p1: &V3<R>,
    p2: &V3<R>,
) -> (R::Mask, R, R, R) {
    let zero = R::splat(0.0);
    let two = R::splat(2.0);
    let a = p0.sub(o);
    let b = p1.sub(o);
    let c = p2.sub(o);
    let (ca, ab, bc) = (c.sub(&a), a.sub(&b), b.sub(&c));
    let u = d.dot(&ca.cross(&c.add(&a)));
    let v = d.dot(&ab.cross(&a.add(&b)));
    let w = d.dot(&bc.cross(&b.add(&c)));
    let sum = u + v + w;
    let front = u.ge(zero) & v.ge(zero) & w.ge(zero);
    let back = u.le(zero) & v.le(zero) & w.le(zero);
    let inside = (front | back) & (sum.gt(zero) | sum.lt(zero));
    // (b − a) × (c − a) = (c − a) × (a − b).
    let n = ca.cross(&ab);
    let inv = R::splat(1.0) / sum;
    (inside, two * a.dot(&n) * inv, u * inv, v * inv)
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
            &v(1.0, 0.0, -2.0),
            &v(0.0, 1.0, -2.0),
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
            &v(1.0, 0.0, -2.0),
            &v(0.0, 1.0, -2.0),
        );
        assert!(!inside);
    }

    /// Rays through points of the diagonal a quad's two triangles share (the world vertices
    /// of `plane_pointlight.gltf`, seen from its framing camera and two other eyes) are inside
    /// at least one of them; Möller–Trumbore rejected both halves for some of them.
    #[test]
    fn shared_edge_is_inside_one_triangle() {
        const RAYS: usize = 1000;
        // The quad ±3 at z ≈ 0 after the file's rotation; its diagonal runs from a to c.
        let a = v(-3.0, 3.0000005, -3.5762787e-7);
        let b = v(3.0, 3.0000005, -3.5762787e-7);
        let c = v(3.0, -3.0000005, 3.5762787e-7);
        let d = v(-3.0, -3.0000005, 3.5762787e-7);
        let eyes = [
            v(0.0, 0.0, -7.604774),
            v(0.37, -0.61, -5.3),
            v(-2.9, 1.3, -11.7),
        ];
        let mut misses = 0;
        for o in &eyes {
            for k in 1..RAYS {
                let p = a.add_scaled(&c.sub(&a), k as f32 / RAYS as f32);
                let dir = p.sub(o);
                let (first, ..) = triangle(o, &dir, &a, &b, &c);
                let (second, ..) = triangle(o, &dir, &a, &c, &d);
                misses += usize::from(!first && !second);
            }
        }
        assert_eq!(misses, 0);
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
