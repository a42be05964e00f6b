//! Orbit, pan and zoom: how mouse drags and the wheel move `scene.camera` (eye, target, up).
//!
//! Orbiting turns the eye around the target on a sphere (yaw about the camera's `up`, pitch
//! about its right vector), so the distance to the target never changes; panning moves eye and
//! target together in the image plane, so the view direction never changes; zooming scales the
//! eye's distance to the target.

use phong_model::{Camera, Vec3};

/// Radians of orbit per pixel dragged.
pub const ORBIT_RADIANS_PER_PIXEL: f32 = 0.01;
/// The closest the view direction may come to `up` (radians), so the basis stays defined.
const POLE_MARGIN: f32 = 0.02;
/// The nearest the eye may come to the target.
const MIN_DISTANCE: f32 = 1e-3;
/// The zoom factor per scroll point (pixel) of the wheel: 1.1 per 100 points.
const ZOOM_PER_POINT: f32 = 0.001;

/// Turns the eye around the target by `yaw` radians about `up` and `pitch` radians about the
/// camera's right vector (positive pitch moves the eye up), keeping its distance.
pub fn orbit(camera: &mut Camera, yaw: f32, pitch: f32) {
    let up = camera.up.normalize_or_zero();
    if up == Vec3::ZERO {
        return;
    }
    let offset = camera.eye - camera.target;
    let distance = offset.length();
    if distance < MIN_DISTANCE {
        return;
    }
    let yawed = rotate(offset, up, -yaw);
    // The angle between `up` and the offset, kept away from both poles.
    let polar = (yawed.dot(up) / distance).clamp(-1.0, 1.0).acos();
    let new_polar = (polar - pitch).clamp(POLE_MARGIN, std::f32::consts::PI - POLE_MARGIN);
    let right = up.cross(yawed).normalize_or_zero();
    let turned = if right == Vec3::ZERO {
        yawed
    } else {
        rotate(yawed, right, new_polar - polar)
    };
    camera.eye = camera.target + turned.normalize() * distance;
}

/// Moves eye and target together by `dx`, `dy` pixels of a view `height` pixels high, so the
/// point at the target's depth follows the mouse.
pub fn pan(camera: &mut Camera, dx: f32, dy: f32, height: f32) {
    if height <= 0.0 || camera.eye == camera.target {
        return;
    }
    let (_, right, up) = camera.basis();
    let distance = (camera.eye - camera.target).length();
    // The image plane at the target spans 2·d·tan(fov/2) vertically over `height` pixels.
    let units_per_pixel = 2.0 * distance * (camera.fov * 0.5).tan() / height;
    let shift = (-dx * right + dy * up) * units_per_pixel;
    camera.eye += shift;
    camera.target += shift;
}

/// Moves the eye towards the target (scroll up, `points > 0`) or away from it.
pub fn zoom(camera: &mut Camera, points: f32) {
    scale_distance(camera, (-points * ZOOM_PER_POINT).exp());
}

/// Multiplies the eye's distance to the target by `factor` (> 0).
pub fn scale_distance(camera: &mut Camera, factor: f32) {
    let offset = camera.eye - camera.target;
    let distance = offset.length();
    if distance < MIN_DISTANCE || factor <= 0.0 || !factor.is_finite() {
        return;
    }
    let new_distance = (distance * factor).max(MIN_DISTANCE);
    camera.eye = camera.target + offset / distance * new_distance;
}

/// `v` rotated by `angle` radians about the unit `axis` (Rodrigues' formula).
fn rotate(v: Vec3, axis: Vec3, angle: f32) -> Vec3 {
    let (s, c) = angle.sin_cos();
    v * c + axis.cross(v) * s + axis * axis.dot(v) * (1.0 - c)
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f32 = 1e-4;

    fn camera() -> Camera {
        Camera {
            eye: Vec3::new(1.0, 2.0, 5.0),
            target: Vec3::new(0.5, 0.5, 0.0),
            ..Camera::default()
        }
    }

    #[test]
    fn orbit_keeps_the_distance_to_the_target() {
        let mut c = camera();
        let before = (c.eye - c.target).length();
        orbit(&mut c, 0.7, -0.3);
        assert!(((c.eye - c.target).length() - before).abs() < EPS);
        assert_eq!(c.target, camera().target);
    }

    /// A quarter turn of yaw about +y takes an eye on the +z side to the −x or +x side at the
    /// same height: with the eye at (0,0,5) and target 0, yaw π/2 gives x = ±5, z = 0.
    #[test]
    fn a_quarter_yaw_moves_the_eye_a_quarter_round() {
        let mut c = Camera {
            eye: Vec3::new(0.0, 0.0, 5.0),
            ..Camera::default()
        };
        orbit(&mut c, std::f32::consts::FRAC_PI_2, 0.0);
        assert!((c.eye.x.abs() - 5.0).abs() < EPS, "{}", c.eye);
        assert!(c.eye.y.abs() < EPS && c.eye.z.abs() < EPS, "{}", c.eye);
    }

    #[test]
    fn pitch_stops_short_of_the_pole() {
        let mut c = camera();
        orbit(&mut c, 0.0, 10.0);
        let dir = (c.eye - c.target).normalize();
        // Clamped at POLE_MARGIN from +y: cos(0.02) ≈ 0.9998 < 1.
        assert!((dir.dot(Vec3::Y) - POLE_MARGIN.cos()).abs() < EPS, "{dir}");
    }

    #[test]
    fn pan_keeps_the_view_direction() {
        let mut c = camera();
        let before = c.target - c.eye;
        pan(&mut c, 30.0, -12.0, 600.0);
        assert!(((c.target - c.eye) - before).length() < EPS);
        assert!((c.target - camera().target).length() > 0.01);
    }

    /// Dragging a full view height moves the target by the view's height at the target,
    /// 2·d·tan(fov/2), along the camera's up vector.
    #[test]
    fn pan_by_the_view_height_moves_one_view_height() {
        let mut c = camera();
        let d = (c.eye - c.target).length();
        let (_, _, up) = c.basis();
        pan(&mut c, 0.0, 600.0, 600.0);
        let moved = c.target - camera().target;
        let want = up * 2.0 * d * (c.fov * 0.5).tan();
        assert!((moved - want).length() < EPS, "{moved} vs {want}");
    }

    #[test]
    fn zoom_scales_the_distance() {
        let mut c = camera();
        let before = (c.eye - c.target).length();
        scale_distance(&mut c, 0.5);
        assert!(((c.eye - c.target).length() - 0.5 * before).abs() < EPS);
        // Scrolling up (positive) moves closer.
        let mut z = camera();
        zoom(&mut z, 100.0);
        assert!((z.eye - z.target).length() < before);
    }
}
