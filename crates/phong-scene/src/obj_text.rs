//! Cleaning OBJ text before `tobj` parses it, so that every problem is found here with its line
//! number and `tobj` only ever sees what it handles well. (`tobj` reports no lines, so the
//! cleaned text need not keep the layout: `mtllib` statements move to the top.)
//!
//! Real files have CRLF line ends, tabs, trailing spaces, `# comments` after values, relative
//! (negative) indices, 4-component vertices, vertex colours, curve and subdivision statements,
//! and sometimes indices that point at nothing. Line by line, with the input's line numbers:
//!
//! - comments, `\r` and runs of blanks go; statements phong has no use for (`l`, `p`, `vp`,
//!   curves, `t crease`, `vw`…) become blank lines;
//! - `v x y z [w]` must be 3 finite numbers (divided by a non-zero `w`); colours after them are
//!   dropped. `vt` and `vn` must be finite;
//! - every face index is checked (0, past the end, or relative past the start is an error that
//!   names the line) and written as an absolute index. Normal or texture indices in a file with
//!   no `vn` or `vt` lines at all are dropped (with a note): they point at nothing;
//! - faces are counted as triangles (`n − 2` each) so the triangle limit is checked before
//!   `tobj` builds anything.

use std::fmt::Write as _;

/// The cleaned text and what was learnt on the way.
#[derive(Debug, Default)]
pub(crate) struct CleanObj {
    /// The text for `tobj`: the `mtllib` statements, then one line per input line.
    pub text: String,
    /// Triangles the faces will make (`n − 2` per face of `n ≥ 3` vertices).
    pub triangles: u64,
    /// Line and point elements (and faces of fewer than 3 vertices) left out.
    pub skipped_elements: usize,
    /// Every `usemtl` name with its 1-based line.
    pub usemtl: Vec<(String, usize)>,
    /// Every `mtllib` argument with its 1-based line.
    pub mtllib: Vec<(String, usize)>,
    /// Notes for warnings: 1-based line and message.
    pub notes: Vec<(usize, String)>,
}

/// A problem that stops the load: its 1-based line and what is wrong.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct LineError {
    /// 1-based line.
    pub line: usize,
    /// What is wrong and what would be valid.
    pub message: String,
}

/// The physical lines of a text, without their `\r\n`, `\n` or lone `\r` ends.
pub(crate) fn physical_lines(raw: &str) -> Vec<&str> {
    let sep = if !raw.contains('\n') && raw.contains('\r') {
        '\r'
    } else {
        '\n'
    };
    raw.split(sep)
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect()
}

/// A line without its comment and surrounding blanks.
pub(crate) fn content(line: &str) -> &str {
    line.split('#').next().unwrap_or("").trim()
}

/// Parses a number token; the error names it.
pub(crate) fn number(token: &str) -> Result<f32, String> {
    token
        .parse::<f32>()
        .map_err(|_| format!("`{token}` is not a number"))
}

/// Cleans an OBJ text (see the module documentation). The `mtllib` statements are moved to
/// the top; every other line keeps its order.
pub(crate) fn clean_obj(raw: &str) -> Result<CleanObj, LineError> {
    let lines = physical_lines(raw);
    let mut totals = [0usize; 3];
    let mut out = CleanObj {
        text: String::with_capacity(raw.len()),
        ..CleanObj::default()
    };
    for (i, line) in lines.iter().enumerate() {
        let mut words = content(line).split_whitespace();
        match words.next() {
            Some("v") => totals[0] += 1,
            Some("vt") => totals[1] += 1,
            Some("vn") => totals[2] += 1,
            Some("mtllib") => {
                // tobj looks `usemtl` names up when it meets them, so every library goes
                // first: a file may name its library after using its materials.
                let rest = words.collect::<Vec<_>>().join(" ");
                out.text.push_str("mtllib ");
                out.text.push_str(&rest);
                out.text.push('\n');
                out.mtllib.push((rest, i + 1));
            }
            _ => {}
        }
    }
    let mut seen = [0usize; 3];
    let mut dropped_refs = false;
    for (i, line) in lines.iter().enumerate() {
        let n = i + 1;
        let err = |message: String| LineError { line: n, message };
        let mut words = content(line).split_whitespace();
        let keyword = words.next().unwrap_or("");
        let args: Vec<&str> = words.collect();
        match keyword {
            "v" => {
                out.text.push_str(&vertex(&args).map_err(err)?);
                seen[0] += 1;
            }
            "vt" | "vn" => {
                let need = if keyword == "vt" { 1 } else { 3 };
                let mut v = [0f32; 3];
                if args.len() < need {
                    return Err(err(format!("`{keyword}` needs {need} number(s)")));
                }
                for (slot, t) in v.iter_mut().zip(&args) {
                    *slot = number(t).map_err(err)?;
                    if !slot.is_finite() {
                        return Err(err(format!("`{keyword}` value {t} is not finite")));
                    }
                }
                if keyword == "vt" {
                    let _ = write!(out.text, "vt {} {}", v[0], v[1]);
                    seen[1] += 1;
                } else {
                    let _ = write!(out.text, "vn {} {} {}", v[0], v[1], v[2]);
                    seen[2] += 1;
                }
            }
            "f" if args.len() >= 3 => {
                out.text.push('f');
                for a in &args {
                    let refs = face_ref(a, &seen, &totals).map_err(err)?;
                    dropped_refs |= refs.dropped;
                    out.text.push(' ');
                    out.text.push_str(&refs.text);
                }
                out.triangles += args.len() as u64 - 2;
            }
            "f" | "l" | "p" => out.skipped_elements += 1,
            "o" | "g" | "s" | "usemtl" => {
                let rest = args.join(" ");
                if keyword == "usemtl" && rest.is_empty() {
                    out.notes
                        .push((n, "`usemtl` without a name; ignored".into()));
                } else {
                    if keyword == "usemtl" {
                        out.usemtl.push((rest.clone(), n));
                    }
                    out.text.push_str(keyword);
                    out.text.push(' ');
                    out.text.push_str(&rest);
                }
            }
            // Everything else (curves, crease tags, skin weights…) has no meaning for phong.
            _ => {}
        }
        out.text.push('\n');
    }
    if dropped_refs {
        out.notes.push((
            0,
            "faces name normals or texture coordinates but the file has no `vn` or `vt` lines; \
             those indices are ignored"
                .into(),
        ));
    }
    Ok(out)
}

/// `v x y z [w | r g b]` → `v x y z` (divided by `w`), or what is wrong with it.
fn vertex(args: &[&str]) -> Result<String, String> {
    if args.len() < 3 {
        return Err("a vertex needs 3 numbers: `v x y z`".into());
    }
    let mut p = [0f32; 3];
    for (slot, t) in p.iter_mut().zip(args) {
        *slot = number(t)?;
    }
    if let Some(bad) = p.iter().find(|x| !x.is_finite()) {
        return Err(format!(
            "vertex position is not finite ({bad}); every coordinate must be a finite number"
        ));
    }
    if args.len() == 4 {
        let w = number(args[3])?;
        if !(w.is_finite() && w != 0.0) {
            return Err(format!(
                "vertex weight w = {w}; it must be a finite, non-zero number"
            ));
        }
        let q = p.map(|x| x / w);
        if q.iter().any(|x| !x.is_finite()) {
            return Err("vertex position divided by w is not finite".into());
        }
        return Ok(format!("v {} {} {}", q[0], q[1], q[2]));
    }
    // Keep the numbers as written: tobj parses them exactly as we did.
    Ok(format!("v {} {} {}", args[0], args[1], args[2]))
}

/// One face vertex written with absolute indices.
struct FaceRef {
    text: String,
    /// Whether a normal or texture index was dropped for want of any `vn`/`vt`.
    dropped: bool,
}

/// What the three slots of a face vertex index, for messages.
const SLOT_NAMES: [&str; 3] = ["vertex", "texture coordinate", "normal"];

/// Resolves `v`, `v/vt`, `v//vn` or `v/vt/vn` against the counts seen so far (relative
/// indices) and in the whole file (absolute ones).
fn face_ref(token: &str, seen: &[usize; 3], totals: &[usize; 3]) -> Result<FaceRef, String> {
    let parts: Vec<&str> = token.split('/').collect();
    if parts.len() > 3 || parts[0].is_empty() {
        return Err(format!(
            "face vertex `{token}` is not of the form v, v/vt, v//vn or v/vt/vn"
        ));
    }
    let mut abs = [None::<usize>; 3];
    let mut dropped = false;
    for (slot, part) in parts.iter().enumerate() {
        if part.is_empty() {
            continue;
        }
        if slot > 0 && totals[slot] == 0 {
            dropped = true;
            continue;
        }
        let what = SLOT_NAMES[slot];
        let x: i64 = part
            .parse()
            .map_err(|_| format!("face index `{part}` in `{token}` is not a whole number"))?;
        let index = if x == 0 {
            return Err(format!(
                "face {what} index 0 in `{token}` is not valid: OBJ indices start at 1 \
                 (or count back from -1)"
            ));
        } else if x > 0 {
            if x as u64 > totals[slot] as u64 {
                return Err(format!(
                    "face refers to {what} {x}, but the file defines only {}",
                    totals[slot]
                ));
            }
            x as usize
        } else {
            let back = x.unsigned_abs();
            if back > seen[slot] as u64 {
                return Err(format!(
                    "face refers to {what} {x} (counting back), but only {} are defined before \
                     this line",
                    seen[slot]
                ));
            }
            seen[slot] + 1 - back as usize
        };
        abs[slot] = Some(index);
    }
    let text = match abs {
        [Some(v), None, None] => format!("{v}"),
        [Some(v), Some(t), None] => format!("{v}/{t}"),
        [Some(v), None, Some(n)] => format!("{v}//{n}"),
        [Some(v), Some(t), Some(n)] => format!("{v}/{t}/{n}"),
        // parts[0] is non-empty, so the vertex is always set.
        [None, ..] => unreachable!("the vertex index is checked above"),
    };
    Ok(FaceRef { text, dropped })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// CRLF, tabs, comments and a quad: one quad is 2 triangles, and the line count is kept.
    #[test]
    fn cleans_real_world_text() {
        let c = clean_obj("v 0 0 0\r\nv\t1 0 0 # x\r\nv 1 1 0\r\nv 0 1 0\r\nf -4 -3 -2 -1\r\n")
            .unwrap();
        assert_eq!(c.triangles, 2);
        assert_eq!(c.text.lines().nth(4), Some("f 1 2 3 4"));
        assert_eq!(c.text.lines().nth(1), Some("v 1 0 0"));
    }

    /// A library named after the `usemtl` that needs it is moved before it.
    #[test]
    fn libraries_go_first() {
        let c = clean_obj("usemtl red\nv 0 0 0\nmtllib late.mtl\n").unwrap();
        assert_eq!(c.text.lines().next(), Some("mtllib late.mtl"));
        assert_eq!(c.mtllib, vec![("late.mtl".to_string(), 3)]);
    }

    /// Vertex 7 of 6 is refused on its line.
    #[test]
    fn index_past_the_end_names_the_line() {
        let e = clean_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").unwrap_err();
        assert_eq!(e.line, 4);
        assert!(e.message.contains("vertex 7"), "{}", e.message);
    }

    /// `nan` as a coordinate is refused on its line.
    #[test]
    fn nan_position_names_the_line() {
        let e = clean_obj("v 0 0 0\nv nan 0 0\n").unwrap_err();
        assert_eq!(e.line, 2);
    }

    /// Normal indices without any `vn` are dropped, not an error.
    #[test]
    fn dangling_normal_indices_are_dropped() {
        let c = clean_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//5 2//6 3//7\n").unwrap();
        assert_eq!(c.text.lines().nth(3), Some("f 1 2 3"));
        assert_eq!(c.notes.len(), 1);
    }
}
