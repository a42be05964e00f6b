//! Rays: the pinhole camera, sphere/plane intersection, shadow rays and Whitted recursion.
//!
//! Conventions MODEL.md leaves open, fixed by the project (the tracer follows the same ones):
//! `max_depth` counts surfaces on a path; shadow and secondary rays start `eps` off the surface
//! with `eps = 1e-4·max(1, max|p_i|)`; refraction uses the outward normal to decide entering or
//! exiting; total internal reflection moves kt onto the reflected ray.

use super::scene::{Camera, Object, Scene, Shape};
use super::shade::{local, Surface};
use super::vec3::V3;

/// The relative size of the ray offset off a surface.
const EPS_SCALE: f64 = 1e-4;
/// Where the pixel centre lies inside a pixel.
const PIXEL_CENTRE: f64 = 0.5;

/// A ray with a unit direction.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    /// Where it starts.
    pub origin: V3,
    /// Its unit direction.
    pub dir: V3,
}

/// The closest intersection along a ray.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// The point.
    pub p: V3,
    /// The outward (sphere) or given (plane) unit normal.
    pub n: V3,
    /// What was hit.
    pub object: &'a Object,
}

/// The primary ray through the centre of pixel (px, py), MODEL.md's camera formula.
pub fn primary_ray(camera: &Camera, width: u32, height: u32, px: u32, py: u32) -> Ray {
    let f = (camera.target - camera.eye).normalize();
    let s = f.cross(camera.up).normalize();
    let u = s.cross(f);
    let t = (camera.fov_deg.to_radians() / 2.0).tan();
    let (w, h) = (f64::from(width), f64::from(height));
    let aspect = w / h;
    let x = f64::from(px) + PIXEL_CENTRE;
    let y = f64::from(py) + PIXEL_CENTRE;
    let dir = f + s * ((2.0 * x / w - 1.0) * t * aspect) + u * ((1.0 - 2.0 * y / h) * t);
    Ray {
        origin: camera.eye,
        dir: dir.normalize(),
    }
}

/// The smallest `t` in `(0, t_max)` where the ray meets the shape.
fn intersect_shape(shape: &Shape, ray: &Ray, t_max: f64) -> Option<f64> {
    let in_range = |t: f64| (t > 0.0 && t < t_max).then_some(t);
    match *shape {
        Shape::Sphere { center, radius } => {
            let oc = ray.origin - center;
            let b = oc.dot(ray.dir);
            let c = oc.dot(oc) - radius * radius;
            let disc = b * b - c;
            if disc < 0.0 {
                return None;
            }
            let root = disc.sqrt();
            in_range(-b - root).or_else(|| in_range(-b + root))
        }
        Shape::Plane { point, normal } => {
            let denom = ray.dir.dot(normal);
            if denom == 0.0 {
                return None;
            }
            in_range((point - ray.origin).dot(normal) / denom)
        }
    }
}

/// The closest hit of the ray with any object, closer than `t_max`.
pub fn intersect<'a>(scene: &'a Scene, ray: &Ray, t_max: f64) -> Option<Hit<'a>> {
    let mut best: Option<(f64, &Object)> = None;
    for object in &scene.objects {
        let limit = best.map_or(t_max, |(t, _)| t);
        if let Some(t) = intersect_shape(&object.shape, ray, limit) {
            best = Some((t, object));
        }
    }
    let (t, object) = best?;
    let p = ray.origin + ray.dir * t;
    let n = match object.shape {
        Shape::Sphere { center, .. } => (p - center).normalize(),
        Shape::Plane { normal, .. } => normal,
    };
    Some(Hit { p, n, object })
}

/// The scale-aware offset distance at p.
fn eps_at(p: V3) -> f64 {
    EPS_SCALE * p.max_abs_component().max(1.0)
}

/// A ray leaving p along `dir`, nudged off the surface on the side `dir` goes.
fn spawn(p: V3, n_geom: V3, dir: V3) -> Ray {
    let side = if dir.dot(n_geom) >= 0.0 { 1.0 } else { -1.0 };
    Ray {
        origin: p + n_geom * (eps_at(p) * side),
        dir,
    }
}

/// `d − 2(d·n)n`.
pub fn reflect(d: V3, n: V3) -> V3 {
    d - n * (2.0 * d.dot(n))
}

/// The refracted direction for incoming `d` at a surface with outward normal `n_out`, or
/// `None` on total internal reflection.
pub fn refract(d: V3, n_out: V3, ior: f64) -> Option<V3> {
    let (eta, n) = if d.dot(n_out) < 0.0 {
        (1.0 / ior, n_out)
    } else {
        (ior, -n_out)
    };
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return None;
    }
    Some((d * eta + n * (eta * cos_i - k.sqrt())).normalize())
}

/// Whether nothing lies between the shadow-ray origin and the light.
fn lit(scene: &Scene, p: V3, n_view: V3, l: V3, distance: Option<f64>) -> bool {
    let ray = Ray {
        origin: p + n_view * eps_at(p),
        dir: l,
    };
    intersect(scene, &ray, distance.unwrap_or(f64::INFINITY)).is_none()
}

/// The radiance along a ray that would be the `depth`-th surface of its path (primary = 1).
pub fn trace(scene: &Scene, ray: &Ray, depth: u32) -> V3 {
    let Some(hit) = intersect(scene, ray, f64::INFINITY) else {
        return scene.render.background;
    };
    let m = &hit.object.material;
    let surface = Surface {
        p: hit.p,
        n: hit.n,
        v: -ray.dir,
        material: m,
        two_sided: hit.object.two_sided,
    };
    let mut total = local(scene, &surface, |n_view, l, d| {
        lit(scene, hit.p, n_view, l, d)
    });
    if depth >= scene.render.max_depth {
        return total;
    }
    let mut reflect_weight = m.reflect;
    if m.transmit != V3::ZERO {
        match refract(ray.dir, hit.n, m.ior) {
            Some(t_dir) => {
                let refracted = trace(scene, &spawn(hit.p, hit.n, t_dir), depth + 1);
                total = total + m.transmit.hadamard(refracted);
            }
            None => reflect_weight = reflect_weight + m.transmit,
        }
    }
    if reflect_weight != V3::ZERO {
        let r_dir = reflect(ray.dir, hit.n);
        let reflected = trace(scene, &spawn(hit.p, hit.n, r_dir), depth + 1);
        total = total + reflect_weight.hadamard(reflected);
    }
    total
}

/// Every pixel of the image, row by row from the top-left, one sample at the pixel centre.
pub fn render(scene: &Scene) -> Vec<V3> {
    let (w, h) = (scene.render.width, scene.render.height);
    (0..h)
        .flat_map(|py| (0..w).map(move |px| (px, py)))
        .map(|(px, py)| trace(scene, &primary_ray(&scene.camera, w, h, px, py), 1))
        .collect()
}
