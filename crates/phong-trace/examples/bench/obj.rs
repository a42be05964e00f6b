//! A minimal Wavefront OBJ reader for the benchmark meshes: `v`, `vn`, `usemtl` and
//! triangular or polygonal `f` lines (`v`, `v/t`, `v//n`, `v/t/n`; polygons fanned). Vertex and
//! normal indices are paired; where every corner uses the same index for both (as the
//! generated benchmark meshes do) the arrays are used as they are, else the pairs are
//! de-duplicated.

use phong_model::{Mesh, ShadingMode, Vec3};
use std::collections::HashMap;
use std::path::Path;

fn parse_vec(rest: &str, line: usize) -> Result<Vec3, String> {
    let mut it = rest.split_ascii_whitespace().map(str::parse::<f32>);
    match (it.next(), it.next(), it.next()) {
        (Some(Ok(x)), Some(Ok(y)), Some(Ok(z))) => Ok(Vec3::new(x, y, z)),
        _ => Err(format!("line {line}: expected three numbers")),
    }
}

/// A 1-based (or negative, relative) OBJ index to a 0-based one.
fn index(s: &str, count: usize, line: usize) -> Result<u32, String> {
    let i: i64 = s
        .parse()
        .map_err(|_| format!("line {line}: bad index {s:?}"))?;
    let k = if i < 0 { count as i64 + i } else { i - 1 };
    if k < 0 || k >= count as i64 {
        return Err(format!("line {line}: index {i} out of range"));
    }
    Ok(k as u32)
}

/// Reads `path`; `materials` maps `usemtl` names to material indices (unknown names get 0).
pub fn load(path: &Path, materials: &HashMap<String, u32>) -> Result<Mesh, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    // Corners as (position, normal or u32::MAX).
    let mut corners: Vec<[(u32, u32); 3]> = Vec::new();
    let mut tri_materials = Vec::new();
    let mut current = 0u32;
    let mut face = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line_no = n + 1;
        let (key, rest) = line.split_once(' ').unwrap_or((line, ""));
        match key {
            "v" => positions.push(parse_vec(rest, line_no)?),
            "vn" => normals.push(parse_vec(rest, line_no)?),
            "usemtl" => current = materials.get(rest.trim()).copied().unwrap_or(0),
            "f" => {
                face.clear();
                for c in rest.split_ascii_whitespace() {
                    let mut parts = c.split('/');
                    let v = index(parts.next().unwrap_or(""), positions.len(), line_no)?;
                    let vn = match parts.nth(1) {
                        Some(s) if !s.is_empty() => index(s, normals.len(), line_no)?,
                        _ => u32::MAX,
                    };
                    face.push((v, vn));
                }
                for k in 1..face.len().saturating_sub(1) {
                    corners.push([face[0], face[k], face[k + 1]]);
                    tri_materials.push(current);
                }
            }
            _ => {}
        }
    }
    let aligned =
        normals.len() == positions.len() && corners.iter().flatten().all(|&(v, vn)| v == vn);
    let (positions, normals, triangles) = if aligned {
        let tris = corners.iter().map(|c| c.map(|(v, _)| v)).collect();
        (positions, normals, tris)
    } else {
        let with_normals = corners.iter().flatten().all(|&(_, vn)| vn != u32::MAX);
        let mut map = HashMap::new();
        let (mut p, mut nn) = (Vec::new(), Vec::new());
        let tris = corners
            .iter()
            .map(|c| {
                c.map(|(v, vn)| {
                    *map.entry((v, vn)).or_insert_with(|| {
                        p.push(positions[v as usize]);
                        if with_normals {
                            nn.push(normals[vn as usize].normalize_or_zero());
                        }
                        p.len() as u32 - 1
                    })
                })
            })
            .collect();
        (p, nn, tris)
    };
    Ok(Mesh {
        name: path.display().to_string(),
        positions,
        normals,
        uvs: Vec::new(),
        tangents: Vec::new(),
        triangles,
        triangle_materials: tri_materials,
        shading: ShadingMode::Phong,
        two_sided: true,
    })
}
