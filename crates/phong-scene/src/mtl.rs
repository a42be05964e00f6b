//! Wavefront MTL: cleaning the text for `tobj`, and mapping its materials onto phong's as
//! `MODEL.md` says.
//!
//! | MTL | phong | when absent |
//! |---|---|---|
//! | `Kd` | diffuse | 0.8 |
//! | `Ka` | ambient | = diffuse |
//! | `Ks` | specular | 0 |
//! | `Ns` | shininess | 32 |
//! | `Ke` | emission | 0 |
//! | `Ni` | ior | 1.5 |
//! | `d` / `Tr` | transmit = 1 − d (or Tr; `d` wins where both are given) | 0 |
//! | `illum` 3–7 | reflect = Ks | 0 |
//! | `map_Kd`, `map_Ks`, `map_Ka` | colour maps, sRGB-decoded | – |
//! | `map_Ns` | shininess map, linear | – |
//! | `norm`, `bump`/`map_Bump` | normal map (tangent space, linear; a grey `bump` image is a height map and is turned into one; `-bm` scales the slope, see [`crate::mtl_maps`]) | – |
//!
//! Cleaning keeps the line count and drops what `tobj` would choke on (it panics on `Kd 0.5`):
//! a one-number colour becomes a grey, `spectral` colours and unparsable values are dropped with
//! a note, and texture options (`-bm 1 -o 0 0 …`) before a map's file name are parsed by
//! [`crate::mtl_maps`] (which reads `-bm` and notes options the MTL specification lacks).
//! Problems in the values of an MTL never stop the model from loading: they become warnings.
//! A texture map that cannot be loaded is an error (the render would silently lack it).

use crate::errors::{Location, Warning};
use crate::mtl_maps::{bump_normal_map, parse_map, takes_bump_multiplier};
use crate::obj::ObjError;
use crate::obj_text::{content, number, physical_lines};
use crate::texture::{Encoding, TextureCache};
use glam::Vec3;
use phong_model::material::{DEFAULT_DIFFUSE, DEFAULT_IOR, DEFAULT_SHININESS};
use phong_model::Material;
use std::path::{Path, PathBuf};

/// The cleaned text, the `newmtl` lines, and notes for warnings.
#[derive(Debug, Default)]
pub(crate) struct CleanMtl {
    /// Text for `tobj::load_mtl_buf`, line for line.
    pub text: String,
    /// Each `newmtl` name and its 1-based line.
    pub names: Vec<(String, usize)>,
    /// 1-based line and message.
    pub notes: Vec<(usize, String)>,
    /// Each material's `-bm` multipliers, indexed like `names`.
    pub multipliers: Vec<BumpMultipliers>,
}

/// The `-bm` multipliers of one material's `bump`/`map_Bump` and `norm` maps (1 where the
/// statement has none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BumpMultipliers {
    pub bump: f32,
    pub norm: f32,
}

impl Default for BumpMultipliers {
    fn default() -> Self {
        BumpMultipliers {
            bump: 1.0,
            norm: 1.0,
        }
    }
}

/// `illum` models that mean a mirror: 3 to 7 (reflection, ray traced, glass, Fresnel).
const MIRROR_ILLUM: std::ops::RangeInclusive<u8> = 3..=7;

/// Cleans an MTL text (see the module documentation).
pub(crate) fn clean_mtl(raw: &str) -> CleanMtl {
    let mut out = CleanMtl::default();
    for (i, line) in physical_lines(raw).iter().enumerate() {
        let n = i + 1;
        let body = content(line);
        let keyword = body.split_whitespace().next().unwrap_or("");
        let rest = body[keyword.len()..].trim();
        let cleaned = if is_map(keyword) {
            clean_map(keyword, rest, n, &mut out)
        } else {
            clean_statement(keyword, rest)
        };
        match cleaned {
            Ok(Some(text)) => {
                if keyword == "newmtl" {
                    out.names.push((text["newmtl ".len()..].to_owned(), n));
                    out.multipliers.push(BumpMultipliers::default());
                }
                out.text.push_str(&text);
            }
            Ok(None) => {}
            Err(note) => out.notes.push((n, format!("{note}; line ignored"))),
        }
        out.text.push('\n');
    }
    out
}

/// One statement cleaned: `Ok(None)` drops it silently, `Err` drops it with a note.
fn clean_statement(keyword: &str, rest: &str) -> Result<Option<String>, String> {
    let args: Vec<&str> = rest.split_whitespace().collect();
    Ok(Some(match keyword {
        "" => return Ok(None),
        "newmtl" if args.is_empty() => return Err("`newmtl` without a name".into()),
        "newmtl" => format!("newmtl {}", args.join(" ")),
        "Ka" | "Kd" | "Ks" | "Ke" => {
            let nums: Vec<&str> = args.iter().copied().filter(|a| *a != "xyz").collect();
            if nums.first() == Some(&"spectral") {
                return Err(format!("`{keyword} spectral` is not supported"));
            }
            let mut v = Vec::with_capacity(3);
            for t in nums.iter().take(3) {
                let x = number(t)?;
                if !x.is_finite() {
                    return Err(format!("`{keyword}` value {t} is not finite"));
                }
                v.push(x);
            }
            match v.len() {
                // One number is a grey, as the MTL spec has it.
                1 => format!("{keyword} {0} {0} {0}", v[0]),
                3 => format!("{keyword} {} {} {}", v[0], v[1], v[2]),
                k => return Err(format!("`{keyword}` needs 1 or 3 numbers, got {k}")),
            }
        }
        "Ns" | "Ni" | "d" | "Tr" => {
            // `d -halo 0.5`: the first number is the value.
            let t = args
                .iter()
                .find(|a| !a.starts_with('-') || a.parse::<f32>().is_ok())
                .ok_or_else(|| format!("`{keyword}` needs a number"))?;
            let x = number(t)?;
            if !x.is_finite() {
                return Err(format!("`{keyword}` value {t} is not finite"));
            }
            format!("{keyword} {x}")
        }
        "illum" => {
            let t = args.first().ok_or("`illum` needs a number")?;
            let x: u8 = t
                .parse()
                .map_err(|_| format!("`illum {t}`: expected a whole number 0 to 10"))?;
            format!("illum {x}")
        }
        // Kt/Tf and the rest have no meaning in phong; tobj would keep them as unknown keys.
        _ => return Ok(None),
    }))
}

/// One map statement (line `n`) cleaned to `keyword file` for tobj; its notes and its `-bm`
/// (for the material being defined) go into `out`.
fn clean_map(
    keyword: &str,
    rest: &str,
    n: usize,
    out: &mut CleanMtl,
) -> Result<Option<String>, String> {
    let map = parse_map(keyword, rest);
    out.notes.extend(map.notes.into_iter().map(|m| (n, m)));
    if map.file.is_empty() {
        return Err(format!("`{keyword}` without a file name"));
    }
    if let (Some(k), Some(m)) = (map.bump_multiplier, out.multipliers.last_mut()) {
        if keyword == "norm" {
            m.norm = k;
        } else if takes_bump_multiplier(keyword) {
            m.bump = k;
        }
    }
    Ok(Some(format!("{} {}", canonical_map(keyword), map.file)))
}

/// Whether a keyword names a texture map.
fn is_map(keyword: &str) -> bool {
    keyword.starts_with("map_") || matches!(keyword, "bump" | "norm" | "disp" | "decal" | "refl")
}

/// The spelling `tobj` matches for a map keyword.
fn canonical_map(keyword: &str) -> &str {
    match keyword {
        "map_ns" | "map_NS" => "map_Ns",
        "map_bump" | "bump" => "map_Bump",
        k => k,
    }
}

/// Where one MTL material came from, for warnings and relative texture paths.
#[derive(Clone, Debug)]
pub(crate) struct Origin {
    /// The MTL file as shown in messages.
    pub file: String,
    /// Its folder, where texture names are relative to.
    pub dir: PathBuf,
    /// The `newmtl` line.
    pub line: usize,
    /// Its `-bm` multipliers.
    pub multipliers: BumpMultipliers,
}

/// Maps one `tobj` material onto a phong [`Material`], loading its maps. A missing or broken
/// map is an error naming the MTL file, the material's `newmtl` line and the key: a render
/// without the texture the file asks for would silently be wrong.
pub(crate) fn to_material(
    m: &tobj::Material,
    origin: &Origin,
    textures: &mut TextureCache,
    warnings: &mut Vec<Warning>,
) -> Result<Material, ObjError> {
    let place = format!("{}:{}: material `{}`", origin.file, origin.line, m.name);
    let color = |c: Option<[f32; 3]>| c.map(|c| Vec3::from_array(c).max(Vec3::ZERO));
    let diffuse = color(m.diffuse).unwrap_or(DEFAULT_DIFFUSE);
    let specular = color(m.specular).unwrap_or(Vec3::ZERO);
    let emission = color(m.emissive)
        .or_else(|| {
            let v: Vec<f32> = m
                .unknown_param
                .get("Ke")?
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            (v.len() == 3).then(|| Vec3::new(v[0], v[1], v[2]).max(Vec3::ZERO))
        })
        .unwrap_or(Vec3::ZERO);
    let shininess = m.shininess.map_or(DEFAULT_SHININESS, |s| s.max(0.0));
    let ior = match m.optical_density {
        Some(n) if n > 0.0 => n,
        Some(n) => {
            warnings.push(Warning::new(
                &place,
                format!("Ni {n} is not a valid index of refraction (it must be > 0); using {DEFAULT_IOR}"),
            ));
            DEFAULT_IOR
        }
        None => DEFAULT_IOR,
    };
    // `d` is opacity and `Tr` its complement; where a file has both, `d` wins.
    let transparency = match (m.dissolve, m.unknown_param.get("Tr")) {
        (Some(d), _) => 1.0 - d,
        (None, Some(tr)) => tr.trim().parse::<f32>().unwrap_or(0.0),
        (None, None) => 0.0,
    };
    let reflect = match m.illumination_model {
        Some(i) if MIRROR_ILLUM.contains(&i) => specular,
        _ => Vec3::ZERO,
    };
    let mut map = |name: &Option<String>, encoding: Encoding, key: &str| {
        let Some(name) = name.as_deref() else {
            return Ok(None);
        };
        let path = texture_path(&origin.dir, name);
        textures.load(&path, encoding).map(Some).map_err(|e| {
            ObjError::Broken(
                Location {
                    file: origin.file.clone(),
                    line: Some(origin.line as u32),
                    column: None,
                },
                format!(
                    "material `{}` key `{key}`: cannot load `{}`: {e}; fix the path or remove the {key} line",
                    m.name,
                    path.display()
                ),
            )
        })
    };
    let mut material = Material {
        name: m.name.clone(),
        ambient: color(m.ambient).unwrap_or(diffuse),
        diffuse,
        specular,
        shininess,
        emission,
        reflect,
        transmit: Vec3::splat(transparency.clamp(0.0, 1.0)),
        ior,
        diffuse_map: map(&m.diffuse_texture, Encoding::Srgb, "map_Kd")?,
        specular_map: map(&m.specular_texture, Encoding::Srgb, "map_Ks")?,
        ambient_map: map(&m.ambient_texture, Encoding::Srgb, "map_Ka")?,
        shininess_map: map(&m.shininess_texture, Encoding::Linear, "map_Ns")?,
        ..Material::default()
    };
    let normal_name = m
        .normal_texture
        .clone()
        .or_else(|| m.unknown_param.get("norm").map(|n| n.trim().to_owned()));
    let (key, k) = if m.normal_texture.is_some() {
        ("bump", origin.multipliers.bump)
    } else {
        ("norm", origin.multipliers.norm)
    };
    material.normal_map = map(&normal_name, Encoding::Linear, key)?.map(|t| bump_normal_map(t, k));
    Ok(material)
}

/// A texture name relative to the MTL's folder; Windows separators are tried as `/` when the
/// name as written does not exist.
fn texture_path(dir: &Path, name: &str) -> PathBuf {
    let direct = dir.join(name);
    if !direct.exists() && name.contains('\\') {
        let unix = dir.join(name.replace('\\', "/"));
        if unix.exists() {
            return unix;
        }
    }
    direct
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Kd 0.5` (one number) becomes a grey instead of reaching tobj, which would panic.
    #[test]
    fn one_number_colour_is_grey() {
        let c = clean_mtl("newmtl a\nKd 0.5 # grey\n");
        assert_eq!(c.text.lines().nth(1), Some("Kd 0.5 0.5 0.5"));
        assert_eq!(c.names, vec![("a".to_string(), 1)]);
    }

    /// An unparsable value is dropped with a note naming its line.
    #[test]
    fn bad_value_is_a_note() {
        let c = clean_mtl("newmtl a\nNs lots\n");
        assert_eq!(c.notes.len(), 1);
        assert_eq!(c.notes[0].0, 2);
    }
}
