//! Reading a parsed WGSL module back with naga, for the tests that compare WGSL declarations
//! with their Rust twins: a struct's field offsets and size, a `u32` constant's value, and
//! `same_layout!`, which asserts that a WGSL struct and a `#[repr(C)]` Rust struct agree.
//! phong-model's and phong-gpu's layout tests both include this file.
#![allow(dead_code)] // Each including test uses the part it needs.

/// `(field name, offset)` of the WGSL struct `name`, and its size.
pub fn wgsl_struct(module: &naga::Module, name: &str) -> (Vec<(String, u32)>, u32) {
    for (_, ty) in module.types.iter() {
        if ty.name.as_deref() == Some(name) {
            if let naga::TypeInner::Struct { members, span } = &ty.inner {
                let fields = members
                    .iter()
                    .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                    .collect();
                return (fields, *span);
            }
        }
    }
    panic!("no WGSL struct {name}");
}

/// The value of the WGSL constant `name`, which must be a `u32` literal.
pub fn u32_constant(module: &naga::Module, name: &str) -> u32 {
    let (_, c) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no WGSL constant {name}"));
    match module.global_expressions[c.init] {
        naga::Expression::Literal(naga::Literal::U32(v)) => v,
        ref other => panic!("{name} is not a u32 literal: {other:?}"),
    }
}

/// Checks one struct: the same field names in the same order at the same offsets, same size.
macro_rules! same_layout {
    ($m:expr, $ty:ident, [$($field:ident),* $(,)?]) => {{
        let (wgsl, span) = naga_reflect::wgsl_struct(&$m, stringify!($ty));
        let rust: Vec<(String, u32)> = vec![$((
            stringify!($field).to_string(),
            std::mem::offset_of!($ty, $field) as u32
        )),*];
        assert_eq!(wgsl, rust, "field offsets of {}", stringify!($ty));
        assert_eq!(span as usize, std::mem::size_of::<$ty>(), "size of {}", stringify!($ty));
    }};
}
pub(crate) use same_layout;
