//! MTL texture-map statements: the options before the file name (`-bm 2 -o 0 0 … bump.png`)
//! and the bump multiplier `-bm`, and `bump`/`norm` images into phong normal maps.
//!
//! Of the options, phong reads `-bm` (on `bump`/`map_Bump` and `norm`); the others of the MTL
//! specification are skipped with their arguments (phong always repeats and filters, and
//! does not offset or scale coordinates per map). An option the specification does not have
//! is skipped with a note naming it, as is a `-bm` without a finite number or on another map.
//!
//! `-bm k` is applied as the slope it scales: a grey `bump` image is a height map and becomes
//! normals `normalize(−k·∂h/∂x, −k·∂h/∂y, 1)`; a colour (tangent-space) `bump` or `norm` map
//! keeps its texels and gets `NormalMap::scale = k`, which scales the decoded normal's x and y
//! (`(2s − 1)·(k, k, 1)`), as Blender's Normal Map strength and glTF's `normalTexture.scale` do.

use glam::Vec3;
use phong_model::{NormalMap, Texture, DEFAULT_NORMAL_SCALE};
use std::sync::Arc;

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

/// The bump multiplier option.
const BUMP_MULTIPLIER: &str = "-bm";

/// How steep a height map's slopes are as normals at `-bm 1`: a height step of 1 across one
/// texel tilts the normal by 45°.
const HEIGHT_SLOPE: f32 = 1.0;

/// One map statement: its file name (names with spaces kept whole), its `-bm` where it has a
/// valid one, and notes on the options it skipped.
#[derive(Debug, PartialEq)]
pub(crate) struct MapStatement<'a> {
    pub file: &'a str,
    pub bump_multiplier: Option<f32>,
    pub notes: Vec<String>,
}

/// Whether a map keyword takes `-bm` (a bump or normal map).
pub(crate) fn takes_bump_multiplier(keyword: &str) -> bool {
    matches!(keyword, "bump" | "map_bump" | "map_Bump" | "norm")
}

/// Parses the text after a map keyword (see the module documentation).
pub(crate) fn parse_map<'a>(keyword: &str, rest: &'a str) -> MapStatement<'a> {
    let mut out = MapStatement {
        file: "",
        bump_multiplier: None,
        notes: Vec::new(),
    };
    let mut s = rest.trim_start();
    while s.starts_with('-') {
        let (flag, after) = split_word(s);
        s = after;
        let Some(&(_, max)) = TEXTURE_OPTIONS.iter().find(|(f, _)| *f == flag) else {
            // An unknown option: its argument, if any, is taken as the next word unless that
            // word is the last one (which must be the file name).
            let (word, next) = split_word(s);
            let has_argument = !word.is_empty() && !next.is_empty() && !word.starts_with('-');
            if has_argument {
                s = next;
            }
            out.notes.push(format!(
                "`{keyword}`: unknown texture option `{flag}`{}; skipped",
                if has_argument {
                    format!(" (with its argument `{word}`)")
                } else {
                    String::new()
                }
            ));
            continue;
        };
        if flag == BUMP_MULTIPLIER {
            let (word, next) = split_word(s);
            match word.parse::<f32>() {
                Ok(k) if k.is_finite() && takes_bump_multiplier(keyword) => {
                    out.bump_multiplier = Some(k);
                    s = next;
                }
                Ok(_) if takes_bump_multiplier(keyword) => {
                    out.notes
                        .push(format!("`{keyword}`: `-bm {word}` is not finite; ignored"));
                    s = next;
                }
                Ok(_) => {
                    out.notes.push(format!(
                        "`{keyword}`: `-bm` applies to bump and normal maps only; ignored"
                    ));
                    s = next;
                }
                Err(_) => {
                    out.notes.push(format!(
                        "`{keyword}`: `-bm` needs a number, got `{word}`; ignored"
                    ));
                    // The word is the option's argument unless it is the last (the file).
                    if !next.is_empty() {
                        s = next;
                    }
                }
            }
            continue;
        }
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
    out.file = s.trim();
    out
}

/// The first blank-separated word of `s` and the text after it.
fn split_word(s: &str) -> (&str, &str) {
    let s = s.trim_start();
    match s.find(char::is_whitespace) {
        Some(i) => (&s[..i], s[i..].trim_start()),
        None => (s, ""),
    }
}

/// A `bump` or `norm` image as a normal map with bump multiplier `k`: a grey image is a height
/// map made into normals with its slopes times `k` ([`height_to_normals`]); a colour one is a
/// tangent-space normal map whose x and y are scaled by `k`.
pub(crate) fn bump_normal_map(t: Arc<Texture>, k: f32) -> NormalMap {
    let grey = t.texels.iter().all(|v| v.x == v.y && v.y == v.z);
    if grey {
        NormalMap {
            texture: height_to_normals(&t, k),
            scale: DEFAULT_NORMAL_SCALE,
        }
    } else {
        NormalMap {
            texture: t,
            scale: DEFAULT_NORMAL_SCALE * k,
        }
    }
}

/// A height map (the red channel) into normals by central differences, wrapping at the
/// edges: `n = normalize(−k·∂h/∂x, −k·∂h/∂y, 1)` per texel with `x` right and `y` up the image
/// (`v` up), stored as `(n + 1)/2`.
pub(crate) fn height_to_normals(t: &Texture, k: f32) -> Arc<Texture> {
    let (w, h) = (t.width as i64, t.height as i64);
    let at = |x: i64, y: i64| t.texels[(y.rem_euclid(h) * w + x.rem_euclid(w)) as usize].x;
    let slope = HEIGHT_SLOPE * k;
    let mut texels = Vec::with_capacity(t.texels.len());
    for y in 0..h {
        for x in 0..w {
            let dx = 0.5 * (at(x + 1, y) - at(x - 1, y));
            // Rows go down the image; `y` up is the previous row minus the next.
            let dy = 0.5 * (at(x, y - 1) - at(x, y + 1));
            let n = Vec3::new(-slope * dx, -slope * dy, 1.0).normalize();
            texels.push((n + Vec3::ONE) * 0.5);
        }
    }
    Arc::new(Texture::new(t.width, t.height, texels))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Options before the file name are skipped; a name with spaces stays whole.
    #[test]
    fn map_options_are_skipped() {
        let file = |rest| parse_map("map_Kd", rest).file;
        assert_eq!(file("-o 0.5 0.5 kd.png"), "kd.png");
        assert_eq!(file("-clamp on -s 2 my texture.png"), "my texture.png");
        assert_eq!(file("tex.png"), "tex.png");
        assert_eq!(file("-o 1 2 3 -blendu off t.png"), "t.png");
    }

    /// `-bm 2.5` of a bump map is read, the other options skipped, and nothing is noted.
    #[test]
    fn bump_multiplier_is_read() {
        let m = parse_map("map_Bump", "-bm 2.5 -o 0.5 0.5 bump.png");
        assert_eq!(
            m,
            MapStatement {
                file: "bump.png",
                bump_multiplier: Some(2.5),
                notes: Vec::new()
            }
        );
    }

    /// An option the MTL specification lacks is skipped (with its argument where a file name
    /// follows) and noted by name.
    #[test]
    fn unknown_option_is_noted() {
        let m = parse_map("map_Kd", "-foo 3 kd.png");
        assert_eq!(m.file, "kd.png");
        assert_eq!(m.notes.len(), 1);
        assert!(
            m.notes[0].contains("unknown texture option `-foo`"),
            "{:?}",
            m.notes
        );
        assert_eq!(parse_map("map_Kd", "-foo kd.png").file, "kd.png");
    }

    /// `-bm` on a colour map, or with a word that is no number, is noted and not read.
    #[test]
    fn misplaced_bump_multiplier_is_noted() {
        let m = parse_map("map_Kd", "-bm 2 kd.png");
        assert_eq!(
            (m.file, m.bump_multiplier, m.notes.len()),
            ("kd.png", None, 1)
        );
        let m = parse_map("bump", "-bm x b.png");
        assert_eq!(
            (m.file, m.bump_multiplier, m.notes.len()),
            ("b.png", None, 1)
        );
    }

    /// A grey ramp rising by 0.25 per texel to the right (heights 0, 0.25, 0.5, 0.75,
    /// repeating): at texel 1, ∂h/∂x = (0.5 − 0)/2 = 0.25, so with `-bm k` the normal is
    /// normalize(−0.25·k, 0, 1): its slope x/z is −0.25·k, twice as steep at k = 2 and
    /// mirrored at k = −1.
    #[test]
    fn bump_multiplier_scales_a_height_maps_slope() {
        let ramp: Vec<Vec3> = (0..4).map(|i| Vec3::splat(0.25 * i as f32)).collect();
        let ramp = Arc::new(Texture::new(4, 1, ramp));
        for k in [1.0, 2.0, -1.0] {
            let map = bump_normal_map(Arc::clone(&ramp), k);
            assert_eq!(map.scale, DEFAULT_NORMAL_SCALE);
            let n = map.texture.texels[1] * 2.0 - Vec3::ONE;
            assert!((n.x / n.z - (-0.25 * k)).abs() < 1e-6, "k {k}: {n}");
            assert!(n.y.abs() < 1e-6, "k {k}: {n}");
        }
    }

    /// A colour (tangent-space) map keeps its texels and gets `-bm` as its xy scale.
    #[test]
    fn bump_multiplier_scales_a_normal_maps_xy() {
        let colour = Arc::new(Texture::new(1, 1, vec![Vec3::new(0.75, 0.5, 1.0)]));
        let map = bump_normal_map(Arc::clone(&colour), 3.0);
        assert!(Arc::ptr_eq(&map.texture, &colour));
        assert_eq!(map.scale, 3.0 * DEFAULT_NORMAL_SCALE);
    }
}
