//! The pixel inspector of `cargo run -p cubemap -- --inspect X,Y`: at one
//! pixel of the skybox, the pipeline's stages, the direction varying `p`
//! interpolated both ways (slides 24-29), and `textureCube(map, p)` taken
//! apart (slides 37-38): the face, `(s, t)`, the texel. The pipeline's
//! values come from [`crate::demo::draw_with`]'s observer, the code that
//! draws the panels; the lookup's from the fragment shader's own
//! functions ([`crate::face`], [`crate::face_coordinates`],
//! [`CubeMap::sample_nearest`]) applied to the varying the pipeline
//! handed it.

use crate::drawing::draw_with;
use crate::{CubeMap, face, face_coordinates};
use canvas::BACKGROUND;
use glam::DVec3;
use pipeline::Seen;
use pipeline::inspect::{last_seen, stage_lines};
use rational::inspect::{Symbol, varying_lines};
use scenes::inspection::{Inspection, Line, Section, Value, colour_line, section_key};
use scenes::{Interpolation, Skybox, Viewport};

/// The direction varying `p`, the cube's object-space position.
pub const P: Symbol = Symbol {
    key: "p",
    v: "p",
    v_k: "p_k",
    v_over_w: "p/w",
    v_k_over_w_k: "p_k/w_k",
};

/// The fragment the skybox writes last at `at` in `mode`, or `None`.
pub fn seen(sky: &Skybox, map: &CubeMap, mode: Interpolation, at: (u32, u32)) -> Option<Seen<3>> {
    let viewport = Viewport {
        width: sky.width,
        height: sky.height,
    };
    last_seen(viewport, BACKGROUND, at, |fb, observe| {
        draw_with(fb, sky, map, mode, CubeMap::sample_nearest, Some(observe))
    })
}

/// `textureCube(map, r)` with nearest sampling, step by step: the face of
/// the largest coordinate, `(s, t)` on it, the texel and its colour.
pub fn lookup_lines(map: &CubeMap, r: DVec3) -> Vec<Line> {
    let Some(f) = face(r) else {
        return vec![Line::new(
            "face",
            "face (the zero direction has none)",
            Value::Words("none".into()),
        )];
    };
    let (s, t) = face_coordinates(f, r);
    let n = map.size();
    let index = |x: f64| ((x * f64::from(n)) as i64).clamp(0, i64::from(n) - 1) as u64;
    let mut out = vec![
        Line::new(
            "face",
            "face: the largest |coordinate|, on its side",
            Value::Words(f.label().into()),
        ),
        Line::new(
            "st",
            "(s, t) on the face, each (±r / |r_major| + 1) / 2",
            Value::Numbers(vec![s, t]),
        ),
        Line::new(
            "face_texel",
            format!("texel (floor(s {n}), floor(t {n})) of the face"),
            Value::Address(vec![index(s), index(t)]),
        ),
    ];
    if let Some(c) = map.sample_nearest(r) {
        out.push(colour_line(c.map(u16::from)));
    }
    out
}

/// Both panels at `at`.
pub fn inspection(sky: &Skybox, map: &CubeMap, at: (u32, u32)) -> Inspection {
    let mut directions = vec![];
    let titles = pipeline::demo::LABELS;
    let sections = Interpolation::BOTH
        .into_iter()
        .zip(titles)
        .map(|(mode, title)| Section {
            key: section_key(mode),
            title: title.into(),
            lines: seen(sky, map, mode, at).map(|s| {
                directions.push(DVec3::from_array(s.value.map(f64::from)));
                let mut out = stage_lines(&s);
                let (weights, value) = (s.fragment.weights, s.value);
                out.extend(varying_lines(mode, P, &s.varyings, weights, value));
                out.extend(lookup_lines(map, DVec3::from_array(s.value.map(f64::from))));
                out
            }),
        })
        .collect();
    Inspection {
        at,
        sections,
        comparison: match directions[..] {
            [a, c] => vec![Line::new(
                "degrees_apart",
                "the two panels look up directions this many degrees apart",
                Value::Number(a.angle_between(c).to_degrees()),
            )],
            _ => vec![],
        },
    }
}
