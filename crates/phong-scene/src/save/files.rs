//! The files a save writes: the scene itself (atomically), and meshes that came from no file
//! (the demo's generated torus) as Wavefront OBJ beside it, so the scene refers to them like to
//! any other mesh; and where files live, to keep relative names relative.

use super::SaveError;
use phong_model::Mesh;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The one material of a generated mesh (the file format gives a mesh without MTL just one).
pub(super) fn uniform_material(i: usize, m: &Mesh) -> Result<u32, SaveError> {
    let first = m.triangle_materials.first().copied().unwrap_or(0);
    if m.triangle_materials.iter().any(|&t| t != first) {
        return Err(SaveError::Mesh {
            index: i + 1,
            name: m.name.clone(),
            what: "has several materials and came from no file; it cannot be written".into(),
        });
    }
    Ok(first)
}

/// `STEM.meshN.obj` beside `path`.
pub(super) fn side_file(path: &Path, n: usize) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    path.with_file_name(format!("{stem}.mesh{n}.obj"))
}

/// A mesh as Wavefront OBJ text (world space; normals and texture coordinates where it has them).
pub(super) fn obj_text(m: &Mesh) -> String {
    let mut s = format!("# {} (written by phong)\n", m.name);
    for p in &m.positions {
        let _ = writeln!(s, "v {} {} {}", p.x, p.y, p.z);
    }
    for n in &m.normals {
        let _ = writeln!(s, "vn {} {} {}", n.x, n.y, n.z);
    }
    for t in &m.uvs {
        let _ = writeln!(s, "vt {} {}", t.x, t.y);
    }
    for tri in &m.triangles {
        s.push('f');
        for &v in tri {
            // OBJ indices are 1-based; `v/vt/vn` with the parts the mesh has.
            let k = v + 1;
            let _ = match (m.has_uvs(), m.has_normals()) {
                (true, true) => write!(s, " {k}/{k}/{k}"),
                (false, true) => write!(s, " {k}//{k}"),
                (true, false) => write!(s, " {k}/{k}"),
                (false, false) => write!(s, " {k}"),
            };
        }
        s.push('\n');
    }
    s
}

/// The absolute folder of a file, to compare where two files live.
pub(super) fn absolute_dir(path: &Path) -> PathBuf {
    let dir = path.parent().unwrap_or(Path::new(""));
    std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf())
}

/// Writes `bytes` to a temporary file beside `path` and renames it over `path`, so a reader
/// (the viewer's reload, `phong render`) never sees half a file.
pub(super) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SaveError> {
    let io = |source| SaveError::Io {
        file: path.display().to_string(),
        source,
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let result = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}
