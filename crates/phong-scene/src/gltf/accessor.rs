//! glTF accessors read by hand, every offset and length checked against the buffer that holds
//! it, so a broken file is an error that names the accessor and never an out-of-bounds slice.
//!
//! Handled: every component type (`BYTE`…`FLOAT`), normalized integers (the glTF 2.0 formulas,
//! e.g. `max(c / 127, −1)` for a signed byte), `byteStride`, accessors without a `bufferView`
//! (all zeros, as the specification says) and sparse accessors (their indices checked against
//! the accessor's `count`). Matrices are not vertex data and are refused.

use gltf::accessor::{sparse::IndexType, DataType, Dimensions};
use gltf::Accessor;

/// One buffer's bytes, or why they cannot be had (an error only for what reads them).
pub(crate) type Buffer = Result<Vec<u8>, String>;

/// The bytes of every buffer, indexed like `document.buffers()`.
pub(crate) type BufferData = [Buffer];

/// The bytes of a buffer view, checked to lie inside its buffer.
pub(crate) fn view_bytes<'b>(
    view: &gltf::buffer::View<'_>,
    buffers: &'b BufferData,
) -> Result<&'b [u8], String> {
    let index = view.buffer().index();
    let data = buffers
        .get(index)
        .ok_or_else(|| format!("bufferView {} names missing buffer {index}", view.index()))?
        .as_ref()
        .map_err(|e| format!("bufferView {}: {e}", view.index()))?;
    let end = view.offset().checked_add(view.length());
    match end {
        Some(end) if end <= data.len() => Ok(&data[view.offset()..end]),
        _ => Err(format!(
            "bufferView {} (offset {}, length {}) runs past the end of buffer {index} ({} bytes)",
            view.index(),
            view.offset(),
            view.length(),
            data.len()
        )),
    }
}

/// The number of components of an element (1 to 4), or an error for matrices.
fn components(accessor: &Accessor<'_>) -> Result<usize, String> {
    match accessor.dimensions() {
        Dimensions::Scalar => Ok(1),
        Dimensions::Vec2 => Ok(2),
        Dimensions::Vec3 => Ok(3),
        Dimensions::Vec4 => Ok(4),
        other => Err(format!(
            "accessor {} is a {other:?}, which is not vertex data",
            accessor.index()
        )),
    }
}

/// One component at the start of `bytes` (normalized integers mapped to [−1, 1] or [0, 1]);
/// `f64` holds every integer type exactly. `bytes` holds at least `data_type.size()` bytes.
fn component(bytes: &[u8], data_type: DataType, normalized: bool) -> f64 {
    let b = |i: usize| bytes[i];
    match (data_type, normalized) {
        (DataType::F32, _) => f32::from_le_bytes([b(0), b(1), b(2), b(3)]) as f64,
        (DataType::I8, false) => b(0) as i8 as f64,
        (DataType::I8, true) => (b(0) as i8 as f64 / 127.0).max(-1.0),
        (DataType::U8, false) => b(0) as f64,
        (DataType::U8, true) => b(0) as f64 / 255.0,
        (DataType::I16, false) => i16::from_le_bytes([b(0), b(1)]) as f64,
        (DataType::I16, true) => (i16::from_le_bytes([b(0), b(1)]) as f64 / 32767.0).max(-1.0),
        (DataType::U16, false) => u16::from_le_bytes([b(0), b(1)]) as f64,
        (DataType::U16, true) => u16::from_le_bytes([b(0), b(1)]) as f64 / 65535.0,
        (DataType::U32, false) => u32::from_le_bytes([b(0), b(1), b(2), b(3)]) as f64,
        (DataType::U32, true) => {
            u32::from_le_bytes([b(0), b(1), b(2), b(3)]) as f64 / u32::MAX as f64
        }
    }
}

/// Reads `count` elements of `n` components each, `stride` bytes apart, from `offset` in `bytes`.
fn elements(
    what: &str,
    bytes: &[u8],
    offset: usize,
    stride: usize,
    count: usize,
    n: usize,
    (data_type, normalized): (DataType, bool),
) -> Result<Vec<f64>, String> {
    let size = data_type.size();
    let element = size * n;
    if stride < element {
        return Err(format!(
            "{what}: byteStride {stride} is smaller than one element ({element} bytes)"
        ));
    }
    if count > 0 {
        let end = (count - 1)
            .checked_mul(stride)
            .and_then(|x| x.checked_add(offset))
            .and_then(|x| x.checked_add(element));
        if end.is_none_or(|end| end > bytes.len()) {
            return Err(format!(
                "{what}: {count} elements of {element} bytes from offset {offset} (stride \
                 {stride}) run past the end of its bufferView ({} bytes)",
                bytes.len()
            ));
        }
    }
    let mut out = Vec::with_capacity(count * n);
    for i in 0..count {
        let start = offset + i * stride;
        for c in 0..n {
            let at = start + c * size;
            out.push(component(&bytes[at..at + size], data_type, normalized));
        }
    }
    Ok(out)
}

/// The sparse indices of an accessor, each checked against `count`.
fn sparse_indices(
    accessor: &Accessor<'_>,
    sparse: &gltf::accessor::sparse::Sparse<'_>,
    buffers: &BufferData,
) -> Result<Vec<usize>, String> {
    let what = format!("accessor {} sparse indices", accessor.index());
    let indices = sparse.indices();
    let bytes = view_bytes(&indices.view(), buffers).map_err(|e| format!("{what}: {e}"))?;
    let data_type = match indices.index_type() {
        IndexType::U8 => DataType::U8,
        IndexType::U16 => DataType::U16,
        IndexType::U32 => DataType::U32,
    };
    let raw = elements(
        &what,
        bytes,
        indices.offset(),
        data_type.size(),
        sparse.count(),
        1,
        (data_type, false),
    )?;
    raw.into_iter()
        .map(|i| i as usize)
        .map(|i| {
            if i < accessor.count() {
                Ok(i)
            } else {
                Err(format!(
                    "{what}: index {i} out of range ({} elements)",
                    accessor.count()
                ))
            }
        })
        .collect()
}

/// Every element of `accessor` as `f64` components (`n` per element, returned with them),
/// sparse substitution applied. `max_elements` refuses absurd counts before allocating.
pub(crate) fn read(
    accessor: &Accessor<'_>,
    buffers: &BufferData,
    max_elements: usize,
) -> Result<(Vec<f64>, usize), String> {
    let what = format!("accessor {}", accessor.index());
    let n = components(accessor)?;
    let count = accessor.count();
    if count > max_elements {
        return Err(format!(
            "{what}: {count} elements is over the limit of {max_elements}"
        ));
    }
    let data_type = accessor.data_type();
    let normalized = accessor.normalized();
    let mut values = match accessor.view() {
        Some(view) => {
            let bytes = view_bytes(&view, buffers).map_err(|e| format!("{what}: {e}"))?;
            let stride = view.stride().unwrap_or(data_type.size() * n);
            elements(
                &what,
                bytes,
                accessor.offset(),
                stride,
                count,
                n,
                (data_type, normalized),
            )?
        }
        // The specification: without a bufferView the accessor reads as zeros.
        None => vec![0.0; count * n],
    };
    if let Some(sparse) = accessor.sparse() {
        let indices = sparse_indices(accessor, &sparse, buffers)?;
        let v = sparse.values();
        let vwhat = format!("{what} sparse values");
        let bytes = view_bytes(&v.view(), buffers).map_err(|e| format!("{vwhat}: {e}"))?;
        let size = data_type.size() * n;
        let substitutes = elements(
            &vwhat,
            bytes,
            v.offset(),
            size,
            indices.len(),
            n,
            (data_type, normalized),
        )?;
        for (k, &i) in indices.iter().enumerate() {
            values[i * n..(i + 1) * n].copy_from_slice(&substitutes[k * n..(k + 1) * n]);
        }
    }
    Ok((values, n))
}

/// An accessor of `want` components per element, or an error naming what it holds.
pub(crate) fn read_exact(
    accessor: &Accessor<'_>,
    buffers: &BufferData,
    want: usize,
    max_elements: usize,
) -> Result<Vec<f32>, String> {
    let (values, n) = read(accessor, buffers, max_elements)?;
    if n != want {
        return Err(format!(
            "accessor {} has {n} components per element, expected {want}",
            accessor.index()
        ));
    }
    Ok(values.into_iter().map(|v| v as f32).collect())
}

/// An index accessor: unsigned integer scalars, returned as `u32`.
pub(crate) fn read_indices(
    accessor: &Accessor<'_>,
    buffers: &BufferData,
    max_elements: usize,
) -> Result<Vec<u32>, String> {
    let ok = matches!(
        accessor.data_type(),
        DataType::U8 | DataType::U16 | DataType::U32
    ) && accessor.dimensions() == Dimensions::Scalar
        && !accessor.normalized();
    if !ok {
        return Err(format!(
            "accessor {} holds indices as {:?} {:?}; indices must be unsigned integer scalars",
            accessor.index(),
            accessor.data_type(),
            accessor.dimensions()
        ));
    }
    let (values, _) = read(accessor, buffers, max_elements)?;
    // Unsigned integers of at most 32 bits, held exactly in f64: the cast is exact.
    Ok(values.into_iter().map(|v| v as u32).collect())
}
