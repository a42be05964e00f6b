//! A grid mesh for the unit tests (the integration tests' `common` is not reachable from a
//! unit test).

use glam::Vec3;
use phong_model::Mesh;

/// A mesh named "hills": `n × n` quads over `[x0, x0 + size] × [z0, z0 + size]` at heights
/// `y(x, z)`, two triangles a quad, all of material 0, no normals.
pub fn hills(n: u32, [x0, z0]: [f32; 2], size: f32, y: impl Fn(f32, f32) -> f32) -> Mesh {
    let mut m = Mesh {
        name: "hills".into(),
        ..Mesh::default()
    };
    for j in 0..=n {
        for i in 0..=n {
            let (x, z) = (
                i as f32 / n as f32 * size + x0,
                j as f32 / n as f32 * size + z0,
            );
            m.positions.push(Vec3::new(x, y(x, z), z));
        }
    }
    let row = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            m.triangles.push([a, a + row, a + 1]);
            m.triangles.push([a + 1, a + row, a + row + 1]);
        }
    }
    m.triangle_materials = vec![0; m.triangles.len()];
    m
}
