//! Light repairs of glTF JSON that the `gltf` crate's schema cannot read although the file is
//! valid glTF (or only deviates in what phong never reads).
//!
//! Tried only when the strict parse failed, so a file the crate reads is read untouched:
//! - numbers written with a fraction or an exponent where an integer is meant (`1.0`, `1e0`:
//!   JSON has one number type, and the glTF-Validator accepts them) become integers;
//! - a scene without `nodes` gets an empty list (the property is optional);
//! - `animations` are dropped: phong draws the static pose and reads nothing of them, while
//!   the crate refuses channels without a target `node` (allowed by extensions).
//!
//! The repaired JSON then goes through the same validation as any other.

use gltf::json::{self, Value};

/// The largest integer an `f64` holds exactly (2⁵³).
const MAX_EXACT_INTEGER: f64 = 9_007_199_254_740_992.0;

/// The document read from repaired JSON, with a warning naming the repairs; `None` where no
/// repair applies or the repaired JSON still cannot be read.
pub(crate) fn repaired(text: &[u8], notes: &mut Vec<String>) -> Option<json::Root> {
    let mut value: Value = json::deserialize::from_slice(text).ok()?;
    let mut done = Vec::new();
    let integers = integral_floats(&mut value);
    if integers > 0 {
        done.push(format!(
            "{integers} numbers with an integral value written as decimals read as integers"
        ));
    }
    let object = value.as_object_mut()?;
    if let Some(Value::Array(scenes)) = object.get_mut("scenes") {
        let mut added = 0;
        for scene in scenes.iter_mut().filter_map(Value::as_object_mut) {
            if !scene.contains_key("nodes") {
                scene.insert("nodes".into(), Value::Array(Vec::new()));
                added += 1;
            }
        }
        if added > 0 {
            done.push(format!("{added} scenes without `nodes` read as empty"));
        }
    }
    if object.remove("animations").is_some() {
        done.push("its animations dropped (phong draws the static pose)".into());
    }
    if done.is_empty() {
        return None;
    }
    let bytes = json::serialize::to_vec(&value).ok()?;
    let root = json::deserialize::from_slice(&bytes).ok()?;
    notes.push(format!(
        "the JSON does not match the gltf crate's schema; read after repairs: {}",
        done.join("; ")
    ));
    Some(root)
}

/// Replaces every number written as a float with an integral value that an integer holds
/// exactly by that integer; returns how many were replaced.
fn integral_floats(value: &mut Value) -> usize {
    match value {
        Value::Number(n) if n.is_f64() => {
            let Some(x) = n.as_f64() else { return 0 };
            if x.fract() != 0.0 || x.abs() > MAX_EXACT_INTEGER {
                return 0;
            }
            // Exact: |x| ≤ 2⁵³ and x has no fraction.
            *value = if x >= 0.0 {
                Value::from(x as u64)
            } else {
                Value::from(x as i64)
            };
            1
        }
        Value::Array(items) => items.iter_mut().map(integral_floats).sum(),
        Value::Object(map) => map.values_mut().map(integral_floats).sum(),
        _ => 0,
    }
}
