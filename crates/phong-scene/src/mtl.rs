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
//! | `norm`, `bump`/`map_Bump` | normal map (tangent space, linear; a grey `bump` image is a height map and is turned into one, see [`as_normal_map`]) | – |
//!
//! Cleaning keeps the line count and drops what `tobj` would choke on (it panics on `Kd 0.5`):
//! a one-number colour becomes a grey, `spectral` colours and unparsable values are dropped with
//! a note, and texture options (`-bm 1 -o 0 0 …`) before a map's file name are skipped.
//! Problems in the values of an MTL never stop the model from loading: they become warnings.
//! A texture map that cannot be loaded is an error (the render would silently lack it).

use crate::errors::{Location, Warning};
use crate::obj::ObjError;
use crate::obj_text::{content, number, physical_lines};
use crate::texture::{Encoding, TextureCache};
use glam::Vec3;
use phong_model::material::{DEFAULT_DIFFUSE, DEFAULT_IOR, DEFAULT_SHININESS};
use phong_model::{Material, NormalMap, Texture, DEFAULT_NORMAL_SCALE};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The cleaned text, the `newmtl` lines, and notes for warnings.
#[derive(Debug, Default)]
pub(crate) struct CleanMtl {
    /// Text for `tobj::load_mtl_buf`, line for line.
    pub text: String,
    /// Each `newmtl` name and its 1-based line.
    pub names: Vec<(String, usize)>,
    /// 1-based line and message.
    pub notes: Vec<(usize, String)>,
}

/// `illum` models that mean a mirror: 3 to 7 (reflection, ray traced, glass, Fresnel).
const MIRROR_ILLUM: std::ops::RangeInclusive<u8> = 3..=7;

/// Texture options and how many arguments each takes at most (numbers for `-o -s -t`).
const TEXTURE_OPTIONS: [(&str, usize); 13] = [
    ("-blendu", 1),
    ("-blendv", 1),
    ("-boost", 1),
    ("-mm", 2),
    ("-o", 3),
    ("-s", 3),
    ("-t", 3),
    ("-texres", 1),
    ("-clamp", 1),
    ("-bm", 1),
    ("-imfchan", 1),
    ("-type", 1),
    ("-colorspace", 1),
];

/// Cleans an MTL text (see the module documentation).
pub(crate) fn clean_mtl(raw: &str) -> CleanMtl {
    let mut out = CleanMtl::default();
    for (i, line) in physical_lines(raw).iter().enumerate() {
        let n = i + 1;
        let body = content(line);
        let keyword = body.split_whitespace().next().unwrap_or("");
        let rest = body[keyword.len()..].trim();
        match clean_statement(keyword, rest) {
            Ok(Some(text)) => {
                if keyword == "newmtl" {
                    out.names.push((text["newmtl ".len()..].to_owned(), n));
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
        k if is_map(k) => {
            let file = map_file(rest);
            if file.is_empty() {
                return Err(format!("`{k}` without a file name"));
            }
            format!("{} {file}", canonical_map(k))
        }
        // Kt/Tf and the rest have no meaning in phong; tobj would keep them as unknown keys.
        _ => return Ok(None),
    }))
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

/// The file name of a map statement, after its options; names with spaces are kept whole.
pub(crate) fn map_file(rest: &str) -> &str {
    let mut s = rest.trim_start();
    while s.starts_with('-') {
        let (flag, after) = split_word(s);
        let max = TEXTURE_OPTIONS
            .iter()
            .find(|(f, _)| *f == flag)
            .map_or(1, |(_, n)| *n);
        s = after;
        for taken in 0..max {
            let (word, next) = split_word(s);
            // `-o`, `-s`, `-t` take 1 to 3 numbers; other options exactly their count.
            let numeric = word.parse::<f32>().is_ok();
            if word.is_empty() || (taken > 0 && !numeric) || (max == 3 && !numeric) {
                break;
            }
            s = next;
        }
    }
    s.trim()
}

/// The first blank-separated word of `s` and the text after it.
fn split_word(s: &str) -> (&str, &str) {
    let s = s.trim_start();
    match s.find(char::is_whitespace) {
        Some(i) => (&s[..i], s[i..].trim_start()),
        None => (s, ""),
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
    let key = if m.normal_texture.is_some() {
        "bump"
    } else {
        "norm"
    };
    material.normal_map = map(&normal_name, Encoding::Linear, key)?.map(|t| NormalMap {
        texture: as_normal_map(t),
        scale: DEFAULT_NORMAL_SCALE,
    });
    Ok(material)
}

/// How steep a height map's slopes are as normals: a height step of 1 across one texel tilts
/// the normal by 45°.
const HEIGHT_SLOPE: f32 = 1.0;

/// A map read as a normal map: as it is where it has colour (a tangent-space normal map), or,
/// where every texel is grey, a height map turned into normals by central differences:
/// `n = normalize(−k·∂h/∂x, −k·∂h/∂y, 1)` with `x` right and `y` up the image (`v` up), stored
/// as `(n + 1)/2`. The `-bm` multiplier is not read (the cleaning drops map options).
pub(crate) fn as_normal_map(t: Arc<Texture>) -> Arc<Texture> {
    let grey = t.texels.iter().all(|v| v.x == v.y && v.y == v.z);
    if !grey {
        return t;
    }
    let (w, h) = (t.width as i64, t.height as i64);
    let at = |x: i64, y: i64| t.texels[(y.rem_euclid(h) * w + x.rem_euclid(w)) as usize].x;
    let mut texels = Vec::with_capacity(t.texels.len());
    for y in 0..h {
        for x in 0..w {
            let dx = 0.5 * (at(x + 1, y) - at(x - 1, y));
            // Rows go down the image; `y` up is the previous row minus the next.
            let dy = 0.5 * (at(x, y - 1) - at(x, y + 1));
            let n = Vec3::new(-HEIGHT_SLOPE * dx, -HEIGHT_SLOPE * dy, 1.0).normalize();
            texels.push((n + Vec3::ONE) * 0.5);
        }
    }
    Arc::new(Texture::new(t.width, t.height, texels))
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

    /// Options before the file name are skipped; a name with spaces stays whole.
    #[test]
    fn map_options_are_skipped() {
        assert_eq!(map_file("-bm 1 -o 0.5 0.5 bump.png"), "bump.png");
        assert_eq!(map_file("-clamp on -s 2 my texture.png"), "my texture.png");
        assert_eq!(map_file("tex.png"), "tex.png");
        assert_eq!(map_file("-o 1 2 3 -blendu off t.png"), "t.png");
    }

    /// A grey ramp rising by 0.25 per texel to the right (heights 0, 0.25, 0.5, 0.75,
    /// repeating): at texel 1, ∂h/∂x = (0.5 − 0)/2 = 0.25, so n = normalize(−0.25, 0, 1) and is
    /// stored as (n + 1)/2. A coloured texture is kept as it is.
    #[test]
    fn grey_bump_becomes_normals() {
        let ramp = (0..4).map(|i| Vec3::splat(0.25 * i as f32)).collect();
        let n = as_normal_map(Arc::new(Texture::new(4, 1, ramp)));
        let want = (Vec3::new(-0.25, 0.0, 1.0).normalize() + Vec3::ONE) * 0.5;
        assert!((n.texels[1] - want).length() < 1e-6, "{}", n.texels[1]);
        let colour = Arc::new(Texture::new(1, 1, vec![Vec3::new(0.5, 0.5, 1.0)]));
        assert!(Arc::ptr_eq(&as_normal_map(Arc::clone(&colour)), &colour));
    }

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
