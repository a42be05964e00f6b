use phong_model::*;
use phong_raster::shade8::{shade_points, Points8};
fn main() {
    let mut pts = Points8::default();
    for l in 0..8 {
        pts.position[0][l] = l as f32 * 0.1; pts.position[1][l] = 0.0; pts.position[2][l] = 0.3;
        pts.normal[1][l] = 1.0; pts.view[1][l] = 0.6; pts.view[2][l] = 0.8;
        for c in 0..3 { pts.ambient[c][l] = 0.5; pts.diffuse[c][l] = 0.5; pts.specular[c][l] = 0.3; }
        pts.shininess[l] = 32.0; pts.two_sided[l] = true;
    }
    let mut p = PointLight::new(Vec3::new(1.0, 3.0, 2.0));
    p.attenuation.coefficients = [1.0, 0.0, 0.03];
    for k in [1usize, 8, 32] {
        let lights: Vec<Light> = (0..k).map(|i| { let mut q = p.clone(); q.position.x += i as f32 * 0.1; Light::Point(q) }).collect();
        let n = 200_000;
        let t = std::time::Instant::now();
        let mut acc = 0.0;
        for i in 0..n { pts.position[0][0] = i as f32 * 1e-6; let c = shade_points(&pts, &lights, SpecularModel::Phong); acc += c[0][0]; }
        let ns = t.elapsed().as_secs_f64() * 1e9 / n as f64;
        println!("k={k}: {ns:.1} ns per group of 8 ({:.1} ns per light-group) {acc}", ns / k as f64);
    }
}
