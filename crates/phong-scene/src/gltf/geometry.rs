//! glTF mesh primitives into triangles in world space.
//!
//! Every primitive of every mesh instance becomes a [`Part`]: `TRIANGLES`, `TRIANGLE_STRIP`
//! and `TRIANGLE_FAN` are turned into triangles (strips alternate the winding back, as the
//! specification orders them); points and lines are skipped with a warning. Indices are checked
//! against the vertex count (`mesh 0 primitive 1: index 4021 out of range (24 vertices)`),
//! positions and texture coordinates must be finite. Normals that are not finite or zero are
//! dropped (with a warning) and the primitive is shaded flat: a primitive without normals gets
//! the face normal on its own three vertices per triangle, as glTF asks of a loader.
//!
//! The node's transform `M` moves positions (`M·p`), normals (the inverse transpose, then
//! normalized) and tangents (`M·t`, normalized; the handedness `w` flips where `det M < 0`); a
//! mirroring transform also reverses the winding so counter-clockwise stays the front. A
//! transform with a zero scale hides its meshes (a common trick): they are left out.

use super::accessor::{read_exact, read_indices, BufferData};
use super::material::UvPlan;
use super::tangents;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use gltf::mesh::{Mode, Semantic};

/// The smallest |det M| of a node transform that still shows its meshes.
const MIN_DETERMINANT: f32 = 1e-30;

/// One primitive of one mesh instance, in world space.
#[derive(Debug, Default)]
pub(crate) struct Part {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub uvs: Option<Vec<Vec2>>,
    pub tangents: Option<Vec<Vec4>>,
    pub triangles: Vec<[u32; 3]>,
    /// The glTF material index, `None` for the default material.
    pub material: Option<usize>,
}

/// The triangles a primitive will make, from its accessor counts alone (for the limit check
/// before anything is read).
pub(crate) fn triangle_count(primitive: &gltf::Primitive<'_>) -> u64 {
    let n = match primitive.indices() {
        Some(a) => a.count(),
        None => primitive.get(&Semantic::Positions).map_or(0, |a| a.count()),
    } as u64;
    match primitive.mode() {
        Mode::Triangles => n / 3,
        Mode::TriangleStrip | Mode::TriangleFan => n.saturating_sub(2),
        _ => 0,
    }
}

/// The triangles of `n` indices in `mode` (`None` for points and lines).
fn assemble(mode: Mode, idx: &[u32]) -> Option<Vec<[u32; 3]>> {
    let n = idx.len();
    Some(match mode {
        Mode::Triangles => idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
        Mode::TriangleStrip => (0..n.saturating_sub(2))
            .map(|i| {
                if i % 2 == 0 {
                    [idx[i], idx[i + 1], idx[i + 2]]
                } else {
                    [idx[i + 1], idx[i], idx[i + 2]]
                }
            })
            .collect(),
        Mode::TriangleFan => (1..n.saturating_sub(1))
            .map(|i| [idx[i], idx[i + 1], idx[0]])
            .collect(),
        _ => return None,
    })
}

/// Reads one primitive in object space. `Ok(None)` where it draws nothing phong can show.
pub(crate) fn primitive(
    where_: &str,
    primitive: &gltf::Primitive<'_>,
    plan: &UvPlan,
    buffers: &BufferData,
    max_elements: usize,
    warnings: &mut Vec<String>,
) -> Result<Option<Part>, String> {
    let at = |e: String| format!("{where_}: {e}");
    let Some(pos) = primitive.get(&Semantic::Positions) else {
        warnings.push(format!("{where_} has no POSITION; it is skipped"));
        return Ok(None);
    };
    let raw = read_exact(&pos, buffers, 3, max_elements).map_err(at)?;
    let positions: Vec<Vec3> = raw.chunks_exact(3).map(Vec3::from_slice).collect();
    if let Some(k) = positions.iter().position(|p| !p.is_finite()) {
        return Err(format!("{where_}: POSITION {k} is not finite"));
    }
    let n = positions.len();
    let idx: Vec<u32> = match primitive.indices() {
        Some(a) => read_indices(&a, buffers, max_elements).map_err(at)?,
        None => (0..n as u32).collect(),
    };
    if let Some(bad) = idx.iter().find(|&&i| i as usize >= n) {
        return Err(format!("{where_}: index {bad} out of range ({n} vertices)"));
    }
    let Some(triangles) = assemble(primitive.mode(), &idx) else {
        warnings.push(format!(
            "{where_} draws {:?}; phong draws triangles only, it is skipped",
            primitive.mode()
        ));
        return Ok(None);
    };
    let attribute = |semantic: Semantic, k: usize| -> Result<Option<Vec<f32>>, String> {
        let Some(a) = primitive.get(&semantic) else {
            return Ok(None);
        };
        if a.count() != n {
            return Err(format!(
                "{where_}: {semantic:?} has {} elements for {n} positions",
                a.count()
            ));
        }
        read_exact(&a, buffers, k, max_elements)
            .map(Some)
            .map_err(at)
    };
    let mut normals: Vec<Vec3> = attribute(Semantic::Normals, 3)?
        .map(|v| v.chunks_exact(3).map(Vec3::from_slice).collect())
        .unwrap_or_default();
    if normals
        .iter()
        .any(|v| !v.is_finite() || v.length_squared() == 0.0)
    {
        warnings.push(format!(
            "{where_} has zero or non-finite normals; it is shaded flat"
        ));
        normals.clear();
    }
    for v in &mut normals {
        *v = v.normalize();
    }
    let uvs: Option<Vec<Vec2>> = attribute(Semantic::TexCoords(plan.set), 2)?.map(|v| {
        v.chunks_exact(2)
            .map(|c| plan.apply(Vec2::new(c[0], c[1])))
            .collect()
    });
    if let Some(k) = uvs
        .as_ref()
        .and_then(|u| u.iter().position(|t| !t.is_finite()))
    {
        return Err(format!("{where_}: TEXCOORD_{} {k} is not finite", plan.set));
    }
    let mut tangents: Option<Vec<Vec4>> = attribute(Semantic::Tangents, 4)?
        .map(|v| v.chunks_exact(4).map(Vec4::from_slice).collect());
    if tangents.as_ref().is_some_and(|t| {
        t.iter()
            .any(|v| !v.is_finite() || v.truncate().length_squared() == 0.0)
    }) {
        warnings.push(format!(
            "{where_} has zero or non-finite tangents; they are generated instead"
        ));
        tangents = None;
    }
    let mut part = Part {
        positions,
        normals,
        uvs,
        tangents,
        triangles,
        material: primitive.material().index(),
    };
    if part.normals.is_empty() {
        flatten(&mut part);
    }
    if plan.normal_map && part.tangents.is_none() {
        if part.uvs.is_some() {
            tangents::generate(&mut part);
        } else {
            warnings.push(format!(
                "{where_}: its material has a normal map but the primitive has no \
                 TEXCOORD_{}; the map is not applied",
                plan.set
            ));
        }
    }
    Ok(Some(part))
}

/// Gives every triangle its own three vertices with the face normal (tangents are dropped:
/// they are regenerated for the new vertices where a normal map needs them).
fn flatten(part: &mut Part) {
    let count = part.triangles.len() * 3;
    let mut positions = Vec::with_capacity(count);
    let mut normals = Vec::with_capacity(count);
    let mut uvs = part.uvs.as_ref().map(|_| Vec::with_capacity(count));
    for (k, t) in part.triangles.iter_mut().enumerate() {
        let [a, b, c] = t.map(|i| part.positions[i as usize]);
        // A degenerate triangle covers no pixel; any unit normal will do.
        let n = (b - a).cross(c - a).try_normalize().unwrap_or(Vec3::Y);
        for &i in t.iter() {
            positions.push(part.positions[i as usize]);
            normals.push(n);
            if let (Some(out), Some(src)) = (uvs.as_mut(), part.uvs.as_ref()) {
                out.push(src[i as usize]);
            }
        }
        let first = 3 * k as u32;
        *t = [first, first + 1, first + 2];
    }
    part.positions = positions;
    part.normals = normals;
    part.uvs = uvs;
    part.tangents = None;
}

/// Moves a part into world space by `m` (see the module documentation); `false` where `m`
/// is singular and the part is to be left out.
pub(crate) fn transform(part: &mut Part, m: &Mat4) -> bool {
    let linear = Mat3::from_mat4(*m);
    let det = linear.determinant();
    // NaN fails the comparison too.
    if det.is_nan() || det.abs() <= MIN_DETERMINANT {
        return false;
    }
    for p in &mut part.positions {
        *p = m.transform_point3(*p);
    }
    let normal_matrix = linear.inverse().transpose();
    for n in &mut part.normals {
        *n = (normal_matrix * *n).normalize_or(*n);
    }
    if let Some(ts) = &mut part.tangents {
        let flip = if det < 0.0 { -1.0 } else { 1.0 };
        for t in ts.iter_mut() {
            let xyz = (linear * t.truncate()).normalize_or(t.truncate());
            let w = if t.w < 0.0 { -1.0 } else { 1.0 };
            *t = xyz.extend(w * flip);
        }
    }
    if det < 0.0 {
        for t in &mut part.triangles {
            t.swap(1, 2);
        }
    }
    true
}
