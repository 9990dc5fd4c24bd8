//! `cargo run -p ch15 -- hint CRATE N`: the hints of each exercise, one
//! level more each time it is asked (rustlings' `hint`, graded). The
//! last level is close to the answer; the levels seen are kept in
//! `out/hints-seen.txt`.

use std::path::Path;

/// Each exercise's hints, from a nudge to nearly the answer.
pub const HINTS: &[(&str, u32, &[&str])] = &[
    (
        "affine",
        1,
        &[
            "Slide 13: three values at three points fix a, b, c. Think of v = v0 + g · (p - p0) with an unknown gradient g = (a, b).",
            "The vertices p1 and p2 give two equations (p_k - p0) · g = v_k - v0: a 2x2 linear system. Collinear points make it singular; compare its determinant with |p1 - p0| |p2 - p0| (affine::FLAT).",
            "glam's DMat2::from_cols(p1 - p0, p2 - p0).transpose() holds the system; solve for g with its inverse, then c = v0 - g · p0. Return None for a tiny determinant or any non-finite input.",
        ],
    ),
    (
        "affine",
        2,
        &[
            "Slide 12: an affine function changes by the same amount for every step of one pixel in x.",
            "Plug in once, at start; how much does v change from (x, y) to (x + 1, y)?",
            "out[0] = f.eval(start), and out[k + 1] = out[k] + f.a.",
        ],
    ),
    (
        "affine",
        3,
        &[
            "Slide 14: exercise 1 one dimension up: four values fix a, b, c, d.",
            "Three equations (p_k - p0) · g = v_k - v0 for k = 1, 2, 3, with g = (a, b, c): a 3x3 system (glam's DMat3). Coplanar points make it singular.",
            "Solve for g, then d = v0 - g · p0; None when the determinant is tiny compared with the product of the three edge lengths, or an input is not finite.",
        ],
    ),
    (
        "barycentric",
        1,
        &[
            "Slide 13: λ_k is 1 at p_k and 0 on the edge opposite p_k. Which affine function you already know is 0 on a whole edge?",
            "An edge function (AffineFunction2::edge) is 0 on its edge; at the opposite vertex it equals twice the triangle's signed area 2A.",
            "λ_k = edge(p_{k+1}, p_{k+2}) / 2A (indices mod 3), with 2A = (p1 - p0).perp_dot(p2 - p0); None when 2A is tiny (affine::FLAT) or not finite.",
        ],
    ),
    (
        "barycentric",
        2,
        &[
            "Two triangles share an edge and walk it in opposite directions; a pixel centre exactly on it must belong to exactly one. Draw both cases: a horizontal edge and a slanted one.",
            "Window y grows upward and the triangle is counter-clockwise, so its inside is on the left of p -> q. A top edge is horizontal with the triangle below it; a left edge has the triangle to its right.",
            "Top: p.y == q.y and q.x < p.x. Left: q.y < p.y. The answer is top || left.",
        ],
    ),
    (
        "barycentric",
        3,
        &[
            "Slides 15-17: each weight is a ratio of areas, now in 3D. How do you get a signed area in 3D?",
            "Measure the signed areas along the triangle's normal n = (p1 - p0) × (p2 - p0): the triangle p makes with the edge opposite p_k, over the whole.",
            "λ_k = n · ((p_{k+1} - p) × (p_{k+2} - p)) / (n · n); None for a degenerate triangle (tiny n · n) or a non-finite input.",
        ],
    ),
    (
        "rational",
        1,
        &[
            "Slide 7: the wrong way blends the vertices' values exactly as the rasterizer's window weights say.",
            "Each varying j on its own: weight k times vertex k's value, added up.",
            "std::array::from_fn(|j| (l0 * v0[j] + l1 * v1[j] + l2 * v2[j]) as f32).",
        ],
    ),
    (
        "rational",
        2,
        &[
            "Slides 22 and 25: which two per-vertex numbers are affine in window coordinates?",
            "v/w for each varying, and 1/w. A vertex with w <= 0 is behind the eye: OpenGL clips it before this point, so refuse it.",
            "None unless w > 0 and every input is finite; else inv_w = 1/w and v_over_w[j] = v[j] * inv_w.",
        ],
    ),
    (
        "rational",
        3,
        &[
            "Slide 28: blend what is affine in window coordinates, then undo the division.",
            "Blend v/w and 1/w with the window weights, each on its own.",
            "v = (Σ λ_k v_k/w_k) / (Σ λ_k / w_k), one division a pixel, converted to f32 at the end.",
        ],
    ),
    (
        "rational",
        4,
        &[
            "Slide 28 gives v at window fraction s along the edge: blend v/w and 1/w with weights (1 - s) and s, then divide. Set that equal to v.",
            "Multiply out: (1 - s) v_a/w_a + s v_b/w_b = v ((1 - s)/w_a + s/w_b). Move everything to one side and group by (1 - s) and s.",
            "With d_k = (v_k - v) / w_k the equation is (1 - s) d_a + s d_b = 0, so s = d_a / (d_a - d_b): a clip crossing again.",
        ],
    ),
    (
        "clipping",
        1,
        &[
            "Slide 24: the view volume is -w <= x <= w, and the same for y and z. Each plane is one of these six inequalities.",
            "Write each inequality as `something >= 0`, without dividing by w (clip space is where w may still be negative).",
            "Left: w + x. Right: w - x. Bottom: w + y. Top: w - y. Near: w + z. Far: w - z.",
        ],
    ),
    (
        "clipping",
        2,
        &[
            "Slide 24: the signed distance is linear along the edge. Where is it zero?",
            "At t = da / (da - db). Clip space is linear in object space, so everything, clip coordinates and varyings alike, is interpolated with that same t.",
            "ClipVertex { clip: a.clip + t * (b.clip - a.clip), varyings: from_fn(|j| a.varyings[j] + t * (b.varyings[j] - a.varyings[j])) }.",
        ],
    ),
    (
        "clipping",
        3,
        &[
            "Sutherland-Hodgman walks the polygon's edges once, wrapping around, and decides for each edge what to keep.",
            "For the edge a -> b: keep a if its distance is >= 0; add the crossing if the ends are strictly on opposite sides (an end with distance 0 is its own crossing). Call crate::signed_distance and crate::intersect: they are the reference's while this exercise is judged alone.",
            "Compute a crossing from the inside end to the outside one whichever way you walk (intersect(b, a, db, da) when a is outside), so two triangles sharing the edge make the very same vertex.",
        ],
    ),
    (
        "normals",
        1,
        &[
            "Slide 33: a channel stores a number in [0, 1]; a unit normal's coordinates run over [-1, 1].",
            "Make n unit length first (a zero or non-finite n has no direction: None), then map [-1, 1] to [0, 1] and scale to 0..max.",
            "rgb = round((n̂ / 2 + 1/2) · max) per channel, n̂ = n.try_normalize()?.",
        ],
    ),
    (
        "normals",
        2,
        &[
            "Slide 33: undo exercise 1. A code above max is no texel.",
            "c = code / max per channel, then n = 2c - 1; quantization leaves it a little off unit length.",
            "None if max == 0 or a code exceeds max; else DVec3::new(2c_r - 1, 2c_g - 1, 2c_b - 1).try_normalize().",
        ],
    ),
    (
        "normals",
        3,
        &[
            "T is the direction in which u grows across the surface, ∂p/∂u; B the one of v. Both edges and their uv differences are needed.",
            "p_k - p_0 = T (u_k - u_0) + B (v_k - v_0) for k = 1, 2: a 2x2 system [T B] = [e1 e2] [Δuv1 Δuv2]⁻¹.",
            "N = normalize(e1 × e2); T = normalize(∂p/∂u - N (N · ∂p/∂u)); mirrored = (N × T) · ∂p/∂v < 0; B = ±N × T.",
        ],
    ),
    (
        "cubemap",
        1,
        &[
            "Slide 38: which of the six faces does (0.2, -0.9, 0.3) point at? Why?",
            "The face of the largest coordinate in magnitude, on that coordinate's side. SCENES.md breaks ties: z first, then y.",
            "Compare |r_z| >= |r_x| and |r_z| >= |r_y| first, then |r_y| >= |r_x|, else x; the sign picks Pos or Neg. None for zero or non-finite.",
        ],
    ),
    (
        "cubemap",
        2,
        &[
            "SCENES.md's table gives, per face, sc, tc and ma. Work out one face by hand: where does (1, 0, 0) land on +x?",
            "Divide sc and tc by |ma| (the magnitude: on a negative face ma < 0), which puts them in [-1, 1]; then map to [0, 1].",
            "s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 with the table's row for the face.",
        ],
    ),
    (
        "reflection",
        1,
        &[
            "Slide 34: split w into its part along n and its part along the surface. Which part does a mirror flip?",
            "The part along n, (w · n) n, stays; the part along the surface, w - (w · n) n, is negated.",
            "B(w) = 2 (w · n) n - w.",
        ],
    ),
    (
        "reflection",
        2,
        &[
            "Slide 43, Snell's law: η₁ sin θ₁ = η₂ sin θ₂. When has it no solution?",
            "With cos = n · i (negative: i travels towards the surface), k = 1 - η² (1 - cos²) is cos² of the refracted angle; k < 0 is total internal reflection.",
            "None if k < 0, else η i - (η cos + √k) n, with η = eta.",
        ],
    ),
];

/// The hints of exercise `number` of `krate`, or a one-line error.
pub fn of(krate: &str, number: u32) -> Result<&'static [&'static str], String> {
    if !crate::exercises::CRATES.contains(&krate) {
        return Err(format!(
            "no crate `{krate}` has exercises (they are: {})",
            crate::exercises::CRATES.join(", ")
        ));
    }
    HINTS
        .iter()
        .find(|(c, n, _)| *c == krate && *n == number)
        .map(|(_, _, h)| *h)
        .ok_or_else(|| format!("{krate} has no exercise {number}"))
}

/// Prints hint `level` (1-based) of the exercise, or the next one not
/// yet seen (remembered in `seen_file`), with how many there are.
pub fn show(krate: &str, number: u32, level: Option<u32>, seen_file: &Path) -> Result<(), String> {
    let hints = of(krate, number)?;
    let key = format!("{krate} {number} ");
    let seen = std::fs::read_to_string(seen_file).unwrap_or_default();
    let last = seen
        .lines()
        .filter_map(|l| l.strip_prefix(&key)?.parse::<u32>().ok())
        .max()
        .unwrap_or(0);
    let k = match level {
        Some(k) if k == 0 || k as usize > hints.len() => {
            return Err(format!(
                "{krate} {number} has hint levels 1 to {}",
                hints.len()
            ));
        }
        Some(k) => k,
        None => (last + 1).min(hints.len() as u32),
    };
    say!("exercise {number} of {krate}, hint {k} of {}:", hints.len());
    say!("  {}", hints[k as usize - 1]);
    if (k as usize) < hints.len() {
        say!("(ask again for the next one)");
    }
    if k > last {
        if let Some(dir) = seen_file.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = std::fs::write(seen_file, format!("{seen}{key}{k}\n"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_exercise_has_two_or_three_hints() {
        for name in crate::exercises::CRATES {
            let file = format!(
                "{}/../../crates/{name}/src/exercise.rs",
                env!("CARGO_MANIFEST_DIR")
            );
            let text = std::fs::read_to_string(file).unwrap();
            for ex in crate::exercises::exercises_in(&text) {
                let hints = of(name, ex.number).unwrap();
                assert!((2..=3).contains(&hints.len()), "{name} {}", ex.number);
            }
        }
        assert!(of("rational", 9).is_err() && of("canvas", 1).is_err());
    }

    #[test]
    fn each_ask_gives_the_next_level() {
        let dir = std::env::temp_dir().join(format!("ch15-hints-{}", std::process::id()));
        let seen = dir.join("seen.txt");
        for _ in 0..4 {
            show("rational", 3, None, &seen).unwrap();
        }
        let text = std::fs::read_to_string(&seen).unwrap();
        assert_eq!(text, "rational 3 1\nrational 3 2\nrational 3 3\n");
        assert!(show("rational", 3, Some(4), &seen).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }
}
