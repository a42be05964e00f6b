//! Analytic tests of the Phong model of `MODEL.md`: each test sets up one configuration, derives
//! the exact expected value by hand in a comment, and checks `phong-model` against it. One claim
//! per test; the files under `analytic/` group them by the part of the model they pin down.

mod common;

/// The analytic cases, one file per part of the model (kept as submodules of this one test
/// crate so they compile once and share `common`).
mod analytic {
    mod attenuation;
    mod camera;
    mod defaults;
    mod limits;
    mod output;
    mod sides;
    mod specular;
    mod spot;
    mod terms;
}
