//! MTL `bump`/`norm` maps and their `-bm` multiplier (`docs/scene-format.md`, "OBJ and MTL"):
//! a grey bump image is a height map whose slope `-bm` scales, a colour one a normal map whose
//! x and y `-bm` scales; options the MTL specification lacks are warnings naming the line.
//! Every file is written by the test into a temporary folder.

use glam::Vec3;
use image::{GrayImage, Luma, Rgb, RgbImage};
use phong_model::Material;
use phong_scene::{load, LoadOptions, Loaded};
use std::fs;

/// One triangle with texture coordinates and a normal, using material `m` of `m.mtl`.
const OBJ: &str = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n\
                   usemtl m\nf 1/1/1 2/2/1 3/3/1\n";
/// The grey levels of the ramp height map, left to right: 0, 64, 128, 192 (of 255).
const RAMP: [u8; 4] = [0, 64, 128, 192];

/// Writes the OBJ, `mtl` as `m.mtl`, a 4×1 grey ramp `ramp.png` and a 1×1 colour normal map
/// `n.png` (texel (191, 128, 255)) into a fresh folder, and loads the OBJ.
fn load_with(mtl: &str) -> Loaded {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let d = dir.path();
    fs::write(d.join("t.obj"), OBJ).expect("writable");
    fs::write(d.join("m.mtl"), mtl).expect("writable");
    let ramp = GrayImage::from_fn(4, 1, |x, _| Luma([RAMP[x as usize]]));
    ramp.save(d.join("ramp.png")).expect("the ramp is written");
    let normal = RgbImage::from_pixel(1, 1, Rgb([191, 128, 255]));
    normal
        .save(d.join("n.png"))
        .expect("the normal map is written");
    load(&d.join("t.obj"), &LoadOptions::default()).expect("the OBJ loads")
}

/// The material named `m`.
fn material(l: &Loaded) -> &Material {
    l.scene
        .materials
        .iter()
        .find(|m| m.name == "m")
        .expect("material m is loaded")
}

/// The ramp's central difference at texel 1 is ∂h/∂x = (128/255 − 0)/2 = 64/255 (the 1-row
/// image has ∂h/∂y = 0), so `bump -bm k` gives the normal normalize(−k·64/255, 0, 1): its
/// slope x/z is −k·64/255, three times as steep at k = 3 as at k = 1 (no `-bm`).
#[test]
fn bump_multiplier_scales_a_height_maps_slope() {
    for (statement, k) in [("bump ramp.png", 1.0), ("bump -bm 3 ramp.png", 3.0)] {
        let l = load_with(&format!("newmtl m\n{statement}\n"));
        let map = material(&l).normal_map.as_ref().expect("a normal map");
        let n = map.texture.texels[1] * 2.0 - Vec3::ONE;
        let want = -k * 64.0 / 255.0;
        assert!((n.x / n.z - want).abs() < 1e-5, "{statement}: {n}");
        assert!(n.y.abs() < 1e-6, "{statement}: {n}");
    }
}

/// `norm -bm 0.5 n.png`: a colour map keeps its texel and gets 0.5 as its xy scale.
#[test]
fn norm_multiplier_is_the_xy_scale() {
    let l = load_with("newmtl m\nnorm -bm 0.5 n.png\n");
    let map = material(&l).normal_map.as_ref().expect("a normal map");
    assert_eq!(map.scale, 0.5);
    assert_eq!(
        map.texture.texels[0],
        Vec3::new(191.0, 128.0, 255.0) / 255.0
    );
}

/// `map_Kd -foo 1 ramp.png` on line 2 of m.mtl: a warning at `m.mtl:2` names the option, and
/// the map still loads.
#[test]
fn an_unknown_option_is_a_warning_naming_the_line() {
    let l = load_with("newmtl m\nmap_Kd -foo 1 ramp.png\n");
    let w = l
        .warnings
        .iter()
        .map(|w| w.to_string())
        .find(|w| w.contains("unknown texture option `-foo`"))
        .expect("a warning names the option");
    assert!(w.contains("m.mtl:2"), "{w}");
    assert!(material(&l).diffuse_map.is_some());
}
