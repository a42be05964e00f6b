//! The shared test vectors through the Rust side of the model (the GPU back end's tests run
//! the same vectors through the WGSL twin): every one within its stated tolerance.

use phong_model::shade_masked;
use phong_model::shade_vectors::shade_vectors;

#[test]
fn vectors_pass_through_rust_shade() {
    let vectors = shade_vectors();
    assert!(vectors.len() >= 15, "the vector set lost entries");
    for v in &vectors {
        let got = shade_masked(
            &v.point,
            &v.material,
            &v.lights,
            v.model,
            &v.mask,
            &mut |_, _| true,
        );
        let err = (got - v.expected).abs().max_element();
        assert!(
            err <= v.tolerance,
            "{}: got {got}, expected {} ({}), error {err} > {}",
            v.name,
            v.expected,
            v.why,
            v.tolerance
        );
    }
}
