//! The pixel inspector of `cargo run -p normals -- --inspect X,Y`: at one
//! pixel of the bumps, the pipeline's stages, `(u, v)` interpolated both
//! ways (slides 24-29), and the fragment shader of slides 31-33 step by
//! step: the normal map's texel `c`, `n_t = 2 c - 1` in tangent space,
//! the tangent frame `T, B, N`, the eye-space normal, and the light. The
//! pipeline's values come from [`crate::demo::draw_normals`]'s observer, the
//! code that draws the panels; the shader's from its own functions
//! ([`crate::sample_nearest`], [`crate::decode`], [`crate::demo::normal_at`],
//! [`crate::demo::colour`]) applied to the varying the pipeline handed it.

use crate::drawing::{Decoding, LIGHT, colour, draw_normals, normal_at, quad_frame};
use crate::{decode, flip_green, sample_nearest};
use canvas::Raster;
use glam::{DVec3, Vec2};
use pipeline::Seen;
use pipeline::inspect::{last_seen, stage_lines};
use rational::inspect::{UV, varying_lines};
use scenes::inspection::{Inspection, Line, Section, Value, colour_line, section_key, texel_line};
use scenes::{Convention, Interpolation, NeedsClipping, Quad, Shade};

/// The fragment the bumps scene writes last at `at` in `mode`, or `None`.
pub fn seen(
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    mode: Interpolation,
    at: (u32, u32),
) -> Result<Option<Seen<2>>, NeedsClipping> {
    let mut refused = Ok(());
    let seen = last_seen(quad.scene().viewport, None, at, |fb, observe| {
        refused = draw_normals(
            fb,
            quad,
            map,
            convention,
            Decoding::Right,
            mode,
            Some(observe),
        );
    });
    refused.map(|()| seen)
}

fn vector(key: &str, label: &str, v: DVec3) -> Line {
    Line::new(key, label, Value::Numbers(v.to_array().to_vec()))
}

/// The shader of slides 31-33 at texture coordinates `uv`, and the
/// colour `shade` gives the pixel.
pub fn shader_lines(
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    shade: Shade,
    uv: Vec2,
) -> Vec<Line> {
    let frame = quad_frame(quad);
    let c = sample_nearest(map, uv);
    let mut n_t = decode(c.map(u32::from), 255).unwrap_or(DVec3::Z);
    let decoded = match convention {
        Convention::Gl => "n_t = 2 c / 255 - 1, in tangent space",
        Convention::Dx => "n_t = 2 c / 255 - 1 with green flipped (a DirectX map)",
    };
    if convention == Convention::Dx {
        n_t = flip_green(n_t);
    }
    let n = normal_at(map, &frame, uv, convention, Decoding::Right);
    let mut one = Raster::new(1, 1, None);
    one.set(0, 0, Some((n, uv)));
    let shown = match shade {
        Shade::Uv => canvas::uv_rgb16(uv),
        _ => colour(&one, shade, quad.checks).get(0, 0).map(u16::from),
    };
    vec![
        texel_line(uv.to_array(), (map.width(), map.height())),
        Line::new(
            "code",
            "c, the normal map's texel (r, g, b)",
            Value::Address(c.map(u64::from).to_vec()),
        ),
        vector("n_tangent", decoded, n_t),
        Line::new(
            "frame",
            "the tangent frame T, B, N (rows), in eye space",
            Value::Table(
                [frame.t, frame.b, frame.n]
                    .iter()
                    .map(|v| v.to_array().to_vec())
                    .collect(),
            ),
        ),
        vector(
            "n",
            "n = normalize(n_t.x T + n_t.y B + n_t.z N), in eye space",
            n,
        ),
        Line::new(
            "n_dot_l",
            "n · l, l the light's unit direction",
            Value::Number(n.dot(LIGHT.normalize())),
        ),
        colour_line(shown),
    ]
}

/// Both panels at `at`, shaded as `shade` says.
pub fn inspection(
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    shade: Shade,
    at: (u32, u32),
) -> Result<Inspection, NeedsClipping> {
    let mut sections = vec![];
    let titles = pipeline::demo::LABELS;
    for (mode, title) in Interpolation::BOTH.into_iter().zip(titles) {
        let lines = seen(quad, map, convention, mode, at)?.map(|s| {
            let mut out = stage_lines(&s);
            out.extend(varying_lines(
                mode,
                UV,
                &s.varyings,
                s.fragment.weights,
                s.value,
            ));
            let uv = Vec2::from_array(s.value);
            out.extend(shader_lines(quad, map, convention, shade, uv));
            out
        });
        sections.push(Section {
            key: section_key(mode),
            title: title.into(),
            lines,
        });
    }
    Ok(Inspection {
        at,
        sections,
        comparison: vec![],
    })
}
