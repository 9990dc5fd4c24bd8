//! The pixel inspector: slides 18-30 at one pixel of `quad` or `floor`,
//! number by number, in both modes. Every value is the one the pipeline
//! computed while drawing the pixel ([`crate::draw_observed`]), never
//! computed a second time.

use crate::{Framebuffer, Scissor, Seen, demo};
use scenes::comparison::Shading;
use scenes::{Interpolation, Scene};

/// What both panels hold at one pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pixel {
    /// Column from the left, row from the bottom (`SCENES.md`).
    pub at: (u32, u32),
    /// The affine panel's fragment there (`None`: no triangle covers it).
    pub noperspective: Option<Seen<2>>,
    /// The correct panel's.
    pub smooth: Option<Seen<2>>,
}

/// What the pipeline holds at pixel `(i, j)` of `scene` drawn in `mode`:
/// the fragment written last there (the one the picture shows), or `None`.
pub fn seen(scene: &Scene, mode: Interpolation, (i, j): (u32, u32)) -> Option<Seen<2>> {
    let mut fb = Framebuffer::new(scene.viewport, None);
    fb.scissor = Scissor {
        x: i,
        y: j,
        width: 1,
        height: 1,
    };
    let mut last = None;
    demo::draw_uv_observed(&mut fb, scene, mode, |s| last = Some(*s));
    last
}

/// Both modes at pixel `at` of `scene`.
pub fn pixel(scene: &Scene, at: (u32, u32)) -> Pixel {
    Pixel {
        at,
        noperspective: seen(scene, Interpolation::NoPerspective, at),
        smooth: seen(scene, Interpolation::Smooth, at),
    }
}

/// The texel `(floor(u W), floor(v H))` of a texture `W x H` texels (the
/// checkerboard: its squares) at `uv`, clamped to the texture.
pub fn texel(uv: [f32; 2], (w, h): (u32, u32)) -> (u32, u32) {
    let t = |x: f32, n: u32| ((x * n as f32) as u32).min(n - 1);
    (t(uv[0], w), t(uv[1], h))
}

fn v2(v: [f64; 2]) -> String {
    format!("({:.6}, {:.6})", v[0], v[1])
}

fn v3(v: [f64; 3]) -> String {
    format!("({:.6}, {:.6}, {:.6})", v[0], v[1], v[2])
}

/// The pixel as text a student reads beside slides 24-29; `texels` is the
/// texture's size in texels (the checkerboard: squares a side).
pub fn text(p: &Pixel, texels: (u32, u32)) -> String {
    let (i, j) = p.at;
    let mut out = format!(
        "pixel ({i}, {j}): its centre is ({}.5, {}.5) in window coordinates\n",
        i, j
    );
    for (name, seen) in [
        ("noperspective, the affine panel", &p.noperspective),
        ("smooth, the correct panel", &p.smooth),
    ] {
        out += &format!("\n{name}:\n");
        let Some(s) = seen else {
            out += "  no triangle covers this pixel\n";
            continue;
        };
        out += &format!(
            "  triangle {} (its index in the scene), piece {} of {} after clipping\n",
            s.triangle,
            s.piece + 1,
            s.pieces
        );
        out += "  vertex  clip (x, y, z, w)                              window (x, y, z)                   (u, v)\n";
        for k in 0..3 {
            let c = s.clip[k].clip;
            out += &format!(
                "  {k}       ({:.4}, {:.4}, {:.4}, {:.4})  {}  {}\n",
                c.x,
                c.y,
                c.z,
                c.w,
                v3(s.window[k].to_array()),
                v2(s.varyings.vertices()[k])
            );
        }
        let l = s.fragment.weights;
        out += &format!(
            "  window weights λ = {} (sum {:.12})\n",
            v3(l),
            l[0] + l[1] + l[2]
        );
        let uv = s.value;
        if name.starts_with("smooth") {
            let internal = s.varyings.internal();
            let inv_w: Vec<f64> = internal.iter().map(|n| n.inv_w).collect();
            out += &format!(
                "  1/w at the vertices: ({:.6}, {:.6}, {:.6})\n",
                inv_w[0], inv_w[1], inv_w[2]
            );
            for (k, n) in internal.iter().enumerate() {
                out += &format!("  (u/w, v/w) at vertex {k}: {}\n", v2(n.v_over_w));
            }
            let blend = |f: &dyn Fn(usize) -> f64| (0..3).map(|k| l[k] * f(k)).sum::<f64>();
            let one_over_w = blend(&|k| internal[k].inv_w);
            let u_w = blend(&|k| internal[k].v_over_w[0]);
            let v_w = blend(&|k| internal[k].v_over_w[1]);
            out += &format!(
                "  at the pixel, both affine in window coordinates: 1/w = Σ λ_k (1/w_k) = {one_over_w:.6}, (u/w, v/w) = {}\n",
                v2([u_w, v_w])
            );
            let corrected = [0, 1, 2].map(|k| l[k] * internal[k].inv_w / one_over_w);
            out += &format!(
                "  (u, v) = (u/w, v/w) / (1/w) = ({:.6}, {:.6}); the weights it amounts to, λ_k (1/w_k) / (1/w): {}\n",
                uv[0],
                uv[1],
                v3(corrected)
            );
        } else {
            out += &format!(
                "  (u, v) = Σ λ_k (u_k, v_k) = ({:.6}, {:.6})\n",
                uv[0], uv[1]
            );
        }
        let (a, b) = texel(uv, texels);
        out += &format!(
            "  texel (floor(u {}), floor(v {})) = ({a}, {b})\n",
            texels.0, texels.1
        );
    }
    if let (Some(a), Some(c)) = (&p.noperspective, &p.smooth) {
        let d = ((a.value[0] - c.value[0]).powi(2) + (a.value[1] - c.value[1]).powi(2)).sqrt();
        out += &format!(
            "\nthe affine answer is off by |Δ(u, v)| = {d:.6}, {:.3} texels\n",
            d * texels.0.max(texels.1) as f32
        );
    }
    out
}

fn json_numbers<T: std::fmt::Display>(xs: impl IntoIterator<Item = T>) -> String {
    let all: Vec<String> = xs.into_iter().map(|x| x.to_string()).collect();
    format!("[{}]", all.join(","))
}

fn json_seen(s: &Option<Seen<2>>, texels: (u32, u32)) -> String {
    let Some(s) = s else {
        return "null".into();
    };
    let clip: Vec<String> = s
        .clip
        .iter()
        .map(|v| json_numbers(v.clip.to_array()))
        .collect();
    let window: Vec<String> = s
        .window
        .iter()
        .map(|w| json_numbers(w.to_array()))
        .collect();
    let uv: Vec<String> = s
        .varyings
        .vertices()
        .iter()
        .map(|v| json_numbers(*v))
        .collect();
    let internal = s.varyings.internal();
    let inv_w = json_numbers(internal.iter().map(|n| n.inv_w));
    let v_over_w: Vec<String> = internal.iter().map(|n| json_numbers(n.v_over_w)).collect();
    let (a, b) = texel(s.value, texels);
    format!(
        "{{\"triangle\":{},\"piece\":{},\"pieces\":{},\"clip\":[{}],\"window\":[{}],\"uv_at_vertices\":[{}],\"inv_w\":{inv_w},\"v_over_w\":[{}],\"weights\":{},\"uv\":{},\"texel\":[{a},{b}]}}",
        s.triangle,
        s.piece,
        s.pieces,
        clip.join(","),
        window.join(","),
        uv.join(","),
        v_over_w.join(","),
        json_numbers(s.fragment.weights),
        json_numbers(s.value),
    )
}

/// The pixel as one line of JSON: `{"pixel", "noperspective", "smooth"}`,
/// each mode `null` where no triangle covers the pixel.
pub fn json(p: &Pixel, texels: (u32, u32)) -> String {
    format!(
        "{{\"pixel\":[{},{}],\"noperspective\":{},\"smooth\":{}}}",
        p.at.0,
        p.at.1,
        json_seen(&p.noperspective, texels),
        json_seen(&p.smooth, texels)
    )
}

/// The inspector of `cargo run -p pipeline -- --inspect X,Y [--json]`.
pub fn report(scene: &Scene, shading: &Shading, at: (u32, u32), as_json: bool) -> String {
    let p = pixel(scene, at);
    let texels = shading.surface.texels();
    if as_json {
        json(&p, texels)
    } else {
        text(&p, texels)
    }
}
