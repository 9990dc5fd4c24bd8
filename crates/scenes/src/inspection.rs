//! What a pixel inspector reports (`--inspect X,Y`, the viewer's pinned
//! pixel): for one pixel, a section per panel holding the lecture's
//! variables there, each a named value, printed as text a student reads
//! beside the slides or as one line of JSON.
//!
//! The values are put here by the code that draws the panel, while it
//! draws it; this module only lays them out.

use crate::Interpolation;
use std::fmt::Write;

/// One value: a count, a number, a vector, a table of vectors (one row
/// per vertex), or words.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// An index or a count.
    Count(u64),
    /// One number.
    Number(f64),
    /// A vector or a point.
    Numbers(Vec<f64>),
    /// One vector per row (per vertex: row `k` is vertex `k`).
    Table(Vec<Vec<f64>>),
    /// An address: a texel `(i, j)`.
    Address(Vec<u64>),
    /// A name (a cube face, a mode).
    Words(String),
}

/// A named value: `key` for JSON, `label` for text (a formula where one
/// says what the number is).
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// The JSON key, `snake_case`.
    pub key: String,
    /// What a student reads before the value.
    pub label: String,
    /// The value.
    pub value: Value,
}

impl Line {
    /// A line of `key`, `label` and `value`.
    pub fn new(key: impl Into<String>, label: impl Into<String>, value: Value) -> Line {
        Line {
            key: key.into(),
            label: label.into(),
            value,
        }
    }

    /// A line of a table: a row of numbers each (a vertex's coordinates).
    pub fn table<const N: usize>(
        key: impl Into<String>,
        label: impl Into<String>,
        rows: impl IntoIterator<Item = [f64; N]>,
    ) -> Line {
        let rows = rows.into_iter().map(|r| r.to_vec()).collect();
        Line::new(key, label, Value::Table(rows))
    }
}

/// The window coordinates `(x, y, z)` of a triangle's three vertices.
pub fn window_line(window: [glam::DVec3; 3]) -> Line {
    Line::table(
        "window",
        "window (x, y, z) at the vertices",
        window.map(|w| w.to_array()),
    )
}

/// Which triangle of the scene a fragment belongs to.
pub fn triangle_line(triangle: usize) -> Line {
    Line::new(
        "triangle",
        "triangle (its index in the scene)",
        Value::Count(triangle as u64),
    )
}

/// One panel at the pixel: its lines, or `None` where nothing covers the
/// pixel in that panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    /// The JSON key (`noperspective`, `smooth`, ...).
    pub key: &'static str,
    /// Its heading in text.
    pub title: String,
    /// What the panel holds there; `None`: no triangle covers the pixel.
    pub lines: Option<Vec<Line>>,
}

/// Everything inspected at one pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Inspection {
    /// Column from the left, row from the bottom (`SCENES.md`).
    pub at: (u32, u32),
    /// One section per panel, the wrong one first.
    pub sections: Vec<Section>,
    /// What compares the panels (the affine answer's error), when both
    /// cover the pixel.
    pub comparison: Vec<Line>,
}

/// `x` with six decimals (`-0.000000` as `0.000000`).
fn number(x: f64) -> String {
    let s = format!("{x:.6}");
    if s == "-0.000000" {
        "0.000000".into()
    } else {
        s
    }
}

fn numbers(xs: &[f64]) -> String {
    let all: Vec<String> = xs.iter().map(|&x| number(x)).collect();
    format!("({})", all.join(", "))
}

impl Value {
    fn text(&self, indent: &str) -> String {
        match self {
            Value::Count(n) => format!(" {n}"),
            Value::Number(x) => format!(" {}", number(*x)),
            Value::Numbers(xs) => format!(" {}", numbers(xs)),
            Value::Words(w) => format!(" {w}"),
            Value::Address(a) => {
                let all: Vec<String> = a.iter().map(|n| n.to_string()).collect();
                format!(" ({})", all.join(", "))
            }
            Value::Table(rows) => rows
                .iter()
                .enumerate()
                .map(|(k, row)| format!("\n{indent}  {k}: {}", numbers(row)))
                .collect(),
        }
    }

    fn json(&self) -> String {
        match self {
            Value::Count(n) => n.to_string(),
            Value::Number(x) => json_number(*x),
            Value::Numbers(xs) => json_array(xs),
            Value::Table(rows) => {
                let all: Vec<String> = rows.iter().map(|r| json_array(r)).collect();
                format!("[{}]", all.join(","))
            }
            Value::Words(w) => json_string(w),
            Value::Address(a) => {
                let all: Vec<String> = a.iter().map(|n| n.to_string()).collect();
                format!("[{}]", all.join(","))
            }
        }
    }
}

/// A finite number as JSON's shortest decimal, anything else as `null`.
fn json_number(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".into()
    }
}

fn json_array(xs: &[f64]) -> String {
    let all: Vec<String> = xs.iter().map(|&x| json_number(x)).collect();
    format!("[{}]", all.join(","))
}

/// `s` as a JSON string: quoted, with `"`, `\\` and control characters
/// escaped.
pub fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out += "\\\"",
            '\\' => out += "\\\\",
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out + "\""
}

fn json_lines(lines: &[Line]) -> String {
    let all: Vec<String> = lines
        .iter()
        .map(|l| format!("{}:{}", json_string(&l.key), l.value.json()))
        .collect();
    all.join(",")
}

impl Inspection {
    /// The section keyed `key`, if any.
    pub fn section(&self, key: &str) -> Option<&Section> {
        self.sections.iter().find(|s| s.key == key)
    }

    /// The value keyed `key` in section `section` (`None`: no such section,
    /// line, or the pixel is not covered there).
    pub fn value(&self, section: &str, key: &str) -> Option<&Value> {
        let lines = self.section(section)?.lines.as_ref()?;
        lines.iter().find(|l| l.key == key).map(|l| &l.value)
    }

    /// As text: the pixel, then each panel's lines, then the comparison.
    pub fn text(&self) -> String {
        let (i, j) = self.at;
        let mut out =
            format!("pixel ({i}, {j}): its centre is ({i}.5, {j}.5) in window coordinates\n");
        for section in &self.sections {
            let _ = writeln!(out, "\n{}:", section.title);
            match &section.lines {
                None => out += "  no triangle covers this pixel\n",
                Some(lines) => {
                    for line in lines {
                        let _ = writeln!(out, "  {}:{}", line.label, line.value.text("  "));
                    }
                }
            }
        }
        if !self.comparison.is_empty() {
            out += "\n";
            for line in &self.comparison {
                let _ = writeln!(out, "{}:{}", line.label, line.value.text(""));
            }
        }
        out
    }

    /// A narrow layout for a window's panel: the pixel, the sections
    /// keyed `keys` and the comparison, each line at most `cols`
    /// characters where it can be (a value that does not fit beside its
    /// label goes on the next line; a table puts a row on each).
    pub fn wrapped(&self, keys: &[&str], cols: usize) -> Vec<String> {
        let (i, j) = self.at;
        let mut out = vec![format!("pixel ({i}, {j}), centre ({i}.5, {j}.5)")];
        let line = |out: &mut Vec<String>, indent: &str, l: &Line| {
            let value = l.value.text(indent);
            let one = format!("{indent}{}:{value}", l.label);
            if value.contains('\n') {
                out.extend(one.lines().map(str::to_string));
            } else if one.chars().count() <= cols {
                out.push(one);
            } else {
                out.push(format!("{indent}{}:", l.label));
                out.push(format!("{indent}  {value}"));
            }
        };
        for section in self.sections.iter().filter(|s| keys.contains(&s.key)) {
            out.push(String::new());
            out.push(format!("{}:", section.title));
            match &section.lines {
                None => out.push("  no triangle covers this pixel".into()),
                Some(lines) => lines.iter().for_each(|l| line(&mut out, "  ", l)),
            }
        }
        if !self.comparison.is_empty() {
            out.push(String::new());
            self.comparison.iter().for_each(|l| line(&mut out, "", l));
        }
        out
    }

    /// As one line of JSON: `{"pixel":[i,j], SECTION: {...} or null, ...,
    /// COMPARISON...}`.
    pub fn json(&self) -> String {
        let mut parts = vec![format!("\"pixel\":[{},{}]", self.at.0, self.at.1)];
        for section in &self.sections {
            let body = match &section.lines {
                None => "null".into(),
                Some(lines) => format!("{{{}}}", json_lines(lines)),
            };
            parts.push(format!("{}:{body}", json_string(section.key)));
        }
        if !self.comparison.is_empty() {
            parts.push(json_lines(&self.comparison));
        }
        format!("{{{}}}", parts.join(","))
    }
}

/// The texel `(floor(u W), floor(v H))` of a texture `W x H` texels at
/// `uv` (the checkerboard: its squares), clamped to the texture.
pub fn texel(uv: [f32; 2], (w, h): (u32, u32)) -> (u32, u32) {
    let t = |x: f32, n: u32| ((x * n as f32) as u32).min(n.saturating_sub(1));
    (t(uv[0], w), t(uv[1], h))
}

/// The texel line of a 2D texture `texels` in size at `uv`.
pub fn texel_line(uv: [f32; 2], texels: (u32, u32)) -> Line {
    let (a, b) = texel(uv, texels);
    Line::new(
        "texel",
        format!("texel (floor(u {}), floor(v {}))", texels.0, texels.1),
        Value::Address(vec![a.into(), b.into()]),
    )
}

/// The colour line: what the panel shows at the pixel, channel by
/// channel (8 or 16 bits, as the panel's file holds it).
pub fn colour_line(channels: [u16; 3]) -> Line {
    Line::new(
        "colour",
        "colour the panel shows there (r, g, b)",
        Value::Address(channels.map(u64::from).to_vec()),
    )
}

/// How far the affine panel's `(u, v)` is from the correct one's, in
/// texture coordinates and in texels.
pub fn uv_error(affine: [f32; 2], correct: [f32; 2], texels: (u32, u32)) -> Vec<Line> {
    let d = f64::from(affine[0] - correct[0]).hypot(f64::from(affine[1] - correct[1]));
    vec![
        Line::new(
            "uv_error",
            "the affine answer is off by |Δ(u, v)|",
            Value::Number(d),
        ),
        Line::new(
            "texel_error",
            "that is, in texels",
            Value::Number(d * f64::from(texels.0.max(texels.1))),
        ),
    ]
}

/// The JSON key of the panel drawn in `mode`: GLSL's word for it.
pub fn section_key(mode: Interpolation) -> &'static str {
    match mode {
        Interpolation::NoPerspective => "noperspective",
        Interpolation::Smooth => "smooth",
    }
}

/// What a uv panel's drawing holds at a pixel: the lecture's variables
/// there and the `(u, v)` it wrote; `None` where nothing covers it.
pub type UvPanelAt = Option<(Vec<Line>, [f32; 2])>;

/// The two panels of a uv comparison at `at`: `panel(mode)` gives what
/// the panel drawn in `mode` holds there, its lines and its `(u, v)`
/// (`None`: nothing covers the pixel); `titles` head the wrong and the
/// correct panel; the comparison is the affine answer's error in a
/// texture of `texels`.
pub fn two_panels<E>(
    at: (u32, u32),
    titles: [&str; 2],
    texels: (u32, u32),
    mut panel: impl FnMut(Interpolation) -> Result<UvPanelAt, E>,
) -> Result<Inspection, E> {
    let mut sections = vec![];
    let mut values = vec![];
    for (mode, title) in Interpolation::BOTH.into_iter().zip(titles) {
        let seen = panel(mode)?;
        values.push(seen.as_ref().map(|(_, uv)| *uv));
        sections.push(Section {
            key: section_key(mode),
            title: title.into(),
            lines: seen.map(|(lines, _)| lines),
        });
    }
    let comparison = match values[..] {
        [Some(a), Some(c)] => uv_error(a, c, texels),
        _ => vec![],
    };
    Ok(Inspection {
        at,
        sections,
        comparison,
    })
}

/// What an observed drawing hands each fragment it writes to.
pub type Observer<'a, S> = &'a mut dyn FnMut(&S);

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> Inspection {
        Inspection {
            at: (3, 4),
            sections: vec![
                Section {
                    key: "noperspective",
                    title: "noperspective".into(),
                    lines: None,
                },
                Section {
                    key: "smooth",
                    title: "smooth".into(),
                    lines: Some(vec![
                        Line::new("face", "face", Value::Words("+x \"a\"".into())),
                        Line::new("uv", "(u, v)", Value::Numbers(vec![0.5, -0.0])),
                        Line::new(
                            "clip",
                            "clip",
                            Value::Table(vec![vec![1.0, 2.0], vec![f64::NAN, 0.25]]),
                        ),
                    ]),
                },
            ],
            comparison: vec![Line::new("error", "error", Value::Number(0.125))],
        }
    }

    #[test]
    fn json_is_one_line_with_every_key() {
        let j = example().json();
        assert_eq!(
            j,
            r#"{"pixel":[3,4],"noperspective":null,"smooth":{"face":"+x \"a\"","uv":[0.5,-0.0],"clip":[[1.0,2.0],[null,0.25]]},"error":0.125}"#
        );
    }

    #[test]
    fn text_has_a_line_per_value_and_a_row_per_vertex() {
        let t = example().text();
        assert!(t.contains("no triangle covers this pixel"), "{t}");
        assert!(t.contains("  (u, v): (0.500000, 0.000000)\n"), "{t}");
        assert!(t.contains("  clip:\n    0: (1.000000, 2.000000)\n"), "{t}");
        assert!(t.ends_with("error: 0.125000\n"), "{t}");
        assert_eq!(
            example().value("smooth", "uv"),
            Some(&Value::Numbers(vec![0.5, -0.0]))
        );
        assert_eq!(example().value("noperspective", "uv"), None);
    }

    #[test]
    fn the_narrow_layout_keeps_to_its_width_and_its_sections() {
        let lines = example().wrapped(&["smooth"], 20);
        assert!(
            !lines.iter().any(|l| l.starts_with("noperspective")),
            "{lines:#?}"
        );
        assert!(
            lines.contains(&"  face: +x \"a\"".to_string()),
            "{lines:#?}"
        );
        assert!(lines.contains(&"  (u, v):".to_string()), "{lines:#?}");
        assert!(
            lines.contains(&"     (0.500000, 0.000000)".to_string()),
            "{lines:#?}"
        );
        assert!(
            lines.contains(&"    1: (NaN, 0.250000)".to_string()),
            "{lines:#?}"
        );
        assert_eq!(lines.last().unwrap(), "error: 0.125000");
    }
}
