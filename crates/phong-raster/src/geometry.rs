//! The geometry stage of a frame: every mesh vertex to clip and screen space, then every
//! triangle culled, clipped where it must be, and binned into the tiles its bounding box
//! touches. Both steps run in parallel; binning works on fixed chunks of triangles, each with
//! its own bins, and a tile reads the chunks in order, so the triangles of a tile are always in
//! scene order whatever the thread count (depth ties then resolve the same way every time).
//!
//! All storage is kept between frames: vectors are cleared, not dropped.

use crate::clip::ClipPlanes;
use crate::closed::Component;
use crate::raster::{footprint, ScreenVertex, OUT_NEAR};
use crate::scene_data::SceneData;
use crate::simd::Level;
use crate::tiles::TileGrid;
use crate::view::View;
use rayon::prelude::*;

/// Triangles per binning chunk: large enough to amortize a chunk's bins, small enough to
/// balance two or more threads on a million triangles.
pub const TRIANGLES_PER_CHUNK: usize = 16 * 1024;
/// Vertices per transform task.
const VERTICES_PER_TASK: usize = 16 * 1024;
/// Marks a bin entry that indexes the chunk's clipped triangles rather than the scene's.
pub const CLIPPED: u32 = 1 << 31;

/// A piece of a triangle that clipping produced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClippedTriangle {
    /// Its screen vertices (all in front of the near plane, inside the guard band).
    pub vertices: [ScreenVertex; 3],
    /// The global index of the triangle it came from.
    pub triangle: u32,
}

/// One chunk's bins.
#[derive(Clone, Debug, Default)]
pub struct Chunk {
    /// Per tile, the entries of this chunk's triangles that touch it, in triangle order.
    pub bins: Vec<Vec<u32>>,
    /// Clipped pieces, referenced by entries with the [`CLIPPED`] bit.
    pub clipped: Vec<ClippedTriangle>,
}

/// The per-frame geometry buffers.
#[derive(Clone, Debug, Default)]
pub struct Geometry {
    /// Every vertex in screen space.
    pub vertices: Vec<ScreenVertex>,
    /// The binning chunks.
    pub chunks: Vec<Chunk>,
    /// Per mesh component, whether this frame may cull its back faces ([`crate::closed`]).
    pub cull_component: Vec<bool>,
}

impl Geometry {
    /// Transforms and bins every triangle of `data` for `view` over `tiles`.
    pub fn run(&mut self, data: &SceneData, view: &View, planes: &ClipPlanes, tiles: &TileGrid) {
        self.transform(data, view, planes);
        let eye = view.rays.eye;
        self.cull_component.clear();
        self.cull_component.extend(data.components.iter().map(|c| {
            let outside = eye.cmplt(c.lo).any() || eye.cmpgt(c.hi).any();
            c.closed && outside && min_depth(c, view) > view.znear
        }));
        let n_chunks = data.triangles.len().div_ceil(TRIANGLES_PER_CHUNK);
        self.chunks.resize_with(n_chunks, Chunk::default);
        let n_tiles = tiles.count();
        let binner = Binner {
            data,
            view,
            planes,
            tiles,
            vertices: &self.vertices,
            cull_component: &self.cull_component,
        };
        // Eight triangles at a time where the CPU has AVX2 and the tiles are powers of two.
        let simd = (Level::detect() == Level::Avx2)
            .then(|| tiles.shifts())
            .flatten();
        self.chunks
            .par_iter_mut()
            .enumerate()
            .for_each(|(c, chunk)| {
                chunk.bins.resize_with(n_tiles, Vec::new);
                chunk.bins.iter_mut().for_each(Vec::clear);
                chunk.clipped.clear();
                let mut start = c * TRIANGLES_PER_CHUNK;
                let end = (start + TRIANGLES_PER_CHUNK).min(data.triangles.len());
                #[cfg(target_arch = "x86_64")]
                if let Some(shifts) = simd {
                    while start + 8 <= end {
                        let tris = data.triangles[start..start + 8].try_into().unwrap();
                        // SAFETY: `simd` is set only where AVX2 was detected.
                        let b = unsafe {
                            crate::geometry8::bins8(
                                tris,
                                binner.vertices,
                                tiles.grid_w,
                                tiles.grid_h,
                                shifts,
                            )
                        };
                        binner.push8(start as u32, &b, chunk);
                        start += 8;
                    }
                }
                let _ = simd;
                for t in start..end {
                    binner.bin_triangle(t as u32, chunk);
                }
            });
    }

    fn transform(&mut self, data: &SceneData, view: &View, planes: &ClipPlanes) {
        let m = view.clip_from_world;
        let simd = Level::detect() == Level::Avx2;
        self.vertices
            .resize(data.positions.len(), ScreenVertex::default());
        self.vertices
            .par_chunks_mut(VERTICES_PER_TASK)
            .zip(data.positions.par_chunks(VERTICES_PER_TASK))
            .for_each(|(out, pos)| {
                let mut done = 0;
                #[cfg(target_arch = "x86_64")]
                if simd {
                    for (o, p) in out.chunks_exact_mut(8).zip(pos.chunks_exact(8)) {
                        let (o, p) = (o.try_into().unwrap(), p.try_into().unwrap());
                        // SAFETY: AVX2 was detected.
                        unsafe { crate::geometry8::transform8::<false>(&m, planes, p, o) };
                    }
                    done = pos.len() / 8 * 8;
                }
                let _ = simd;
                for (o, p) in out[done..].iter_mut().zip(&pos[done..]) {
                    *o = screen_vertex::<false>(m * p.extend(1.0), planes);
                }
            });
    }
}

/// The geometry stage's screen vertex of clip-space point `c`: its outcodes against `planes`
/// and, where it has none, its snapped position `(x/w, y/w)` and depth key `1/w` (or with
/// `KEY_Z` `z · (1/w)`, an orthographic shadow map's). [`crate::geometry8::transform8`] computes
/// the same bits eight at a time.
#[inline]
pub(crate) fn screen_vertex<const KEY_Z: bool>(c: glam::Vec4, planes: &ClipPlanes) -> ScreenVertex {
    let inv_w = 1.0 / c.w;
    let outside = planes.outcode(c);
    if outside == 0 {
        let key = if KEY_Z { c.z * inv_w } else { inv_w };
        ScreenVertex::new(c.x * inv_w, c.y * inv_w, key)
    } else {
        ScreenVertex {
            outside,
            ..ScreenVertex::default()
        }
    }
}

/// The smallest view depth of a component's bounding box (at a corner: depth is linear).
fn min_depth(c: &Component, view: &View) -> f32 {
    (0..8)
        .map(|k| {
            let p = glam::Vec3::new(
                if k & 1 == 0 { c.lo.x } else { c.hi.x },
                if k & 2 == 0 { c.lo.y } else { c.hi.y },
                if k & 4 == 0 { c.lo.z } else { c.hi.z },
            );
            (p - view.rays.eye).dot(view.rays.forward)
        })
        .fold(f32::INFINITY, f32::min)
}

/// What binning reads: the scene, the view, the screen vertices and the per-component culling.
struct Binner<'a> {
    data: &'a SceneData,
    view: &'a View,
    planes: &'a ClipPlanes,
    tiles: &'a TileGrid,
    vertices: &'a [ScreenVertex],
    cull_component: &'a [bool],
}

impl Binner<'_> {
    /// Culls, clips and bins triangle `t` into `chunk`.
    #[inline]
    fn bin_triangle(&self, t: u32, chunk: &mut Chunk) {
        let [a, b, c] = self.data.triangles[t as usize];
        let v = [
            self.vertices[a as usize],
            self.vertices[b as usize],
            self.vertices[c as usize],
        ];
        // Only back faces that can never show are culled (a closed mesh seen from outside): a
        // one-sided back face is drawn, and the shader gives it emission and ambient only, as
        // MODEL.md and the tracer have it.
        let cull_back = self.cull_component[self.data.triangle_components[t as usize] as usize];
        let outside = v[0].outside | v[1].outside | v[2].outside;
        if outside == 0 {
            push(self.tiles, &v, t, cull_back, &mut chunk.bins);
            return;
        }
        if v[0].outside & v[1].outside & v[2].outside & OUT_NEAR != 0 {
            return;
        }
        let m = self.view.clip_from_world;
        let p = &self.data.positions;
        let clip = [a, b, c].map(|i| m * p[i as usize].extend(1.0));
        let Chunk { bins, clipped } = chunk;
        self.planes.clip(clip, &mut |piece| {
            let entry = CLIPPED | clipped.len() as u32;
            if push(self.tiles, &piece, entry, cull_back, bins) {
                clipped.push(ClippedTriangle {
                    vertices: piece,
                    triangle: t,
                });
            }
        });
    }

    /// Bins the eight triangles from `first` whose footprints are `b` ([`crate::geometry8`]):
    /// those with a vertex outside the scalar way ([`Self::bin_triangle`]), the others straight
    /// into their tiles, in the order [`push`] would.
    #[cfg(target_arch = "x86_64")]
    #[inline]
    fn push8(&self, first: u32, b: &crate::geometry8::Bins8, chunk: &mut Chunk) {
        // Consecutive triangles of a mesh mostly land in one tile: their entries are gathered
        // and appended to its bin at once (one length update instead of a chain of pushes, each
        // waiting for the last one's), flushed before any other bin is written so every bin
        // stays in triangle order.
        let mut run = Run {
            tile: 0,
            entries: [0; 8],
            len: 0,
        };
        // Which of the eight are dropped (no sample, or a culled back face), as bits: one
        // branch per triangle kept instead of two per triangle.
        let mut cull = 0u32;
        for k in 0..8 {
            let component = self.data.triangle_components[first as usize + k];
            cull |= (self.cull_component[component as usize] as u32) << k;
        }
        let (outside, front) = (b.outside as u32, b.front as u32);
        let keep = b.covers as u32 & !outside & !(cull & !front);
        let mut todo = keep | outside;
        while todo != 0 {
            let k = todo.trailing_zeros() as usize;
            todo &= todo - 1;
            let t = first + k as u32;
            if outside >> k & 1 != 0 {
                run.flush(&mut chunk.bins);
                self.bin_triangle(t, chunk);
                continue;
            }
            let (tx0, tx1, ty0, ty1) = (b.tx0[k], b.tx1[k], b.ty0[k], b.ty1[k]);
            if tx0 == tx1 && ty0 == ty1 {
                let tile = ty0 as usize * self.tiles.tiles_x as usize + tx0 as usize;
                if tile != run.tile {
                    run.flush(&mut chunk.bins);
                    run.tile = tile;
                }
                run.entries[run.len] = t;
                run.len += 1;
                continue;
            }
            run.flush(&mut chunk.bins);
            let tiles = [tx0, tx1, ty0, ty1].map(|v| v as u32);
            push_tiles(self.tiles, tiles, t, &mut chunk.bins);
        }
        run.flush(&mut chunk.bins);
    }
}

/// Entries for one tile's bin, not yet appended.
#[cfg(target_arch = "x86_64")]
struct Run {
    tile: usize,
    entries: [u32; 8],
    len: usize,
}

#[cfg(target_arch = "x86_64")]
impl Run {
    /// Appends the entries to their tile's bin and empties the run.
    #[inline(always)]
    fn flush(&mut self, bins: &mut [Vec<u32>]) {
        if self.len == 0 {
            return;
        }
        let bin = &mut bins[self.tile];
        bin.reserve(8);
        let len = bin.len();
        // SAFETY: eight more entries' room was reserved; all eight are written, and the length
        // grows only by the `self.len ≤ 8` that are the run's.
        unsafe {
            bin.as_mut_ptr()
                .add(len)
                .cast::<[u32; 8]>()
                .write_unaligned(self.entries);
            bin.set_len(len + self.len);
        }
        self.len = 0;
    }
}

/// Adds `entry` to the bins of the tiles the triangle's bounding box touches; false if it was
/// culled or covers no sample.
#[inline]
fn push(
    tiles: &TileGrid,
    v: &[ScreenVertex; 3],
    entry: u32,
    cull_back: bool,
    bins: &mut [Vec<u32>],
) -> bool {
    let Some(f) = footprint(v, tiles.grid_w, tiles.grid_h) else {
        return false;
    };
    if cull_back && !f.front {
        return false;
    }
    let (tx0, tx1) = (tiles.tile_x(f.i0), tiles.tile_x(f.i1));
    let (ty0, ty1) = (tiles.tile_y(f.j0), tiles.tile_y(f.j1));
    push_tiles(tiles, [tx0, tx1, ty0, ty1], entry, bins);
    true
}

/// Adds `entry` to the bins of tiles `[tx0, tx1, ty0, ty1]` (inclusive), row by row.
#[inline(always)]
fn push_tiles(tiles: &TileGrid, [tx0, tx1, ty0, ty1]: [u32; 4], entry: u32, bins: &mut [Vec<u32>]) {
    for ty in ty0..=ty1 {
        let row = (ty * tiles.tiles_x) as usize;
        for tx in tx0..=tx1 {
            bins[row + tx as usize].push(entry);
        }
    }
}
