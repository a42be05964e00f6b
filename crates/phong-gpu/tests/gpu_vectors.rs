//! The model's test vectors through the WGSL `shade_masked`, on whatever adapter exists (in CI,
//! Mesa's lavapipe): every one within the tolerance it states. Without an adapter the test says
//! it was skipped and why, unless `PHONG_REQUIRE_GPU=1` (CI), where it fails.

use phong_gpu::vectors::run_vectors;
use phong_gpu::{GpuContext, GpuError};
use phong_model::shade_vectors::shade_vectors;

fn context() -> Option<GpuContext> {
    match GpuContext::new() {
        Ok(c) => Some(c),
        Err(GpuError::NoAdapter(why))
            if std::env::var("PHONG_REQUIRE_GPU").as_deref() != Ok("1") =>
        {
            println!("skipped: no GPU adapter ({why}); set PHONG_REQUIRE_GPU=1 to fail instead");
            None
        }
        Err(e) => panic!("PHONG_REQUIRE_GPU=1 or a device error: {e}"),
    }
}

#[test]
fn vectors_pass_through_wgsl_shade() {
    let Some(ctx) = context() else { return };
    let vectors = shade_vectors();
    let got = run_vectors(&ctx, &vectors).expect("run the vectors kernel");
    for (v, c) in vectors.iter().zip(&got) {
        let err = (*c - v.expected).abs().max_element();
        assert!(
            err <= v.tolerance,
            "{} on {}: got {c}, expected {} ({}), error {err} > {}",
            v.name,
            ctx.describe(),
            v.expected,
            v.why,
            v.tolerance
        );
    }
}
