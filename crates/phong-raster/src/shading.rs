//! The shading pass of a tile: every sample's surface is rebuilt from what the visibility
//! pass left there ([`crate::surface8`]: primitive id, depth key, barycentric weights), sixteen
//! samples of a row at a time are lit by [`crate::shade8`] (so each visible sample is shaded
//! exactly once, however much overdraw the visibility pass had), and the tile's pixels are
//! resolved from their samples.
//!
//! The lighting runs on AVX2+FMA when the CPU has them ([`Level::Avx2`]) and on the portable
//! lanes otherwise; the rasterizer picks the level once, when it is created.

use crate::aa::SampleGrid;
use crate::material_lights::MaterialLights;
use crate::scene_data::{SceneData, NO_PRIMITIVE};
use crate::shade8::{shade8_masked, Geom8, LightProducts, Mat8, PerLight, Unshadowed, Visibility};
use crate::shadow::ShadowMaps;
use crate::simd::portable::Portable;
use crate::simd::{Lanes, Level, LANES, V3};
use crate::spec_floor::SpecFloors;
use crate::surface8::{smooth_triangles8, surfaces8, Hits};
use crate::tiles::TileRect;
use crate::view::View;
use glam::Vec3;
use phong_model::TermMask;

/// What every tile of a frame shades with.
pub struct ShadeContext<'a> {
    /// The scene.
    pub data: &'a SceneData,
    /// The frame's camera.
    pub view: &'a View,
    /// This frame's Gouraud vertex colours.
    pub gouraud: &'a [Vec3],
    /// Shadow maps, when shadows are on.
    pub shadows: Option<&'a ShadowMaps>,
    /// The terms kept (`scene.settings.terms`).
    pub terms: TermMask,
    /// The cosine floors of the highlights ([`crate::spec_floor`]).
    pub floors: &'a SpecFloors,
    /// The materials' coefficients times the lights' colours ([`LightProducts`]).
    pub products: &'a MaterialLights<LightProducts>,
    /// What a sample that shows nothing gets: the background, or black where the mask drops
    /// emission (which owns the background).
    pub background: Vec3,
}

/// What the visibility pass left in a tile, row-major over its rectangle.
pub struct Visible<'a> {
    /// The primitive id of each sample.
    pub ids: &'a [u32],
    /// The depth key (`1/z`) of each sample.
    pub keys: &'a [f32],
    /// The barycentric weights of each sample's triangle ([`crate::raster::TileTarget::bary`]).
    pub bary: &'a [[f32; 2]],
}

/// Shades the samples of `rect` that `vis` describes into `out` (row-major over the rectangle),
/// skipping the lights `skip` flags (empty: none; see [`crate::spot_cull`]).
pub fn shade_tile(
    level: Level,
    ctx: &ShadeContext,
    rect: TileRect,
    vis: &Visible,
    skip: &[bool],
    out: &mut (impl Rows + ?Sized),
) {
    // `Level` is public, so a caller could ask for AVX2 on a CPU without it: check again (the
    // detection is cached, this costs a load per tile).
    #[cfg(target_arch = "x86_64")]
    if level == Level::Avx2 && Level::detect() == Level::Avx2 {
        // SAFETY: AVX2 and FMA were just detected.
        unsafe { shade_tile_avx2(ctx, rect, vis, skip, out) };
        return;
    }
    let _ = level;
    shade_tile_lanes::<Portable>(ctx, rect, vis, skip, out)
}

/// [`shade_tile_lanes`] compiled for AVX2+FMA.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn shade_tile_avx2(
    ctx: &ShadeContext,
    rect: TileRect,
    vis: &Visible,
    skip: &[bool],
    out: &mut (impl Rows + ?Sized),
) {
    shade_tile_lanes::<crate::simd::avx2::Avx>(ctx, rect, vis, skip, out)
}

/// Where a tile's shaded samples go, row by row: a tile-sized buffer (`[Vec3]`, row-major
/// over the tile, to be resolved) or, with one sample per pixel, the output image itself.
pub trait Rows {
    /// Row `j` of the tile, as many colours as the tile is wide.
    fn row(&mut self, j: usize, width: usize) -> &mut [Vec3];
}

impl Rows for [Vec3] {
    #[inline(always)]
    fn row(&mut self, j: usize, width: usize) -> &mut [Vec3] {
        &mut self[j * width..(j + 1) * width]
    }
}

#[inline(always)]
fn shade_tile_lanes<V: Lanes>(
    ctx: &ShadeContext,
    rect: TileRect,
    vis: &Visible,
    skip: &[bool],
    out: &mut (impl Rows + ?Sized),
) {
    let w = rect.width() as usize;
    for j in 0..rect.height() as usize {
        let out_row = out.row(j, w);
        let mut i = 0;
        while i < w {
            let n = (w - i).min(LANES);
            let base = j * w + i;
            let row = &mut out_row[i..i + n];
            let lane_ids = &vis.ids[base..base + n];
            if lane_ids.iter().all(|&id| id == NO_PRIMITIVE) {
                row.fill(ctx.background);
                i += LANES;
                continue;
            }
            let (sx, sy) = (rect.x0 + i as u32, rect.y0 + j as u32);
            let hits = Hits {
                ids: lane_ids,
                keys: &vis.keys[base..base + n],
                bary: &vis.bary[base..base + n],
            };
            i += LANES;
            // The common case (sixteen lit samples of one or two materials) skips
            // `surfaces8`'s bookkeeping; the lighting has one call site (inlined once, closures
            // and all).
            let (geom, mat, material, partial) =
                match smooth_triangles8::<V>(ctx.data, ctx.view, &hits, sx, sy) {
                    Some((geom, mat, material)) => (geom, mat, material, None),
                    None => {
                        let slow = surfaces8::<V>(
                            ctx.data,
                            ctx.view,
                            ctx.gouraud,
                            &hits,
                            sx,
                            sy,
                            ctx.background,
                        );
                        if !slow.lit.iter().any(|&b| b) {
                            row.copy_from_slice(&slow.fixed[..n]);
                            continue;
                        }
                        // Lanes not to light keep their fixed colour.
                        let partial =
                            (!slow.lit.iter().all(|&b| b)).then_some((slow.lit, slow.fixed));
                        (slow.geom, slow.mat, slow.material, partial)
                    }
                };
            let c = light8(ctx, &geom, &mat, material, skip);
            let Some((lit, fixed)) = partial else {
                store8(c, row);
                continue;
            };
            let (r, g, b) = (c.x.to_array(), c.y.to_array(), c.z.to_array());
            for lane in 0..n {
                row[lane] = if lit[lane] {
                    Vec3::new(r[lane], g[lane], b[lane])
                } else {
                    fixed[lane]
                };
            }
        }
    }
}

/// The lit colour of sixteen points of material `material` (when they share one), without the
/// lights `skip` flags.
#[inline(always)]
fn light8<V: Lanes>(
    ctx: &ShadeContext,
    geom: &Geom8<V>,
    mat: &Mat8<V>,
    material: Option<u32>,
    skip: &[bool],
) -> V3<V> {
    let scene = &ctx.data.scene;
    let (lights, model) = (&scene.lights, scene.settings.specular);
    // A group of one material (its `mat` is that material's splat) reads the frame's tables.
    let per = match material {
        Some(m) => PerLight {
            floors: ctx.floors.of(m),
            products: ctx.products.of(m),
            skip,
        },
        None => PerLight {
            skip,
            ..PerLight::NONE
        },
    };
    // Three instantiations: without shadows `V_j = 1` is a constant the compiler folds away,
    // and the whole model (the common case) folds the mask away.
    match (ctx.shadows, ctx.terms.is_all()) {
        (None, true) => shade8_masked::<V>(
            geom,
            mat,
            lights,
            model,
            &TermMask::ALL,
            per,
            &mut Unshadowed,
        ),
        (None, false) => {
            shade8_masked::<V>(geom, mat, lights, model, &ctx.terms, per, &mut Unshadowed)
        }
        (Some(sh), _) => shade8_masked::<V>(
            geom,
            mat,
            lights,
            model,
            &ctx.terms,
            per,
            &mut ShadowLanes { maps: sh, geom },
        ),
    }
}

/// The shadow maps' `V_j` for sixteen points (always inlined, see [`Visibility`]).
struct ShadowLanes<'a, V: Lanes> {
    maps: &'a ShadowMaps,
    geom: &'a Geom8<V>,
}

impl<V: Lanes> Visibility<V> for ShadowLanes<'_, V> {
    #[inline(always)]
    fn visible(&mut self, j: usize, n: &V3<V>, l: &V3<V>, lit: V::Mask) -> V {
        self.maps.visibility_lanes::<V>(j, self.geom, n, l, lit)
    }
}

/// Writes sixteen colours to `row` (a whole group: interleaved in registers; fewer lanes at a
/// tile's right edge: one by one).
#[inline(always)]
fn store8<V: Lanes>(c: V3<V>, row: &mut [Vec3]) {
    match <&mut [f32; 3 * LANES]>::try_from(bytemuck::cast_slice_mut::<Vec3, f32>(row)) {
        Ok(out) => V::store_xyz(c.x, c.y, c.z, out),
        Err(_) => {
            let (r, g, b) = (c.x.to_array(), c.y.to_array(), c.z.to_array());
            for (lane, px) in row.iter_mut().enumerate() {
                *px = Vec3::new(r[lane], g[lane], b[lane]);
            }
        }
    }
}

/// Averages each pixel's `a × b` samples of tile `rect` (colours row-major over it) and hands
/// every resolved row to `write(x, y, pixels)` in output pixel coordinates.
pub fn resolve(
    grid: SampleGrid,
    rect: TileRect,
    colors: &[Vec3],
    row_buf: &mut Vec<Vec3>,
    write: &mut impl FnMut(u32, u32, &[Vec3]),
) {
    let w = rect.width() as usize;
    let (a, b) = (grid.a as usize, grid.b as usize);
    let px0 = rect.x0 / grid.a;
    let py0 = rect.y0 / grid.b;
    let pw = w / a;
    if a == 1 && b == 1 {
        for y in 0..rect.height() as usize {
            write(px0, py0 + y as u32, &colors[y * w..(y + 1) * w]);
        }
        return;
    }
    let inv = 1.0 / (a * b) as f32;
    for y in 0..rect.height() as usize / b {
        row_buf.clear();
        for x in 0..pw {
            let mut sum = Vec3::ZERO;
            for sy in 0..b {
                let base = (y * b + sy) * w + x * a;
                for c in &colors[base..base + a] {
                    sum += *c;
                }
            }
            row_buf.push(sum * inv);
        }
        write(px0, py0 + y as u32, row_buf);
    }
}
