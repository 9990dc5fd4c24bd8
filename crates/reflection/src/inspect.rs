//! The pixel inspector of `cargo run -p reflection -- --inspect X,Y`: at
//! one pixel of the mirror (or glass) quad, the pipeline's stages, the
//! eye-space position `q` interpolated both ways (slides 24-29), and the
//! fragment shader of slide 41 step by step: `w` towards the eye, the
//! normal `n`, `B(w) = 2 (w·n) n - w` or the refracted direction, `V⁻¹`
//! of it, and the cube-map lookup. The pipeline's values come from
//! [`crate::demo::draw_with`]'s observer, the code that draws the panels; the
//! shader's from its own functions ([`crate::demo::environment_direction`],
//! [`crate::demo::world_from_eye`], [`cubemap::inspect::lookup_lines`])
//! applied to the varying the pipeline handed it.

use crate::drawing::{LiveMirror, draw_with, environment_direction, quad_normal, world_from_eye};
use canvas::BACKGROUND;
use cubemap::CubeMap;
use cubemap::inspect::lookup_lines;
use glam::{DMat3, DVec3};
use pipeline::Seen;
use pipeline::inspect::{last_seen, stage_lines};
use rational::inspect::{Symbol, varying_lines};
use scenes::inspection::{Inspection, Line, Section, Value, section_key};
use scenes::{Interpolation, Material, NeedsClipping};

/// The varying `q`, the quad's eye-space position.
pub const Q: Symbol = Symbol {
    key: "q",
    v: "q",
    v_k: "q_k",
    v_over_w: "q/w",
    v_k_over_w_k: "q_k/w_k",
};

/// The fragment the mirror scene writes last at `at` in `mode`, or `None`.
pub fn seen(
    mirror: &LiveMirror,
    mode: Interpolation,
    at: (u32, u32),
) -> Result<Option<Seen<3>>, NeedsClipping> {
    let mut refused = Ok(());
    let viewport = mirror.quad.scene().viewport;
    let seen = last_seen(viewport, BACKGROUND, at, |fb, observe| {
        let nearest = CubeMap::sample_nearest;
        refused = draw_with(fb, mirror, mode, nearest, Some(observe));
    });
    refused.map(|()| seen)
}

fn vector(key: &str, label: &str, v: DVec3) -> Line {
    Line::new(key, label, Value::Numbers(v.to_array().to_vec()))
}

/// Slide 41's fragment shader at the eye-space point `q`.
pub fn shader_lines(env: &CubeMap, q: DVec3, n: DVec3, material: Material, eta: f64) -> Vec<Line> {
    let (Some(w), Some(n)) = ((-q).try_normalize(), n.try_normalize()) else {
        return vec![];
    };
    let d = environment_direction(w, n, material, eta);
    let how = match material {
        Material::Mirror => "B(w) = 2 (w·n) n - w, the mirror bounce".to_string(),
        Material::Glass if crate::refract(-w, n, eta).is_some() => {
            format!("refract(-w, n, η = {eta:.4}), the direction into the glass")
        }
        Material::Glass => "B(w): total internal reflection, no refraction".to_string(),
    };
    let world = world_from_eye(DMat3::IDENTITY, d);
    let mut out = vec![
        vector("w", "w = -q / |q|, towards the eye", w),
        vector("n", "n, the quad's normal", n),
        Line::new("w_dot_n", "w·n", Value::Number(w.dot(n))),
        vector("d", &how, d),
        vector(
            "world_direction",
            "V⁻¹ d, the cube map's direction (V = I in this scene)",
            world,
        ),
    ];
    out.extend(lookup_lines(env, world));
    out
}

/// Both panels at `at`.
pub fn inspection(mirror: &LiveMirror, at: (u32, u32)) -> Result<Inspection, NeedsClipping> {
    let (quad, env, material, eta) = (mirror.quad, mirror.env, mirror.material, mirror.eta);
    let mut sections = vec![];
    let mut directions = vec![];
    let titles = pipeline::demo::LABELS;
    for (mode, title) in Interpolation::BOTH.into_iter().zip(titles) {
        let lines = seen(mirror, mode, at)?.map(|s| {
            let q = DVec3::from_array(s.value.map(f64::from));
            let mut out = stage_lines(&s);
            let (weights, value) = (s.fragment.weights, s.value);
            out.extend(varying_lines(mode, Q, &s.varyings, weights, value));
            let shader = shader_lines(env, q, quad_normal(quad), material, eta);
            directions.extend(shader.iter().find_map(|l| match (&*l.key, &l.value) {
                ("world_direction", Value::Numbers(d)) => Some(DVec3::new(d[0], d[1], d[2])),
                _ => None,
            }));
            out.extend(shader);
            out
        });
        sections.push(Section {
            key: section_key(mode),
            title: title.into(),
            lines,
        });
    }
    let comparison = match directions[..] {
        [a, c] => vec![Line::new(
            "degrees_apart",
            "the two panels look up directions this many degrees apart",
            Value::Number(a.angle_between(c).to_degrees()),
        )],
        _ => vec![],
    };
    Ok(Inspection {
        at,
        sections,
        comparison,
    })
}
