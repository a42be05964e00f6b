//! Comparing the rasterizer with the ray tracer: both render a scene, the 8-bit outputs are
//! compared channel by channel, and pixels that differ are allowed only at silhouettes, which
//! the tracer's own acceleration structure finds (a pixel whose 3×3 neighbourhood sees more
//! than one object through the pixel centres).

use phong_model::{Image, NoProgress, Object, Renderer, Scene};
use phong_trace::{Ray, Tracer};
use std::sync::Arc;

/// The outcome of a comparison.
#[derive(Debug)]
pub struct Agreement {
    /// Pixels in the image.
    pub pixels: usize,
    /// Pixels whose channels all agree within the tolerance.
    pub within: usize,
    /// Pixels that disagree although no silhouette is near them.
    pub off_silhouette: Vec<(u32, u32, [u8; 3], [u8; 3])>,
    /// The largest channel difference anywhere.
    pub max_diff: u8,
}

impl Agreement {
    /// The fraction of pixels within the tolerance.
    pub fn fraction(&self) -> f64 {
        self.within as f64 / self.pixels as f64
    }
}

/// What counts as one surface when looking for silhouettes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edges {
    /// Object outlines only (smooth meshes: their inner edges do not show).
    Objects,
    /// Every triangle edge too (faceted meshes: each face has its own normal).
    Triangles,
}

/// The object each primitive id of the tracer's structure belongs to: triangles are numbered
/// mesh by mesh in scene order, then spheres, then planes.
fn object_of(scene: &Scene, edges: Edges) -> impl Fn(u32) -> u32 {
    let mut tri_ends = Vec::new();
    let mut total = 0u32;
    for o in &scene.objects {
        if let Object::Mesh(m) = o {
            total += m.triangles.len() as u32;
            tri_ends.push(total);
        }
    }
    move |prim| {
        if edges == Edges::Triangles {
            prim
        } else if prim < total {
            tri_ends.iter().position(|&e| prim < e).unwrap_or(0) as u32
        } else {
            1000 + prim - total
        }
    }
}

/// The id of the object seen through each pixel centre (`u32::MAX` for the background).
fn object_ids(tracer: &Tracer, scene: &Scene, edges: Edges) -> Vec<u32> {
    let (w, h) = (scene.settings.width, scene.settings.height);
    let cam = scene.camera.rays(w, h);
    let object = object_of(scene, edges);
    let mut ids = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let ray = Ray::new(cam.eye, cam.direction(x as f32 + 0.5, y as f32 + 0.5));
            ids.push(
                tracer
                    .accel()
                    .intersect(&ray)
                    .map_or(u32::MAX, |hit| object(hit.prim)),
            );
        }
    }
    ids
}

/// Renders `scene` with both back ends.
pub fn render_both(scene: Scene) -> (Image, Image, Tracer, Arc<Scene>) {
    let scene = Arc::new(scene);
    let mut raster = phong_raster::Rasterizer::new(scene.clone()).expect("rasterizer");
    let mut tracer = Tracer::new(scene.clone()).expect("tracer");
    let a = raster.render(&NoProgress).expect("raster render");
    let b = tracer.render(&NoProgress).expect("trace render");
    (a, b, tracer, scene)
}

/// Compares `raster` with `trace` in 8-bit output with `tolerance` (in 1/255).
pub fn compare(
    raster: &Image,
    trace: &Image,
    tracer: &Tracer,
    scene: &Scene,
    tolerance: u8,
    edges: Edges,
) -> Agreement {
    let (w, h) = (scene.settings.width, scene.settings.height);
    let t = scene.settings.output;
    let a = raster.to_rgb8(t);
    let b = trace.to_rgb8(t);
    let ids = object_ids(tracer, scene, edges);
    let silhouette = |x: u32, y: u32| {
        let c = ids[(y * w + x) as usize];
        (y.saturating_sub(1)..(y + 2).min(h)).any(|yy| {
            (x.saturating_sub(1)..(x + 2).min(w)).any(|xx| ids[(yy * w + xx) as usize] != c)
        })
    };
    let mut out = Agreement {
        pixels: (w * h) as usize,
        within: 0,
        off_silhouette: Vec::new(),
        max_diff: 0,
    };
    for y in 0..h {
        for x in 0..w {
            let k = (y * w + x) as usize * 3;
            let pa = [a[k], a[k + 1], a[k + 2]];
            let pb = [b[k], b[k + 1], b[k + 2]];
            let d = (0..3).map(|c| pa[c].abs_diff(pb[c])).max().unwrap_or(0);
            out.max_diff = out.max_diff.max(d);
            if d <= tolerance {
                out.within += 1;
            } else if !silhouette(x, y) {
                out.off_silhouette.push((x, y, pa, pb));
            }
        }
    }
    out
}

/// Per pixel, a bit per light that the tracer's shadow rays find blocked at the surface seen
/// through the pixel centre (0 for the background and for lights that cannot light the point).
pub fn shadow_masks(tracer: &Tracer, scene: &Scene) -> Vec<u64> {
    let (w, h) = (scene.settings.width, scene.settings.height);
    let cam = scene.camera.rays(w, h);
    let accel = tracer.accel();
    let mut masks = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let ray = Ray::new(cam.eye, cam.direction(x as f32 + 0.5, y as f32 + 0.5));
            let mut mask = 0u64;
            if let Some(hit) = accel.intersect(&ray) {
                let s = accel.surface(&ray, &hit);
                let eps = phong_trace::offset_epsilon(s.position);
                for (j, light) in scene.lights.iter().enumerate().take(64) {
                    let Some(sample) = light.sample(s.position) else {
                        continue;
                    };
                    let n = s.geometric_normal;
                    let n_f = if n.dot(sample.l) < 0.0 { -n } else { n };
                    let shadow =
                        Ray::segment(s.position + eps * n_f, sample.l, sample.distance - eps);
                    if accel.occluded(&shadow) {
                        mask |= 1 << j;
                    }
                }
            }
            masks.push(mask);
        }
    }
    masks
}

/// Whether pixel `(x, y)` lies within `radius` pixels of a change of `values`.
pub fn near_change(values: &[u64], w: u32, h: u32, x: u32, y: u32, radius: u32) -> bool {
    let c = values[(y * w + x) as usize];
    let (x0, x1) = (x.saturating_sub(radius), (x + radius + 1).min(w));
    let (y0, y1) = (y.saturating_sub(radius), (y + radius + 1).min(h));
    (y0..y1).any(|yy| (x0..x1).any(|xx| values[(yy * w + xx) as usize] != c))
}
