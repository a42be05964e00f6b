//! Scene consistency checks, done once in the constructors so that no query can index out of
//! bounds or meet a non-finite vertex: an inconsistent scene is a
//! [`RenderError::InvalidScene`], never a panic.

use crate::bvh::MAX_PRIMS;
use phong_model::{Mesh, Object, RenderError, Scene};

/// The deepest Whitted recursion the tracer accepts (`max_depth`); deeper paths would only
/// recurse on the stack while adding nothing visible.
pub const MAX_TRACE_DEPTH: u32 = 256;

fn invalid(msg: String) -> RenderError {
    RenderError::InvalidScene(msg)
}

fn finite3(v: phong_model::Vec3) -> bool {
    v.is_finite()
}

/// Checks everything the acceleration structure and the surface lookups index or divide by.
pub fn geometry(scene: &Scene) -> Result<(), RenderError> {
    let materials = scene.materials.len();
    let material = |what: &str, i: usize, m: u32| {
        if (m as usize) < materials {
            Ok(())
        } else {
            Err(invalid(format!(
                "{what} (object {i}) uses material {m}, but the scene has {materials}"
            )))
        }
    };
    let mut prims = 0usize;
    for (i, o) in scene.objects.iter().enumerate() {
        match o {
            Object::Sphere(s) => {
                material("a sphere", i, s.material)?;
                if !(finite3(s.center) && s.radius.is_finite() && s.radius > 0.0) {
                    return Err(invalid(format!(
                        "sphere (object {i}) needs a finite centre and a positive radius, has \
                         centre {} and radius {}",
                        s.center, s.radius
                    )));
                }
                prims += 1;
            }
            Object::Plane(p) => {
                material("a plane", i, p.material)?;
                let len = p.normal.length();
                if !(finite3(p.point) && len.is_finite() && len > 0.0) {
                    return Err(invalid(format!(
                        "plane (object {i}) needs a finite point and a non-zero normal, has \
                         point {} and normal {}",
                        p.point, p.normal
                    )));
                }
            }
            Object::Mesh(m) => {
                mesh(i, m, materials)?;
                prims += m.triangles.len();
            }
        }
    }
    if prims > MAX_PRIMS {
        return Err(RenderError::Unsupported {
            backend: "trace",
            what: format!("{prims} primitives (the BVH indexes at most {MAX_PRIMS})"),
        });
    }
    Ok(())
}

fn mesh(i: usize, m: &Mesh, materials: usize) -> Result<(), RenderError> {
    let name = if m.name.is_empty() {
        format!("mesh (object {i})")
    } else {
        format!("mesh {:?} (object {i})", m.name)
    };
    let n = m.positions.len();
    if !m.normals.is_empty() && m.normals.len() != n {
        return Err(invalid(format!(
            "{name} has {} normals for {n} positions",
            m.normals.len()
        )));
    }
    if !m.uvs.is_empty() && m.uvs.len() != n {
        return Err(invalid(format!(
            "{name} has {} texture coordinates for {n} positions",
            m.uvs.len()
        )));
    }
    if !m.tangents.is_empty() && m.tangents.len() != n {
        return Err(invalid(format!(
            "{name} has {} tangents for {n} positions",
            m.tangents.len()
        )));
    }
    if m.triangle_materials.len() != m.triangles.len() {
        return Err(invalid(format!(
            "{name} has {} triangle materials for {} triangles",
            m.triangle_materials.len(),
            m.triangles.len()
        )));
    }
    if let Some(k) = m.positions.iter().position(|p| !finite3(*p)) {
        return Err(invalid(format!("{name}: vertex {k} is not finite")));
    }
    if let Some(k) = m
        .triangles
        .iter()
        .position(|t| t.iter().any(|&v| v as usize >= n))
    {
        return Err(invalid(format!(
            "{name}: triangle {k} {:?} indexes past its {n} vertices",
            m.triangles[k]
        )));
    }
    if let Some(k) = m
        .triangle_materials
        .iter()
        .position(|&t| t as usize >= materials)
    {
        return Err(invalid(format!(
            "{name}: triangle {k} uses material {}, but the scene has {materials}",
            m.triangle_materials[k]
        )));
    }
    Ok(())
}

/// Checks the render settings and the camera the tracer reads.
pub fn settings(scene: &Scene) -> Result<(), RenderError> {
    let s = &scene.settings;
    if s.width == 0 || s.height == 0 {
        return Err(invalid(format!(
            "the image is {}×{}; both sides must be at least 1",
            s.width, s.height
        )));
    }
    if s.samples == 0 {
        return Err(invalid("samples must be at least 1".into()));
    }
    if s.max_depth == 0 {
        return Err(invalid(
            "max_depth must be at least 1 (1 shades the first hit alone)".into(),
        ));
    }
    if s.max_depth > MAX_TRACE_DEPTH {
        return Err(RenderError::Unsupported {
            backend: "trace",
            what: format!("max_depth {} (at most {MAX_TRACE_DEPTH})", s.max_depth),
        });
    }
    let c = &scene.camera;
    let (f, r, u) = c.basis();
    let fov_ok = c.fov > 0.0 && c.fov < std::f32::consts::PI;
    if !(f.is_finite() && r.is_finite() && u.is_finite() && c.eye.is_finite() && fov_ok) {
        return Err(invalid(format!(
            "the camera (eye {}, target {}, up {}, fov {} rad) has no valid view: eye and \
             target must differ, up must not be parallel to the view, fov must be in (0°, 180°)",
            c.eye, c.target, c.up, c.fov
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::{Material, Sphere, Vec3};
    use std::sync::Arc;

    fn scene_with(objects: Vec<Object>) -> Scene {
        Scene {
            materials: vec![Material::default()],
            objects,
            ..Scene::default()
        }
    }

    /// A triangle indexing a vertex that does not exist is reported, not a panic later.
    #[test]
    fn out_of_range_vertex_is_invalid() {
        let m = Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            triangles: vec![[0, 1, 3]],
            triangle_materials: vec![0],
            ..Mesh::default()
        };
        let e = geometry(&scene_with(vec![Object::Mesh(Arc::new(m))])).unwrap_err();
        assert!(e.to_string().contains("indexes past"), "{e}");
    }

    /// A sphere with a material index past the list is reported.
    #[test]
    fn missing_material_is_invalid() {
        let s = Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
            material: 5,
            two_sided: true,
        };
        let e = geometry(&scene_with(vec![Object::Sphere(s)])).unwrap_err();
        assert!(e.to_string().contains("material 5"), "{e}");
    }

    /// A camera looking at its own eye has no view direction.
    #[test]
    fn degenerate_camera_is_invalid() {
        let mut scene = scene_with(vec![]);
        scene.camera.target = scene.camera.eye;
        assert!(settings(&scene).is_err());
        assert!(settings(&scene_with(vec![])).is_ok());
    }
}
