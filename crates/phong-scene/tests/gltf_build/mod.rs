//! Tiny glTF files written by the tests: a buffer of accessors encoded as a base64 `data:` URI
//! and the JSON around it assembled as text, so each test states the few keys it is about.

#![allow(dead_code)] // Each test file uses the part of the builder it needs.

use phong_model::{Mesh, Object, Scene};
use std::path::{Path, PathBuf};

/// `componentType` FLOAT.
const FLOAT: u32 = 5126;
/// `componentType` UNSIGNED_SHORT.
const UNSIGNED_SHORT: u32 = 5123;
/// `componentType` UNSIGNED_INT.
const UNSIGNED_INT: u32 = 5125;
/// glTF aligns accessor data to its component size; 4 bytes suits every type used here.
const ALIGN: usize = 4;
/// The base64 alphabet of RFC 4648.
const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// RFC 4648 base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(BASE64[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// One buffer and the views and accessors into it, each view holding one accessor.
#[derive(Default)]
pub struct Buffer {
    bytes: Vec<u8>,
    views: Vec<String>,
    accessors: Vec<String>,
}

impl Buffer {
    /// Appends `bytes` (aligned to [`ALIGN`]) as a new bufferView; returns its index.
    fn view(&mut self, bytes: &[u8]) -> usize {
        while !self.bytes.len().is_multiple_of(ALIGN) {
            self.bytes.push(0);
        }
        let offset = self.bytes.len();
        self.bytes.extend_from_slice(bytes);
        self.views.push(format!(
            r#"{{"buffer":0,"byteOffset":{offset},"byteLength":{}}}"#,
            bytes.len()
        ));
        self.views.len() - 1
    }

    /// A FLOAT accessor of `VEC3`s (with the `min`/`max` glTF asks of positions); its index.
    pub fn vec3(&mut self, values: &[[f32; 3]]) -> usize {
        let extra = bounds(values);
        self.floats(values.as_flattened(), values.len(), "VEC3", &extra)
    }

    /// A FLOAT accessor of `VEC2`s; its index.
    pub fn vec2(&mut self, values: &[[f32; 2]]) -> usize {
        self.floats(values.as_flattened(), values.len(), "VEC2", "")
    }

    /// A FLOAT accessor of `count` elements of type `ty`, with `extra` JSON members.
    fn floats(&mut self, values: &[f32], count: usize, ty: &str, extra: &str) -> usize {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes);
        self.accessor(format!(
            r#"{{"bufferView":{view},"componentType":{FLOAT},"count":{count},"type":"{ty}"{extra}}}"#
        ))
    }

    /// An UNSIGNED_SHORT index accessor; its index.
    pub fn indices(&mut self, values: &[u16]) -> usize {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes);
        self.accessor(format!(
            r#"{{"bufferView":{view},"componentType":{UNSIGNED_SHORT},"count":{},"type":"SCALAR"}}"#,
            values.len()
        ))
    }

    /// A `VEC3` position accessor of `base` with the elements `replaced` (index, value)
    /// substituted by a sparse accessor; its index.
    pub fn sparse_vec3(&mut self, base: &[[f32; 3]], replaced: &[(u32, [f32; 3])]) -> usize {
        let mut all: Vec<[f32; 3]> = base.to_vec();
        for &(i, v) in replaced {
            all[i as usize] = v;
        }
        let extra = bounds(&all);
        let bytes: Vec<u8> = base
            .as_flattened()
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let view = self.view(&bytes);
        let sparse = self.sparse(replaced);
        self.accessor(format!(
            r#"{{"bufferView":{view},"componentType":{FLOAT},"count":{},"type":"VEC3"{extra},
               {sparse}}}"#,
            base.len()
        ))
    }

    /// A `VEC3` position accessor of `count` elements without a `bufferView` (zeros, as glTF
    /// says) and the elements `replaced` substituted by a sparse accessor; its index.
    pub fn sparse_zeros_vec3(&mut self, count: usize, replaced: &[(u32, [f32; 3])]) -> usize {
        let mut all = vec![[0.0; 3]; count];
        for &(i, v) in replaced {
            all[i as usize] = v;
        }
        let extra = bounds(&all);
        let sparse = self.sparse(replaced);
        self.accessor(format!(
            r#"{{"componentType":{FLOAT},"count":{count},"type":"VEC3"{extra},{sparse}}}"#
        ))
    }

    /// The `"sparse"` member substituting `replaced` (index, value), its views appended.
    fn sparse(&mut self, replaced: &[(u32, [f32; 3])]) -> String {
        let idx: Vec<u8> = replaced.iter().flat_map(|r| r.0.to_le_bytes()).collect();
        let idx_view = self.view(&idx);
        let vals: Vec<u8> = replaced
            .iter()
            .flat_map(|r| r.1)
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let val_view = self.view(&vals);
        format!(
            r#""sparse":{{"count":{},"indices":{{"bufferView":{idx_view},"componentType":{UNSIGNED_INT}}},
               "values":{{"bufferView":{val_view}}}}}"#,
            replaced.len()
        )
    }

    fn accessor(&mut self, json: String) -> usize {
        self.accessors.push(json);
        self.accessors.len() - 1
    }

    /// The `"buffers"`, `"bufferViews"` and `"accessors"` members (no braces around them).
    pub fn members(&self) -> String {
        format!(
            r#""buffers":[{{"byteLength":{},"uri":"data:application/octet-stream;base64,{}"}}],
               "bufferViews":[{}],"accessors":[{}]"#,
            self.bytes.len(),
            base64(&self.bytes),
            self.views.join(","),
            self.accessors.join(",")
        )
    }
}

/// `,"min":[..],"max":[..]` of `values`.
fn bounds(values: &[[f32; 3]]) -> String {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for v in values {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    format!(r#","min":{lo:?},"max":{hi:?}"#)
}

/// The triangle (0,0,0), (1,0,0), (0,1,0): counter-clockwise seen from +z.
pub const TRIANGLE: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

/// A file of one node holding one triangle primitive with material 0, `materials` (the JSON
/// array text) and any further top-level `members` (each ending in a comma).
pub fn triangle_file(materials: &str, members: &str) -> String {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    format!(
        r#"{{"asset":{{"version":"2.0"}},{members}"scene":0,"scenes":[{{"nodes":[0]}}],
           "nodes":[{{"mesh":0}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"material":0}}]}}],
           "materials":{materials},{}}}"#,
        b.members()
    )
}

/// Writes `json` as `name` in `dir`; its path.
pub fn write(dir: &Path, name: &str, json: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, json).expect("the temporary folder is writable");
    path
}

/// The first mesh of a scene.
pub fn first_mesh(scene: &Scene) -> &Mesh {
    scene
        .objects
        .iter()
        .find_map(|o| match o {
            Object::Mesh(m) => Some(m.as_ref()),
            _ => None,
        })
        .expect("the scene has a mesh")
}
