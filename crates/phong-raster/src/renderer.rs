//! The [`Rasterizer`]: a frame is the geometry stage (transform, clip, bin; in parallel), then
//! per tile, in parallel and in a fixed tile order, a visibility pass (planes, sphere impostors,
//! binned triangles into the tile's depth and id buffers), a shading pass (each visible sample
//! once) and the resolve into the output image.
//!
//! Every buffer — screen vertices, bins, per-thread tile buffers, Gouraud colours — lives in
//! the rasterizer and is reused by the next frame; after the first frame at a given size a
//! frame allocates nothing.

use crate::aa::SampleGrid;
use crate::analytic::Analytic;
use crate::clip::ClipPlanes;
use crate::geometry::{Geometry, CLIPPED};
use crate::gouraud::vertex_colors;
use crate::material_lights::MaterialLights;
use crate::raster::{draw_with_ids, TileTarget, NO_BARY};
use crate::scene_data::{Primitive, SceneData};
use crate::shade8::LightProducts;
use crate::shading::{resolve, shade_tile, Rows, ShadeContext, Visible};
use crate::shadow::ShadowMaps;
use crate::simd::Level;
use crate::spec_floor::SpecFloors;
use crate::spot_cull::cull_spots;
use crate::tiles::TileGrid;
use crate::view::View;
use glam::Vec3;
use phong_model::{Image, Limits, Progress, RenderError, RenderStats, Renderer, Scene};
use rayon::prelude::*;
#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T1};
use std::sync::{Arc, Mutex};

/// One worker's tile buffers.
#[derive(Debug, Default)]
struct Scratch {
    depth: Vec<f32>,
    ids: Vec<u32>,
    bary: Vec<[f32; 2]>,
    colors: Vec<Vec3>,
    row: Vec<Vec3>,
    /// The lights the tile skips ([`crate::spot_cull`]).
    skip: Vec<bool>,
}

/// The real-time CPU rasterizer back end (`--backend raster`).
pub struct Rasterizer {
    data: SceneData,
    level: Level,
    geometry: Geometry,
    /// The view `geometry` was built for; `None` once the scene's geometry changed.
    geometry_for: Option<GeometryKey>,
    analytic: Analytic,
    gouraud: Vec<Vec3>,
    shadows: Option<ShadowMaps>,
    /// Whether the lights may have changed since `shadows` were drawn (the objects have not).
    shadows_stale: bool,
    floors: SpecFloors,
    /// The materials' coefficients times the lights' colours, rebuilt every frame.
    products: MaterialLights<LightProducts>,
    scratch: Vec<Mutex<Scratch>>,
    stats: RenderStats,
    /// Whether tiles skip the spot lights they lie outside of (off only to test that it
    /// changes nothing).
    spot_culling: bool,
    /// How many tiles of the last frame skipped a light (for tests).
    culled_tiles: std::sync::atomic::AtomicU32,
}

/// Limits that only refuse an empty image: the caller (the CLI) applies the real ones.
const NO_LIMITS: Limits = Limits {
    max_side: u32::MAX,
    max_pixels: u64::MAX,
    max_samples: u32::MAX,
    max_triangles: u64::MAX,
    max_memory_bytes: u64::MAX,
};

impl Rasterizer {
    /// Prepares per-object data (vertex buffers in world space, tile bins' storage).
    pub fn new(scene: Arc<Scene>) -> Result<Rasterizer, RenderError> {
        let start = std::time::Instant::now();
        let data = SceneData::new(scene)?;
        let mut r = Rasterizer {
            data,
            level: Level::detect(),
            geometry: Geometry::default(),
            geometry_for: None,
            analytic: Analytic::default(),
            gouraud: Vec::new(),
            shadows: None,
            shadows_stale: false,
            floors: SpecFloors::default(),
            products: MaterialLights::default(),
            scratch: Vec::new(),
            stats: RenderStats::default(),
            spot_culling: true,
            culled_tiles: Default::default(),
        };
        r.stats.build_ms = start.elapsed().as_secs_f64() * 1e3;
        Ok(r)
    }

    /// Replaces the scene (e.g. a viewer moved a light) keeping buffers. Where only lights,
    /// materials, settings or the camera changed (the objects are equal), the prepared
    /// geometry is kept and only the material tables are rebuilt, and the next frame with
    /// shadows draws only the shadow maps of lights that changed ([`ShadowMaps::update`]).
    pub fn set_scene(&mut self, scene: Arc<Scene>) -> Result<(), RenderError> {
        if self.data.update_materials(&scene) {
            self.shadows_stale = true;
        } else {
            self.data = SceneData::new(scene)?;
            self.geometry_for = None;
            self.shadows = None;
        }
        Ok(())
    }

    /// How many shadow maps the last frame that needed new ones drew (a point light's cube
    /// counts six; maps kept from before are not counted): for tests.
    pub fn shadow_maps_drawn(&self) -> usize {
        self.shadows.as_ref().map_or(0, ShadowMaps::drawn)
    }

    /// The SIMD level the visibility and shading passes run on: the best this CPU has, unless
    /// [`Rasterizer::set_level`] chose another.
    pub fn level(&self) -> Level {
        self.level
    }

    /// Runs the visibility and shading passes on `level` from the next frame on — the
    /// portable lanes on a CPU with AVX2, to compare the two paths on whole frames. A level
    /// this CPU lacks falls back to [`Level::Portable`]. (The geometry stage keeps the best
    /// level: its eight-lane steps compute the scalar bits exactly.)
    pub fn set_level(&mut self, level: Level) {
        self.level = level.supported();
    }
}

/// What the geometry stage's output depends on besides the objects: the camera transform
/// and the sample grid (the tiles follow from it).
#[derive(Clone, Copy, Debug, PartialEq)]
struct GeometryKey {
    clip_from_world: glam::Mat4,
    eye: Vec3,
    grid_w: u32,
    grid_h: u32,
    samples: (u32, u32),
    znear: f32,
}

impl GeometryKey {
    fn of(view: &View) -> GeometryKey {
        GeometryKey {
            clip_from_world: view.clip_from_world,
            eye: view.rays.eye,
            grid_w: view.grid_w,
            grid_h: view.grid_h,
            samples: (view.grid.a, view.grid.b),
            znear: view.znear,
        }
    }
}

/// Writes tiles' pixels into the output image from worker threads.
struct ImageWriter {
    ptr: *mut Vec3,
    width: usize,
    len: usize,
}

// SAFETY: the writer only hands out writes to disjoint pixel ranges (each tile owns its own
// rectangle of the image), see `row`.
unsafe impl Sync for ImageWriter {}

impl ImageWriter {
    /// Row `y`'s `width` pixels from column `x`, to write.
    ///
    /// # Safety
    /// No two threads may write the same pixel during one frame, and no two rows handed out may
    /// be alive at once over the same pixels; tiles are disjoint rectangles, and each tile is
    /// rendered by exactly one task.
    // A shared writer hands out mutable rows: that is its purpose (each task, holding `&self`,
    // writes its own tile), and the safety contract above is what makes it sound.
    #[allow(clippy::mut_from_ref)]
    #[inline(always)]
    unsafe fn row(&self, x: u32, y: u32, width: usize) -> &mut [Vec3] {
        let start = y as usize * self.width + x as usize;
        assert!(
            start + width <= self.len && x as usize + width <= self.width,
            "tile row outside the image"
        );
        // SAFETY: in bounds (asserted), and disjoint from every other live row (caller).
        unsafe { std::slice::from_raw_parts_mut(self.ptr.add(start), width) }
    }

    /// Copies `pixels` to row `y` from column `x`.
    ///
    /// # Safety
    /// As for [`ImageWriter::row`].
    unsafe fn write_row(&self, x: u32, y: u32, pixels: &[Vec3]) {
        // SAFETY: the caller's guarantee.
        unsafe { self.row(x, y, pixels.len()) }.copy_from_slice(pixels);
    }
}

/// The rows of one tile's pixels in the output image, for [`shade_tile`] to write directly
/// (one sample per pixel).
struct TileRows<'a> {
    writer: &'a ImageWriter,
    /// The tile's first column and row, in pixels.
    x: u32,
    y: u32,
}

impl Rows for TileRows<'_> {
    #[inline(always)]
    fn row(&mut self, j: usize, width: usize) -> &mut [Vec3] {
        // SAFETY: only this tile's task touches these pixels during the frame (tiles are
        // disjoint rectangles, each rendered by one task), and the row lives no longer than the
        // borrow of `self`: `shade_tile` holds one row at a time.
        unsafe { self.writer.row(self.x, self.y + j as u32, width) }
    }
}

impl Renderer for Rasterizer {
    fn name(&self) -> &'static str {
        "raster"
    }

    fn render_into(
        &mut self,
        target: &mut Image,
        progress: &dyn Progress,
    ) -> Result<(), RenderError> {
        let scene = self.data.scene.clone();
        let s = &scene.settings;
        NO_LIMITS.check_image(s.width, s.height, s.samples)?;
        let grid = SampleGrid::new(s.samples);
        let view = View::new(&scene, grid, self.data.bounds);
        let tiles = TileGrid::new(view.grid_w, view.grid_h, grid);
        target.resize(s.width, s.height);
        let planes = ClipPlanes::new(view.znear, view.grid_w, view.grid_h);
        // The geometry stage depends only on the objects and the view: a frame that sees the
        // same (a benchmark, a viewer changing lights) reuses the last one's.
        let key = GeometryKey::of(&view);
        if self.geometry_for != Some(key) {
            self.geometry.run(&self.data, &view, &planes, &tiles);
            self.geometry_for = Some(key);
        }
        self.analytic.setup(&self.data, &view, &tiles);
        if scene.shadows(false) && (self.shadows.is_none() || self.shadows_stale) {
            self.shadows = Some(ShadowMaps::update(&self.data, self.shadows.take()));
            self.shadows_stale = false;
        }
        let shadows = if scene.shadows(false) {
            self.shadows.as_ref()
        } else {
            None
        };
        if !self.data.gouraud_slots.is_empty() {
            let vis = |j: usize, p: Vec3, n: Vec3, _: &phong_model::LightSample| match shadows {
                None => true,
                Some(m) => m.visibility(j, p, n) >= 0.5,
            };
            vertex_colors(&self.data, view.rays.eye, &vis, &mut self.gouraud);
        }
        // Materials and lights may change between frames (a viewer): a small table, rebuilt.
        self.floors
            .update(&self.data.shading_materials, &scene.lights);
        self.products.update(
            &self.data.shading_materials,
            &scene.lights,
            LightProducts::new,
        );
        let threads = rayon::current_num_threads().max(1);
        if self.scratch.len() < threads {
            self.scratch.resize_with(threads, Default::default);
        }
        let tile_samples = (tiles.tile_w * tiles.tile_h) as usize;
        let ctx = ShadeContext {
            data: &self.data,
            view: &view,
            gouraud: &self.gouraud,
            shadows,
            terms: s.terms,
            floors: &self.floors,
            products: &self.products,
            background: if s.terms.emission {
                s.background
            } else {
                Vec3::ZERO
            },
        };
        let writer = ImageWriter {
            ptr: target.pixels.as_mut_ptr(),
            width: s.width as usize,
            len: target.pixels.len(),
        };
        let (geometry, analytic, scratch, level) =
            (&self.geometry, &self.analytic, &self.scratch, self.level);
        let (spot_culling, triangles) = (self.spot_culling, self.data.triangles.len() as u32);
        let culled_tiles = &self.culled_tiles;
        culled_tiles.store(0, std::sync::atomic::Ordering::Relaxed);
        progress.start(tiles.count() as u64);
        (0..tiles.count()).into_par_iter().for_each(|t| {
            let slot = rayon::current_thread_index().unwrap_or(0) % scratch.len();
            let mut guard = scratch[slot].lock().unwrap_or_else(|e| e.into_inner());
            let sc = &mut *guard;
            sc.depth.clear();
            sc.depth.resize(tile_samples, 0.0);
            sc.ids.clear();
            sc.ids.resize(tile_samples, 0);
            // Read only where a triangle wrote them: no clearing needed.
            sc.bary.resize(tile_samples, NO_BARY);
            let rect = tiles.rect(t);
            let n = (rect.width() * rect.height()) as usize;
            let mut target = TileTarget {
                rect,
                depth: &mut sc.depth[..n],
                ids: &mut sc.ids[..n],
                bary: &mut sc.bary[..n],
            };
            analytic.draw(&view, t, &mut target);
            draw_binned(level, &self.data, geometry, t, &mut target);
            let visible = Visible {
                ids: &sc.ids[..n],
                keys: &sc.depth[..n],
                bary: &sc.bary[..n],
            };
            let skip = if spot_culling {
                cull_spots(
                    level,
                    &scene.lights,
                    &view,
                    rect,
                    visible.ids,
                    visible.keys,
                    triangles,
                    &mut sc.skip,
                )
            } else {
                &[]
            };
            if !skip.is_empty() {
                culled_tiles.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            if grid.a == 1 && grid.b == 1 {
                // One sample per pixel: shade straight into the image (nothing to resolve).
                let mut rows = TileRows {
                    writer: &writer,
                    x: rect.x0,
                    y: rect.y0,
                };
                shade_tile(level, &ctx, rect, &visible, skip, &mut rows);
            } else {
                sc.colors.resize(tile_samples, Vec3::ZERO);
                shade_tile(level, &ctx, rect, &visible, skip, &mut sc.colors[..n]);
                resolve(grid, rect, &sc.colors[..n], &mut sc.row, &mut |x, y, px| {
                    // SAFETY: tile `t` writes only its own pixels, and each tile runs once.
                    unsafe { writer.write_row(x, y, px) }
                });
            }
            progress.advance(1);
        });
        progress.finish();
        self.stats.primary_rays = view.grid_w as u64 * view.grid_h as u64;
        Ok(())
    }

    fn forget_view(&mut self) {
        self.geometry_for = None;
    }

    fn stats(&self) -> RenderStats {
        self.stats
    }
}

/// Draws tile `t`'s binned triangles, chunk by chunk, in scene order (on AVX2 the unclipped
/// ones eight at a time, [`crate::raster8`]).
fn draw_binned(
    level: Level,
    data: &SceneData,
    geometry: &Geometry,
    t: usize,
    target: &mut TileTarget,
) {
    #[cfg(target_arch = "x86_64")]
    if level == Level::Avx2 {
        // SAFETY: `Level::Avx2` is only detected where the CPU has AVX2 (and the rasterizer's
        // level is the detected one or, through `set_level`, portable).
        unsafe { draw_binned_avx2(data, geometry, t, target) };
        return;
    }
    let _ = level;
    let verts = &geometry.vertices;
    for chunk in &geometry.chunks {
        for &e in &chunk.bins[t] {
            if e & CLIPPED != 0 {
                draw_clipped(data, chunk, e, target);
            } else {
                let [a, b, c] = data.triangles[e as usize];
                let v = [verts[a as usize], verts[b as usize], verts[c as usize]];
                draw_with_ids(&v, data.id_of(Primitive::Triangle(e)), false, true, target);
            }
        }
    }
}

/// Draws binned entry `e`, a clipped piece of `chunk`.
#[inline(always)]
fn draw_clipped(data: &SceneData, chunk: &crate::geometry::Chunk, e: u32, target: &mut TileTarget) {
    let piece = &chunk.clipped[(e & !CLIPPED) as usize];
    let id = data.id_of(Primitive::Triangle(piece.triangle));
    draw_with_ids(&piece.vertices, id, false, false, target);
}

/// [`draw_binned`] on AVX2: runs of unclipped triangles go to [`crate::raster8::draw8`] eight
/// at a time, in order; a clipped piece ends the run.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn draw_binned_avx2(data: &SceneData, geometry: &Geometry, t: usize, target: &mut TileTarget) {
    let verts = &geometry.vertices;
    let mut tris = [[0u32; 3]; 8];
    let mut ids = [0u32; 8];
    let mut n = 0;
    for chunk in &geometry.chunks {
        for &e in &chunk.bins[t] {
            if e & CLIPPED != 0 {
                if n > 0 {
                    crate::raster8::draw8::<true>(&tris, &ids, n, verts, target);
                    n = 0;
                }
                draw_clipped(data, chunk, e, target);
                continue;
            }
            // The shading pass reads the record of every triangle that wins a sample: a
            // scattered read of a large array (40 bytes a triangle; 40 MB for a million), which
            // stalled it. Fetched now (into L2: a tile's records outgrow L1), they are cached
            // by the time the tile is shaded (dense_k1 27.5 → 26.0 ms, still camera).
            let rec = data
                .tri_shade
                .as_ptr()
                .wrapping_add(e as usize)
                .cast::<i8>();
            _mm_prefetch::<_MM_HINT_T1>(rec);
            _mm_prefetch::<_MM_HINT_T1>(rec.wrapping_add(39));
            tris[n] = data.triangles[e as usize];
            ids[n] = data.id_of(Primitive::Triangle(e));
            n += 1;
            if n == 8 {
                crate::raster8::draw8::<true>(&tris, &ids, n, verts, target);
                n = 0;
            }
        }
    }
    if n > 0 {
        // The lanes past `n` hold earlier triangles' indices or zeros (vertex 0 exists: a
        // triangle was binned): valid, and not drawn.
        crate::raster8::draw8::<true>(&tris, &ids, n, verts, target);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::{
        Attenuation, Camera, Light, Material, Object, OutputTransform, PointLight, SpotCone,
        SpotLight,
    };

    /// A hilly grid mesh lit by narrow and wide spot lights (and a point light), seen at a
    /// slant so that tiles span a range of depths.
    fn spot_scene() -> Scene {
        let mut s = Scene {
            camera: Camera {
                eye: Vec3::new(0.0, 6.0, 9.0),
                target: Vec3::new(0.0, 0.0, -1.0),
                up: Vec3::Y,
                fov: 50f32.to_radians(),
            },
            ..Scene::default()
        };
        s.settings.width = 160;
        s.settings.height = 120;
        s.settings.shadows = Some(false);
        s.settings.output = OutputTransform::Linear;
        s.materials.push(Material {
            specular: Vec3::splat(0.6),
            shininess: 24.0,
            ..Material::default()
        });
        let mut m = crate::test_mesh::hills(60, [-8.0, -10.0], 16.0, |x, z| {
            0.4 * (0.9 * x).sin() * (0.7 * z).cos()
        });
        m.normals = m
            .positions
            .iter()
            .map(|p| {
                let (dx, dz) = (
                    0.36 * (0.9 * p.x).cos() * (0.7 * p.z).cos(),
                    -0.28 * (0.9 * p.x).sin() * (0.7 * p.z).sin(),
                );
                Vec3::new(-dx, 1.0, -dz).normalize()
            })
            .collect();
        s.objects.push(Object::Mesh(Arc::new(m)));
        let spot = |position: Vec3, target: Vec3, degrees: f32, soft: bool| {
            let mut cone = SpotCone::new(degrees.to_radians());
            if soft {
                cone.cos_inner = Some((0.6 * degrees).to_radians().cos());
                cone.exponent = 2.0;
            }
            Light::Spot(SpotLight {
                position,
                direction: (target - position).normalize(),
                diffuse: Vec3::new(0.9, 0.8, 0.6),
                specular: Vec3::splat(0.7),
                ambient: Vec3::splat(0.02),
                attenuation: Attenuation {
                    coefficients: [1.0, 0.02, 0.01],
                    range: None,
                },
                cone,
            })
        };
        s.lights = vec![
            spot(
                Vec3::new(-3.0, 4.0, -2.0),
                Vec3::new(-3.5, 0.0, -3.0),
                12.0,
                false,
            ),
            spot(
                Vec3::new(2.0, 5.0, 1.0),
                Vec3::new(2.5, 0.0, 0.0),
                25.0,
                true,
            ),
            spot(
                Vec3::new(0.0, 2.0, -6.0),
                Vec3::new(0.0, 0.0, -9.0),
                6.0,
                false,
            ),
            Light::Point(PointLight::new(Vec3::new(1.0, 3.0, 4.0))),
        ];
        s
    }

    /// Skipping the spot lights a tile lies outside of changes no bit of the image, and some
    /// tiles do skip some (the scene's cones are narrow enough), with 1×1 and 2×2 samples.
    #[test]
    fn spot_culling_changes_nothing() {
        for samples in [1, 4] {
            let mut scene = spot_scene();
            scene.settings.samples = samples;
            let scene = Arc::new(scene);
            let mut runs = Vec::new();
            for culling in [true, false] {
                let mut r = Rasterizer::new(scene.clone()).unwrap();
                r.spot_culling = culling;
                let mut image = Image::new(1, 1);
                r.render_into(&mut image, &phong_model::NoProgress).unwrap();
                runs.push((r, image));
            }
            let images = [&runs[0].1, &runs[1].1];
            let bits = |im: &Image| -> Vec<u32> {
                im.pixels
                    .iter()
                    .flat_map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
                    .collect()
            };
            assert!(
                bits(images[0]) == bits(images[1]),
                "{samples} samples: images differ"
            );
            // Some light reaches some pixel (the image is not black).
            assert!(images[0].pixels.iter().any(|p| p.x > 0.05));
            // Culling happens (in the culling render).
            let culled = runs[0]
                .0
                .culled_tiles
                .load(std::sync::atomic::Ordering::Relaxed);
            let grid = SampleGrid::new(samples);
            let tiles = TileGrid::new(160 * grid.a, 120 * grid.b, grid).count();
            assert!(
                culled > 0 && (culled as usize) < tiles,
                "{culled} of {tiles} tiles skip a light"
            );
        }
    }

    /// A scene change that keeps the objects redraws only the shadow maps of the lights that
    /// changed — none for a new camera, a new material or lights in another order, one cube for
    /// a moved point light — and every frame equals, bit for bit, a new rasterizer's frame of
    /// the same scene.
    #[test]
    fn shadow_maps_are_kept_for_unchanged_lights() {
        let mut scene = spot_scene();
        scene.settings.shadows = Some(true);
        // An occluder over the hills, in the point light's and the wide spot's way.
        scene.objects.push(Object::Sphere(phong_model::Sphere {
            center: Vec3::new(1.0, 1.3, 0.5),
            radius: 0.6,
            material: 0,
            two_sided: false,
        }));
        let bits = |im: &Image| -> Vec<u32> {
            im.pixels
                .iter()
                .flat_map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
                .collect()
        };
        let fresh = |scene: &Scene| {
            let mut r = Rasterizer::new(Arc::new(scene.clone())).unwrap();
            let mut image = Image::new(1, 1);
            r.render_into(&mut image, &phong_model::NoProgress).unwrap();
            (bits(&image), r.shadow_maps_drawn())
        };
        let mut r = Rasterizer::new(Arc::new(scene.clone())).unwrap();
        let mut image = Image::new(1, 1);
        r.render_into(&mut image, &phong_model::NoProgress).unwrap();
        // Three spot frusta and a point light's cube.
        assert_eq!(r.shadow_maps_drawn(), 9);
        assert_eq!(bits(&image), fresh(&scene).0);
        let mut step = |scene: &Scene, drawn: usize, what: &str| {
            let before = bits(&image);
            r.set_scene(Arc::new(scene.clone())).unwrap();
            r.render_into(&mut image, &phong_model::NoProgress).unwrap();
            assert_eq!(r.shadow_maps_drawn(), drawn, "{what}: maps drawn");
            let (want, all) = fresh(scene);
            assert!(
                bits(&image) == want,
                "{what}: the frame differs from a new one's"
            );
            // Every change but the new order shows, and the shadows are there (the frame
            // without them differs).
            assert!(
                bits(&image) != before || what == "lights reordered",
                "{what}: the frame did not change"
            );
            let mut unshadowed = scene.clone();
            unshadowed.settings.shadows = Some(false);
            assert!(fresh(&unshadowed).0 != want, "{what}: no shadows");
            all
        };
        scene.camera.eye += Vec3::new(0.5, 0.2, -0.3);
        step(&scene, 0, "camera moved");
        scene.materials[0].shininess = 60.0;
        step(&scene, 0, "material changed");
        scene.lights.swap(0, 1);
        step(&scene, 0, "lights reordered");
        if let Light::Point(p) = &mut scene.lights[3] {
            p.position += Vec3::new(0.3, 0.0, 0.2);
        }
        step(&scene, 6, "point light moved");
        if let Light::Spot(s) = &mut scene.lights[2] {
            s.cone = SpotCone::new(8f32.to_radians());
        }
        step(&scene, 1, "spot cone narrowed");
        scene.lights.pop();
        // Fewer maps: the others keep their sides (well under the memory cap).
        assert_eq!(step(&scene, 0, "point light removed"), 3);
    }
}
