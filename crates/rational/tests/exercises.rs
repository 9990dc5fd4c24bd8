//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each
//! one is checked for, and a test per mistake that the judge names it.
//! `cargo test -p rational --features exercise` judges the student file;
//! without the feature the same tests judge the reference solution.

use judge::{Check, Exercise, Mistake, exercise, wrong};
use proptest::prelude::*;
use rational::Internal;

const NOPERSPECTIVE: Exercise = Exercise {
    krate: "rational",
    number: 1,
    function: "noperspective",
    slides: "7-9",
};
const INTERNAL: Exercise = Exercise {
    krate: "rational",
    number: 2,
    function: "internal",
    slides: "24-25",
};
const SMOOTH: Exercise = Exercise {
    krate: "rational",
    number: 3,
    function: "smooth",
    slides: "28-29",
};

const WINDOW_FRACTION: Exercise = Exercise {
    krate: "rational",
    number: 4,
    function: "window_fraction",
    slides: "18-23, 28",
};

const FLAT: Mistake = Mistake {
    name: "took the first vertex's value everywhere",
    why: "that is GLSL's `flat`; a varying is blended from all three vertices by the pixel's weights (slide 12)",
};
const AVERAGED: Mistake = Mistake {
    name: "averaged the three vertices",
    why: "the same value at every pixel; the weights say how much of each vertex a pixel gets (slide 12)",
};
const ROTATED: Mistake = Mistake {
    name: "paired each weight with the wrong vertex",
    why: "weight k belongs to vertex k: it is 1 there and 0 at the other two (slide 12)",
};
const BEHIND: Mistake = Mistake {
    name: "accepted a w that is not a positive number",
    why: "w <= 0 is at or behind the eye, and OpenGL clips such a vertex away before the divide (slide 24); NaN or infinity is no position at all",
};
const TIMES_W: Mistake = Mistake {
    name: "multiplied by w instead of dividing",
    why: "what is affine in window coordinates is v/w, not v w (slide 22)",
};
const W_NOT_INV: Mistake = Mistake {
    name: "kept w where 1/w belongs",
    why: "w is not affine in window coordinates; 1/w is (slide 22)",
};
const NO_DIVIDE: Mistake = Mistake {
    name: "blended v/w but never divided by the blended 1/w",
    why: "Σ λ v/w is v/w at the pixel, not v; the last step is v = (v/w) / (1/w) (slide 28)",
};
const BACK_TO_V: Mistake = Mistake {
    name: "turned each vertex back into v before blending",
    why: "blending the vertices' v with window weights is noperspective again (slide 7); blend v/w and 1/w, then divide",
};
const TIMES_INV_W: Mistake = Mistake {
    name: "multiplied by the blended 1/w instead of dividing by it",
    why: "v = (v/w) / (1/w) (slide 28)",
};

const AFFINE_INVERSE: Mistake = Mistake {
    name: "solved the noperspective blend, (v - v_a) / (v_b - v_a)",
    why: "that is where the *wrong* picture shows v; on the surface, v is not affine in window coordinates, v/w and 1/w are (slide 22)",
};
const WEIGHTED_BY_W: Mistake = Mistake {
    name: "weighted the ends by w instead of 1/w",
    why: "the far end (large w) should count for less on the screen: it is v/w and 1/w that are blended (slide 28)",
};
const FROM_B: Mistake = Mistake {
    name: "measured the fraction from b",
    why: "s = 0 at a and 1 at b",
};
const OUTSIDE: Mistake = Mistake {
    name: "answered for a value the edge never shows",
    why: "along the edge v runs from v_a to v_b only; outside that range there is no such point: None",
};

/// Window weights: three non-negative numbers that add up to 1.
fn weights() -> impl Strategy<Value = [f64; 3]> {
    (0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b)| {
        let (a, b) = if a + b > 1.0 {
            (1.0 - a, 1.0 - b)
        } else {
            (a, b)
        };
        [1.0 - a - b, a, b]
    })
}

fn values() -> impl Strategy<Value = [[f64; 2]; 3]> {
    prop::array::uniform3(prop::array::uniform2(-10.0..10.0f64))
}

/// Two f32 answers agree to the precision of an f32 varying of size 10.
fn close(a: [f32; 2], b: [f32; 2]) -> bool {
    (0..2).all(|j| (a[j] - b[j]).abs() <= 1e-5 * 10.0)
}

fn blend(l: [f64; 3], f: impl Fn(usize) -> f64) -> f64 {
    l[0] * f(0) + l[1] * f(1) + l[2] * f(2)
}

fn check_noperspective(
    f: impl Fn([f64; 3], &[[f64; 2]; 3]) -> [f32; 2],
) -> impl Fn(([f64; 3], [[f64; 2]; 3])) -> Check {
    move |(l, v)| {
        let want: [f32; 2] = std::array::from_fn(|j| blend(l, |k| v[k][j]) as f32);
        let got = f(l, &v);
        if close(got, want) {
            return Ok(());
        }
        let is = |m: [f32; 2]| close(got, m);
        let mistakes = [
            (FLAT, is(v[0].map(|x| x as f32))),
            (
                AVERAGED,
                is(std::array::from_fn(|j| {
                    ((v[0][j] + v[1][j] + v[2][j]) / 3.0) as f32
                })),
            ),
            (
                ROTATED,
                is(std::array::from_fn(|j| {
                    blend(l, |k| v[(k + 1) % 3][j]) as f32
                })),
            ),
        ];
        wrong(
            vec![
                format!("window weights (λ0, λ1, λ2) = {l:?}"),
                format!("varyings at the vertices v0, v1, v2 = {v:?}"),
            ],
            want,
            got,
            &mistakes,
        )
    }
}

#[test]
fn exercise_1_noperspective() -> Result<(), judge::Verdict> {
    exercise(
        &NOPERSPECTIVE,
        (weights(), values()),
        check_noperspective(rational::noperspective),
    )
}

fn w_values() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.1..50.0f64,
        1 => -50.0..=0.0f64,
        1 => Just(f64::INFINITY),
        1 => Just(f64::NAN),
    ]
}

fn check_internal(
    f: impl Fn([f64; 2], f64) -> Option<Internal<2>>,
) -> impl Fn(([f64; 2], f64)) -> Check {
    move |(v, w)| {
        let want = (w > 0.0 && w.is_finite()).then(|| Internal {
            v_over_w: v.map(|x| x / w),
            inv_w: 1.0 / w,
        });
        let got = f(v, w);
        let same = |a: &Option<Internal<2>>, b: &Option<Internal<2>>| match (a, b) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                (a.inv_w - b.inv_w).abs() <= 1e-12 * b.inv_w.abs().max(1.0)
                    && (0..2).all(|j| {
                        (a.v_over_w[j] - b.v_over_w[j]).abs()
                            <= 1e-12 * b.v_over_w[j].abs().max(1.0)
                    })
            }
            _ => false,
        };
        if same(&got, &want) {
            return Ok(());
        }
        let is = |m: Internal<2>| same(&got, &Some(m));
        let mistakes = [
            (BEHIND, want.is_none() && got.is_some()),
            (
                TIMES_W,
                is(Internal {
                    v_over_w: v.map(|x| x * w),
                    inv_w: 1.0 / w,
                }),
            ),
            (
                W_NOT_INV,
                is(Internal {
                    v_over_w: v.map(|x| x / w),
                    inv_w: w,
                }),
            ),
        ];
        wrong(
            vec![format!("varyings v = {v:?}"), format!("w = {w}")],
            want,
            got,
            &mistakes,
        )
    }
}

#[test]
fn exercise_2_internal() -> Result<(), judge::Verdict> {
    exercise(
        &INTERNAL,
        (prop::array::uniform2(-10.0..10.0f64), w_values()),
        check_internal(rational::internal),
    )
}

/// A triangle's vertices as slide 25 makes them, by hand here (not by
/// exercise 2), with `w` ratios up to 10 across the triangle.
/// The varyings at the three vertices and their `w`.
type Vertices = ([[f64; 2]; 3], [f64; 3]);

fn vertices() -> impl Strategy<Value = Vertices> {
    (values(), prop::array::uniform3(0.5..5.0f64))
}

fn by_hand(v: [f64; 2], w: f64) -> Internal<2> {
    Internal {
        v_over_w: v.map(|x| x / w),
        inv_w: 1.0 / w,
    }
}

fn check_smooth(
    f: impl Fn([f64; 3], &[Internal<2>; 3]) -> [f32; 2],
) -> impl Fn(([f64; 3], Vertices)) -> Check {
    move |(l, (v, w))| {
        let internal = [0, 1, 2].map(|k| by_hand(v[k], w[k]));
        let inv_w = blend(l, |k| internal[k].inv_w);
        let over = |j: usize| blend(l, |k| internal[k].v_over_w[j]);
        let want: [f32; 2] = std::array::from_fn(|j| (over(j) / inv_w) as f32);
        let got = f(l, &internal);
        if close(got, want) {
            return Ok(());
        }
        let is = |m: [f32; 2]| close(got, m);
        let mistakes = [
            (NO_DIVIDE, is(std::array::from_fn(|j| over(j) as f32))),
            (
                BACK_TO_V,
                is(std::array::from_fn(|j| blend(l, |k| v[k][j]) as f32)),
            ),
            (
                TIMES_INV_W,
                is(std::array::from_fn(|j| (over(j) * inv_w) as f32)),
            ),
        ];
        wrong(
            vec![
                format!("window weights (λ0, λ1, λ2) = {l:?}"),
                format!("w at the vertices = {w:?}"),
                format!("varyings v at the vertices = {v:?}"),
                format!(
                    "so v/w = {:?} and 1/w = {:?}",
                    internal.map(|i| i.v_over_w),
                    internal.map(|i| i.inv_w)
                ),
            ],
            want,
            got,
            &mistakes,
        )
    }
}

#[test]
fn exercise_3_smooth() -> Result<(), judge::Verdict> {
    exercise(
        &SMOOTH,
        (weights(), vertices()),
        check_smooth(rational::smooth),
    )
}

/// An edge's two ends `(v, w)` and a value, between them three times in
/// four; one `w` in ten not positive.
fn edge_case() -> impl Strategy<Value = (f64, [(f64, f64); 2])> {
    let w = prop_oneof![9 => 0.2..20.0f64, 1 => -5.0..=0.0f64];
    let ends = [(-1.0..2.0f64, w.clone()), (-1.0..2.0f64, w)];
    (
        ends,
        0.0..1.0f64,
        prop_oneof![3 => Just(true), 1 => Just(false)],
    )
        .prop_map(|(ends, t, inside)| {
            let (va, vb) = (ends[0].0, ends[1].0);
            let v = if inside {
                va + t * (vb - va)
            } else {
                va.max(vb) + 0.01 + t
            };
            (v, ends)
        })
}

/// The surface value at window fraction `s` along the edge (slide 28).
fn smooth_along(s: f64, [(va, wa), (vb, wb)]: [(f64, f64); 2]) -> f64 {
    ((1.0 - s) * va / wa + s * vb / wb) / ((1.0 - s) / wa + s / wb)
}

fn check_window_fraction(
    f: impl Fn(f64, [(f64, f64); 2]) -> Option<f64>,
) -> impl Fn((f64, [(f64, f64); 2])) -> Check {
    move |(v, ends)| {
        let [(va, wa), (vb, wb)] = ends;
        if (va - vb).abs() < 1e-3 {
            return Err(judge::Fault::Skip); // an edge that barely changes
        }
        let exists = wa > 0.0 && wb > 0.0 && (va.min(vb)..=va.max(vb)).contains(&v);
        let got = f(v, ends);
        let input = vec![
            format!("the value v = {v}"),
            format!("end a: v_a = {va}, w_a = {wa}"),
            format!("end b: v_b = {vb}, w_b = {wb}"),
        ];
        let Some(s) = got else {
            return if exists {
                wrong(input, "a fraction in [0, 1]", "None", &[])
            } else {
                Ok(())
            };
        };
        if !exists {
            return wrong(input, "None", s, &[(OUTSIDE, true)]);
        }
        let shows = smooth_along(s, ends);
        if (0.0..=1.0).contains(&s) && (shows - v).abs() <= 1e-9 {
            return Ok(());
        }
        let is = |x: f64| (s - x).abs() <= 1e-9;
        let (da, db) = ((va - v) / wa, (vb - v) / wb);
        let (ea, eb) = ((va - v) * wa, (vb - v) * wb);
        wrong(
            input,
            format!("s with v(s) = {v}: {}", da / (da - db)),
            format!("{s}, where the surface shows {shows}"),
            &[
                (AFFINE_INVERSE, is((v - va) / (vb - va))),
                (WEIGHTED_BY_W, is(ea / (ea - eb))),
                (FROM_B, is(1.0 - da / (da - db))),
            ],
        )
    }
}

#[test]
fn exercise_4_window_fraction() -> Result<(), judge::Verdict> {
    exercise(
        &WINDOW_FRACTION,
        edge_case(),
        check_window_fraction(rational::window_fraction),
    )
}

/// The judge's own tests, run without the feature: each classic mistake,
/// planted in a solution, is caught and named (a mutation test of the
/// diagnosis). In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{first_wrong, named};

    /// A mistake fed to its exercise's check is found, and named.

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_1() {
        let cases = || (weights(), values());
        named(
            first_wrong(cases(), check_noperspective(|_, v| v[0].map(|x| x as f32))),
            FLAT,
        );
        named(
            first_wrong(
                cases(),
                check_noperspective(|_, v| {
                    std::array::from_fn(|j| ((v[0][j] + v[1][j] + v[2][j]) / 3.0) as f32)
                }),
            ),
            AVERAGED,
        );
        named(
            first_wrong(
                cases(),
                check_noperspective(|l, v| {
                    std::array::from_fn(|j| blend(l, |k| v[(k + 1) % 3][j]) as f32)
                }),
            ),
            ROTATED,
        );
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let cases = || (prop::array::uniform2(-10.0..10.0f64), w_values());
        let unguarded = |v: [f64; 2], w: f64| {
            Some(Internal {
                v_over_w: v.map(|x| x / w),
                inv_w: 1.0 / w,
            })
        };
        named(first_wrong(cases(), check_internal(unguarded)), BEHIND);
        let times = |v: [f64; 2], w: f64| {
            (w > 0.0 && w.is_finite()).then(|| Internal {
                v_over_w: v.map(|x| x * w),
                inv_w: 1.0 / w,
            })
        };
        named(first_wrong(cases(), check_internal(times)), TIMES_W);
        let kept_w = |v: [f64; 2], w: f64| {
            (w > 0.0 && w.is_finite()).then(|| Internal {
                v_over_w: v.map(|x| x / w),
                inv_w: w,
            })
        };
        named(first_wrong(cases(), check_internal(kept_w)), W_NOT_INV);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_3() {
        let cases = || (weights(), vertices());
        let no_divide = |l: [f64; 3], i: &[Internal<2>; 3]| {
            std::array::from_fn(|j| blend(l, |k| i[k].v_over_w[j]) as f32)
        };
        named(first_wrong(cases(), check_smooth(no_divide)), NO_DIVIDE);
        let back = |l: [f64; 3], i: &[Internal<2>; 3]| {
            std::array::from_fn(|j| blend(l, |k| i[k].v_over_w[j] / i[k].inv_w) as f32)
        };
        named(first_wrong(cases(), check_smooth(back)), BACK_TO_V);
        let times = |l: [f64; 3], i: &[Internal<2>; 3]| {
            std::array::from_fn(|j| {
                (blend(l, |k| i[k].v_over_w[j]) * blend(l, |k| i[k].inv_w)) as f32
            })
        };
        named(first_wrong(cases(), check_smooth(times)), TIMES_INV_W);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_4() {
        let guarded = |f: fn(f64, [(f64, f64); 2]) -> f64| {
            move |v: f64, ends: [(f64, f64); 2]| {
                rational::window_fraction(v, ends).map(|_| f(v, ends))
            }
        };
        let affine = guarded(|v, [(va, _), (vb, _)]| (v - va) / (vb - va));
        named(
            first_wrong(edge_case(), check_window_fraction(affine)),
            AFFINE_INVERSE,
        );
        let by_w =
            guarded(|v, [(va, wa), (vb, wb)]| (va - v) * wa / ((va - v) * wa - (vb - v) * wb));
        named(
            first_wrong(edge_case(), check_window_fraction(by_w)),
            WEIGHTED_BY_W,
        );
        let from_b = guarded(|v, ends| 1.0 - rational::window_fraction(v, ends).unwrap_or(0.0));
        named(
            first_wrong(edge_case(), check_window_fraction(from_b)),
            FROM_B,
        );
        let unguarded = |v: f64, [(va, wa), (vb, wb)]: [(f64, f64); 2]| {
            let (da, db) = ((va - v) / wa, (vb - v) / wb);
            Some(da / (da - db))
        };
        named(
            first_wrong(edge_case(), check_window_fraction(unguarded)),
            OUTSIDE,
        );
    }
}
