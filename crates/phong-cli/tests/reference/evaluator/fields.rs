//! Typed, strict access to TOML fields: numbers (integers accepted), vectors, strings, tables.

use super::scene::{err, Result, SceneError};
use super::vec3::V3;
use toml::{Table, Value};

/// Fails on the first key of `t` that is not in `allowed`.
pub fn check_keys(t: &Table, allowed: &[&str], ctx: &str) -> Result<()> {
    match t.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => err(format!("{ctx}: unknown key `{k}`")),
        None => Ok(()),
    }
}

/// The sub-table `[key]` of `t`, which must exist.
pub fn table<'a>(t: &'a Table, key: &str, ctx: &str) -> Result<&'a Table> {
    match t.get(key) {
        Some(Value::Table(inner)) => Ok(inner),
        _ => err(format!("{ctx}: `[{key}]` missing or not a table")),
    }
}

/// The entries of `[[key]]` (none when absent).
pub fn array_of_tables<'a>(t: &'a Table, key: &str) -> Result<Vec<&'a Table>> {
    match t.get(key) {
        None => Ok(Vec::new()),
        Some(Value::Array(items)) => items
            .iter()
            .map(|v| match v {
                Value::Table(inner) => Ok(inner),
                _ => err(format!("`[[{key}]]` entries must be tables")),
            })
            .collect(),
        Some(_) => err(format!("`{key}` must be an array of tables")),
    }
}

/// A TOML number as `f64`.
fn as_num(v: &Value) -> Option<f64> {
    match v {
        Value::Float(f) => Some(*f),
        // TOML integers are accepted where a number is wanted; they are small here.
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// A number (float or integer), if present.
pub fn opt_num(t: &Table, key: &str, ctx: &str) -> Result<Option<f64>> {
    t.get(key)
        .map(|v| as_num(v).ok_or_else(|| SceneError(format!("{ctx}: `{key}` must be a number"))))
        .transpose()
}

/// A number that must be present.
pub fn req_num(t: &Table, key: &str, ctx: &str) -> Result<f64> {
    opt_num(t, key, ctx)?.ok_or_else(|| SceneError(format!("{ctx}: `{key}` missing")))
}

/// An integer, if present.
pub fn opt_int(t: &Table, key: &str, ctx: &str) -> Result<Option<i64>> {
    match t.get(key) {
        None => Ok(None),
        Some(Value::Integer(i)) => Ok(Some(*i)),
        Some(_) => err(format!("{ctx}: `{key}` must be an integer")),
    }
}

/// A boolean, if present.
pub fn opt_bool(t: &Table, key: &str, ctx: &str) -> Result<Option<bool>> {
    match t.get(key) {
        None => Ok(None),
        Some(Value::Boolean(b)) => Ok(Some(*b)),
        Some(_) => err(format!("{ctx}: `{key}` must be a boolean")),
    }
}

/// A string, if present.
pub fn opt_str<'a>(t: &'a Table, key: &str, ctx: &str) -> Result<Option<&'a str>> {
    match t.get(key) {
        None => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.as_str())),
        Some(_) => err(format!("{ctx}: `{key}` must be a string")),
    }
}

/// A three-number array, if present.
pub fn opt_vec(t: &Table, key: &str, ctx: &str) -> Result<Option<V3>> {
    let Some(v) = t.get(key) else {
        return Ok(None);
    };
    let bad = || SceneError(format!("{ctx}: `{key}` must be an array of 3 numbers"));
    let Value::Array(items) = v else {
        return Err(bad());
    };
    let nums: Vec<f64> = items
        .iter()
        .map(as_num)
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    match nums[..] {
        [x, y, z] => Ok(Some(V3::new(x, y, z))),
        _ => Err(bad()),
    }
}

/// A three-number array that must be present.
pub fn req_vec(t: &Table, key: &str, ctx: &str) -> Result<V3> {
    opt_vec(t, key, ctx)?.ok_or_else(|| SceneError(format!("{ctx}: `{key}` missing")))
}

/// A non-zero three-number array that must be present, normalised.
pub fn req_dir(t: &Table, key: &str, ctx: &str) -> Result<V3> {
    req_vec(t, key, ctx)?
        .try_normalize()
        .ok_or_else(|| SceneError(format!("{ctx}: `{key}` must be a non-zero vector")))
}
