//! After the first frame at a size, a frame allocates nothing: `render_into` reuses every
//! buffer. A counting global allocator watches the second and third frames. (One test in this
//! binary, so no other test allocates at the same time.)

mod common;

use phong_model::{Image, NoProgress, Renderer, ShadingMode};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract is passed on unchanged.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Frames two and three of a scene with every feature (shadows, AA, Gouraud) allocate nothing.
#[test]
fn later_frames_do_not_allocate() {
    let mut s = common::with_mesh_shading(common::spheres_scene(160, 120), ShadingMode::Gouraud);
    s.settings.shadows = Some(true);
    s.settings.samples = 4;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    pool.install(|| {
        let mut r = phong_raster::Rasterizer::new(Arc::new(s)).unwrap();
        let mut img = Image::default();
        let start = ALLOCATIONS.load(Ordering::SeqCst);
        r.render_into(&mut img, &NoProgress).unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        // The counter works: the first frame sizes its buffers (and builds the shadow maps).
        assert!(before > start);
        r.render_into(&mut img, &NoProgress).unwrap();
        r.render_into(&mut img, &NoProgress).unwrap();
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(
            after - before,
            0,
            "frames 2 and 3 allocated {} times",
            after - before
        );
    });
}
