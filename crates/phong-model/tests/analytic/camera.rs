//! The pinhole camera of `MODEL.md`: `f = normalize(target − eye)`, `s = normalize(f × up)`,
//! `u = s × f`, and the ray through image point (x, y) along
//! `normalize(f + (2x/W − 1)·t·A·s + (1 − 2y/H)·t·u)` with `t = tan(fov/2)`, `A = W/H`.

use crate::common::{assert_close, assert_vec_close, TOL};
use phong_model::{Camera, Vec3};

/// A camera at the origin looking down −z with up +y: f = −z, s = f × up = +x, u = s × f = +y.
fn down_minus_z(fov_degrees: f32) -> Camera {
    Camera {
        eye: Vec3::ZERO,
        target: Vec3::new(0.0, 0.0, -1.0),
        up: Vec3::Y,
        fov: fov_degrees.to_radians(),
    }
}

/// The centre pixel of an odd-sized image is f: in a 5×3 image pixel (2, 1) has its centre at
/// (2.5, 1.5), so 2x/W − 1 = 0 and 1 − 2y/H = 0. For the default camera f = (0, −1, −5)/√26.
#[test]
fn centre_ray_of_odd_image_is_forward() {
    let rays = Camera::default().rays(5, 3);
    let d = rays.direction(2.5, 1.5);
    assert_vec_close(d, Vec3::new(0.0, -1.0, -5.0).normalize(), TOL);
}

/// The top-left pixel (0, 0) of a 4×2 image with a 90° field (t = 1, A = 2): at its centre
/// (0.5, 0.5), (2·0.5/4 − 1)·t·A = −1.5 and (1 − 2·0.5/2)·t = 0.5, so the ray is
/// normalize(−z − 1.5x + 0.5y) = (−1.5, 0.5, −1)/√3.5: left and up, as the top-left must be.
#[test]
fn corner_ray_by_hand() {
    let rays = down_minus_z(90.0).rays(4, 2);
    let d = rays.direction(0.5, 0.5);
    assert_vec_close(d, Vec3::new(-1.5, 0.5, -1.0) / 3.5f32.sqrt(), TOL);
}

/// `fov` is vertical whatever the aspect: the ray through the middle of the top edge,
/// (W/2, 0), is f + t·u, at fov/2 = 30° from f, for a square and a 4:1 image alike.
#[test]
fn vertical_field_is_fov_for_any_width() {
    let camera = down_minus_z(60.0);
    for (w, h) in [(100, 100), (400, 100)] {
        let d = camera.rays(w, h).direction(w as f32 / 2.0, 0.0);
        assert_close(
            d.dot(Vec3::new(0.0, 0.0, -1.0)),
            30f32.to_radians().cos(),
            TOL,
        );
    }
}

/// The aspect widens the horizontal field: in a 200×100 image (A = 2) the ray through the
/// middle of the right edge, (W, H/2), is f + t·A·s, so its tangent from f is
/// tan 30° · 2 = 2/√3.
#[test]
fn aspect_scales_the_horizontal_field() {
    let d = down_minus_z(60.0).rays(200, 100).direction(200.0, 50.0);
    assert_close(d.x / -d.z, 2.0 / 3f32.sqrt(), TOL);
}

/// `up` only picks the roll: up = (0, 1, 1) with f = −z gives s = normalize(f × up) = +x and
/// u = s × f = +y, the part of up orthogonal to f.
#[test]
fn up_is_orthogonalised_against_forward() {
    let camera = Camera {
        up: Vec3::new(0.0, 1.0, 1.0),
        ..down_minus_z(60.0)
    };
    let (f, s, u) = camera.basis();
    assert_eq!((f, s, u), (Vec3::new(0.0, 0.0, -1.0), Vec3::X, Vec3::Y));
}
