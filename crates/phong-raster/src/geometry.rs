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
        self.run_with(
            data,
            view,
            planes,
            tiles,
            Level::detect() == Level::Avx2,
            true,
        );
    }

    /// [`Self::run`], binning eight triangles at a time where `avx2` (which the CPU must then
    /// have) and the tiles are powers of two, else one by one; `one_tile` allows the eight's
    /// shortcut where they all lie in one tile (the tests compare with it off).
    fn run_with(
        &mut self,
        data: &SceneData,
        view: &View,
        planes: &ClipPlanes,
        tiles: &TileGrid,
        avx2: bool,
        one_tile: bool,
    ) {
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
            one_tile,
        };
        // Eight triangles at a time where the CPU has AVX2 and the tiles are powers of two.
        let simd = avx2.then(|| tiles.shifts()).flatten();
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
    /// Whether [`Self::push8`] may append eight triangles of one tile at once.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    one_tile: bool,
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
        if self.one_tile && outside == 0 && keep != 0 && keep & !(b.alone as u32) == 0 {
            // Every kept triangle lies in one tile (most of a dense mesh's groups of eight):
            // their entries go to its bin at once, packed by a table, without a branch a
            // triangle.
            let k0 = keep.trailing_zeros() as usize;
            let tile = b.ty0[k0] as usize * self.tiles.tiles_x as usize + b.tx0[k0] as usize;
            let packed = PACKED[keep as usize].map(|k| first + k as u32);
            append8(&mut chunk.bins[tile], packed, keep.count_ones() as usize);
            return;
        }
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

/// For each mask of eight lanes, its set lanes in order, then zeros.
#[cfg(target_arch = "x86_64")]
static PACKED: [[u8; 8]; 256] = {
    let mut t = [[0u8; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut k, mut n) = (0, 0);
        while k < 8 {
            if m >> k & 1 != 0 {
                t[m][n] = k as u8;
                n += 1;
            }
            k += 1;
        }
        m += 1;
    }
    t
};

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
        append8(&mut bins[self.tile], self.entries, self.len);
        self.len = 0;
    }
}

/// Appends the first `n ≤ 8` of `entries` to `bin` with one 32-byte store.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn append8(bin: &mut Vec<u32>, entries: [u32; 8], n: usize) {
    debug_assert!(n <= 8);
    bin.reserve(8);
    let len = bin.len();
    // SAFETY: eight more entries' room was reserved; all eight are written, and the length
    // grows only by the `n ≤ 8` that are meant.
    unsafe {
        bin.as_mut_ptr()
            .add(len)
            .cast::<[u32; 8]>()
            .write_unaligned(entries);
        bin.set_len(len + n.min(8));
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

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::aa::SampleGrid;
    use glam::Vec3;
    use phong_model::{Camera, Material, Mesh, Object, Scene};
    use std::sync::Arc;

    /// A fine hilly grid (a triangle a sample or two across, as on the bench's dense mesh), and
    /// large triangles through the near plane, which are clipped.
    fn hills_and_ground() -> Scene {
        let mut s = Scene {
            camera: Camera {
                eye: Vec3::new(0.0, 1.5, 4.0),
                target: Vec3::new(0.0, 0.0, -2.0),
                up: Vec3::Y,
                fov: 60f32.to_radians(),
            },
            ..Scene::default()
        };
        (s.settings.width, s.settings.height) = (640, 360);
        s.materials.push(Material::default());
        let m = crate::test_mesh::hills(300, [-6.0, -8.0], 12.0, |x, z| {
            0.3 * (1.3 * x).sin() * (0.9 * z).cos()
        });
        s.objects.push(Object::Mesh(Arc::new(m)));
        // And large triangles through the near plane, a little below the hills.
        let mut ground = Mesh {
            name: "ground".into(),
            positions: vec![
                Vec3::new(-60.0, -0.5, -60.0),
                Vec3::new(60.0, -0.5, -60.0),
                Vec3::new(0.0, -0.5, 60.0),
                Vec3::new(-3.0, 3.0, 3.9),
                Vec3::new(3.0, 3.0, 4.1),
            ],
            triangles: vec![[0, 2, 1], [3, 4, 1], [3, 0, 4]],
            ..Mesh::default()
        };
        ground.triangle_materials = vec![0; ground.triangles.len()];
        s.objects.push(Object::Mesh(Arc::new(ground)));
        s
    }

    /// Binning eight triangles at a time with the shortcut for eight in one tile fills every
    /// tile's bin with the entries, in the order, and the clipped pieces that it gives without
    /// the shortcut; and without it, every entry is one that binning one by one makes (it
    /// drops more: triangles proven to cover no sample).
    #[test]
    fn simd_binning_matches_one_by_one() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let scene = Arc::new(hills_and_ground());
        let data = SceneData::new(scene.clone()).unwrap();
        let grid = SampleGrid::new(1);
        let view = View::new(&scene, grid, data.bounds);
        let tiles = TileGrid::new(view.grid_w, view.grid_h, grid);
        let planes = ClipPlanes::new(view.znear, view.grid_w, view.grid_h);
        let run = |avx2, one_tile| {
            let mut g = Geometry::default();
            g.run_with(&data, &view, &planes, &tiles, avx2, one_tile);
            g
        };
        let (fast, lanes, scalar) = (run(true, true), run(true, false), run(false, false));
        assert_eq!(fast.chunks.len(), lanes.chunks.len());
        let (mut entries, mut clipped) = (0, 0);
        for (c, ((a, b), s)) in fast
            .chunks
            .iter()
            .zip(&lanes.chunks)
            .zip(&scalar.chunks)
            .enumerate()
        {
            assert_eq!(a.bins, b.bins, "chunk {c}");
            assert_eq!(a.clipped, b.clipped, "chunk {c}");
            entries += a.bins.iter().map(Vec::len).sum::<usize>();
            clipped += a.clipped.len();
            for (t, (lanes_bin, scalar_bin)) in b.bins.iter().zip(&s.bins).enumerate() {
                let mut rest = scalar_bin.iter();
                for e in lanes_bin.iter().filter(|&&e| e & CLIPPED == 0) {
                    assert!(rest.any(|x| x == e), "chunk {c}, tile {t}: entry {e}");
                }
            }
        }
        // Enough of both kinds that the comparison means something.
        assert!(entries > 50_000, "{entries} entries");
        assert!(clipped >= 3, "{clipped} clipped pieces");
    }
}
