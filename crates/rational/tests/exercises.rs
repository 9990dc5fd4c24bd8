//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each
//! one is checked for, and a test per mistake that the judge names it.
//! `cargo test -p rational --features exercise --test exercises` judges the student file;
//! without the feature the same tests judge the reference solution.

use judge::{Cases, Check, Mistake, Model, cases, exercise, model, wrong, wrong_within};
use proptest::prelude::*;
use rational::Internal;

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
const NOT_FINITE: Mistake = Mistake {
    name: "accepted an input that is not a finite number",
    why: "NaN or infinity is no value and no position: the task says None unless every input is finite",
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
    why: "Σ λ v/w is v/w at the pixel, not v; the last step is v = (v/w) / (1/w) (slide 29)",
};
const BACK_TO_V: Mistake = Mistake {
    name: "turned each vertex back into v before blending",
    why: "blending the vertices' v with window weights is noperspective again (slide 7); blend v/w and 1/w, then divide",
};
const TIMES_INV_W: Mistake = Mistake {
    name: "multiplied by the blended 1/w instead of dividing by it",
    why: "v = (v/w) / (1/w) (slide 29)",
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
const END_BEHIND: Mistake = Mistake {
    name: "answered for an edge with an end at or behind the eye",
    why: "w <= 0 is no point on the screen: OpenGL clips such an end first (slide 24), so None",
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

/// How close two f32 answers must be, and why.
const CLOSE: &str = "5e-5 in each varying: an f32 result of size up to 10 rounds by up to 10 x 2^-24 = 6e-7, and blending in f32 instead of f64 adds a few times that";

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
        wrong_within(
            CLOSE,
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

type Case1 = ([f64; 3], [[f64; 2]; 3]);

/// At a vertex (its value, exactly), at the centroid, then any weights.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    let v = [[1.0, -2.0], [4.0, 0.5], [-3.0, 8.0]];
    cases(
        [
            ([1.0, 0.0, 0.0], v),
            ([0.0, 0.0, 1.0], v),
            ([1.0 / 3.0; 3], v),
        ],
        (weights(), values()),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    vec![
        model(FLAT, check_noperspective(|_, v| v[0].map(|x| x as f32))),
        model(
            AVERAGED,
            check_noperspective(|_, v| {
                std::array::from_fn(|j| ((v[0][j] + v[1][j] + v[2][j]) / 3.0) as f32)
            }),
        ),
        model(
            ROTATED,
            check_noperspective(|l, v| {
                std::array::from_fn(|j| blend(l, |k| v[(k + 1) % 3][j]) as f32)
            }),
        ),
    ]
}

#[test]
fn exercise_1_noperspective() -> Result<(), judge::Verdict> {
    exercise(
        judge::find(rational::EXERCISES, "noperspective"),
        cases_1(),
        check_noperspective(rational::noperspective),
        &models_1(),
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
        let finite = w.is_finite() && v.iter().all(|x| x.is_finite());
        let want = (w > 0.0 && finite).then(|| Internal {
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
            (BEHIND, !(w > 0.0 && w.is_finite()) && got.is_some()),
            (NOT_FINITE, !finite && got.is_some()),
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

type Case2 = ([f64; 2], f64);

/// Each clause of the task: `w` positive, zero, negative zero, negative,
/// infinite, NaN; a varying infinite or NaN with a good `w`.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    let v = [2.0, -3.0];
    cases(
        [
            (v, 4.0),
            (v, 0.0),
            (v, -0.0),
            (v, -2.0),
            (v, f64::INFINITY),
            (v, f64::NAN),
            ([f64::NAN, 1.0], 2.0),
            ([1.0, f64::INFINITY], 2.0),
            ([f64::NEG_INFINITY, 1.0], 2.0),
        ],
        (prop::array::uniform2(-10.0..10.0f64), w_values()),
    )
}

fn models_2() -> Vec<Model<'static, Case2>> {
    vec![
        model(
            BEHIND,
            check_internal(|v, w| v.iter().all(|x| x.is_finite()).then(|| by_hand(v, w))),
        ),
        model(
            NOT_FINITE,
            check_internal(|v, w| (w > 0.0 && w.is_finite()).then(|| by_hand(v, w))),
        ),
        model(
            TIMES_W,
            check_internal(|v, w| {
                rational::internal(v, w).map(|_| Internal {
                    v_over_w: v.map(|x| x * w),
                    inv_w: 1.0 / w,
                })
            }),
        ),
        model(
            W_NOT_INV,
            check_internal(|v, w| {
                rational::internal(v, w).map(|_| Internal {
                    v_over_w: v.map(|x| x / w),
                    inv_w: w,
                })
            }),
        ),
    ]
}

#[test]
fn exercise_2_internal() -> Result<(), judge::Verdict> {
    exercise(
        judge::find(rational::EXERCISES, "internal"),
        cases_2(),
        check_internal(rational::internal),
        &models_2(),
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
        wrong_within(
            CLOSE,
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

type Case3 = ([f64; 3], Vertices);

/// At a vertex; every `w` equal (where smooth is noperspective); a `w`
/// ratio of 10; then any.
fn cases_3() -> Cases<impl Strategy<Value = Case3>> {
    let v = [[1.0, -2.0], [4.0, 0.5], [-3.0, 8.0]];
    cases(
        [
            ([0.0, 1.0, 0.0], (v, [1.0, 2.0, 4.0])),
            ([0.2, 0.3, 0.5], (v, [2.0, 2.0, 2.0])),
            ([0.5, 0.5, 0.0], (v, [0.5, 5.0, 1.0])),
        ],
        (weights(), vertices()),
    )
}

fn models_3() -> Vec<Model<'static, Case3>> {
    let no_divide = |l: [f64; 3], i: &[Internal<2>; 3]| {
        std::array::from_fn(|j| blend(l, |k| i[k].v_over_w[j]) as f32)
    };
    let back = |l: [f64; 3], i: &[Internal<2>; 3]| {
        std::array::from_fn(|j| blend(l, |k| i[k].v_over_w[j] / i[k].inv_w) as f32)
    };
    let times = |l: [f64; 3], i: &[Internal<2>; 3]| {
        std::array::from_fn(|j| (blend(l, |k| i[k].v_over_w[j]) * blend(l, |k| i[k].inv_w)) as f32)
    };
    vec![
        model(NO_DIVIDE, check_smooth(no_divide)),
        model(BACK_TO_V, check_smooth(back)),
        model(TIMES_INV_W, check_smooth(times)),
    ]
}

#[test]
fn exercise_3_smooth() -> Result<(), judge::Verdict> {
    exercise(
        judge::find(rational::EXERCISES, "smooth"),
        cases_3(),
        check_smooth(rational::smooth),
        &models_3(),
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
        if va != vb && (va - vb).abs() < 1e-3 {
            return Err(judge::Fault::Skip); // an edge that barely changes
        }
        let finite = [v, va, wa, vb, wb].iter().all(|x| x.is_finite());
        let in_front = wa > 0.0 && wb > 0.0;
        let between = va != vb && (va.min(vb)..=va.max(vb)).contains(&v);
        let exists = finite && in_front && between;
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
            let mistakes = [
                (NOT_FINITE, !finite),
                (END_BEHIND, finite && !in_front),
                (OUTSIDE, finite && in_front && !between),
            ];
            return wrong(input, "None", s, &mistakes);
        }
        let shows = smooth_along(s, ends);
        if (0.0..=1.0).contains(&s) && (shows - v).abs() <= 1e-9 {
            return Ok(());
        }
        let is = |x: f64| (s - x).abs() <= 1e-9;
        let (da, db) = ((va - v) / wa, (vb - v) / wb);
        let (ea, eb) = ((va - v) * wa, (vb - v) * wb);
        wrong_within(
            "1e-9 in the value the surface shows at s: s = d_a / (d_a - d_b) rounds by a few 1e-16, and v(s) moves by that times the edge's slope",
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

type Case4 = (f64, [(f64, f64); 2]);

/// Each clause: the ends themselves (s = 0 and 1), an edge whose value
/// does not change, `w` zero or negative at either end, non-finite
/// inputs, a value outside the edge's range; then any.
fn cases_4() -> Cases<impl Strategy<Value = Case4>> {
    let ends = [(0.0, 1.0), (1.0, 4.0)];
    cases(
        [
            (0.25, ends),
            (0.0, ends),
            (1.0, ends),
            (0.5, [(0.5, 1.0), (0.5, 3.0)]),
            (0.5, [(0.0, 0.0), (1.0, 4.0)]),
            (0.5, [(0.0, 1.0), (1.0, -2.0)]),
            (f64::NAN, ends),
            (0.5, [(0.0, f64::INFINITY), (1.0, 4.0)]),
            (0.5, [(0.0, 1.0), (1.0, f64::INFINITY)]),
            (0.5, [(0.0, 1.0), (f64::NAN, 4.0)]),
            (1.5, ends),
            (-0.5, ends),
        ],
        edge_case(),
    )
}

/// `f`, but `None` wherever the reference says so.
fn guarded(f: fn(f64, [(f64, f64); 2]) -> f64) -> impl Fn(f64, [(f64, f64); 2]) -> Option<f64> {
    move |v, ends| rational::window_fraction(v, ends).map(|_| f(v, ends))
}

/// The crossing `d_a / (d_a - d_b)`, where `keep` says so only.
fn crossing_if(
    keep: impl Fn(f64, [(f64, f64); 2]) -> bool,
) -> impl Fn(f64, [(f64, f64); 2]) -> Option<f64> {
    move |v, ends @ [(va, wa), (vb, wb)]| {
        let (da, db) = ((va - v) / wa, (vb - v) / wb);
        keep(v, ends).then(|| da / (da - db))
    }
}

fn finite(v: f64, e: [(f64, f64); 2]) -> bool {
    [v, e[0].0, e[0].1, e[1].0, e[1].1]
        .iter()
        .all(|x| x.is_finite())
}

fn in_front(e: [(f64, f64); 2]) -> bool {
    e[0].1 > 0.0 && e[1].1 > 0.0
}

fn between(v: f64, [(va, _), (vb, _)]: [(f64, f64); 2]) -> bool {
    va != vb && (va.min(vb)..=va.max(vb)).contains(&v)
}

fn models_4() -> Vec<Model<'static, Case4>> {
    vec![
        model(
            AFFINE_INVERSE,
            check_window_fraction(guarded(|v, [(va, _), (vb, _)]| (v - va) / (vb - va))),
        ),
        model(
            WEIGHTED_BY_W,
            check_window_fraction(guarded(|v, [(va, wa), (vb, wb)]| {
                (va - v) * wa / ((va - v) * wa - (vb - v) * wb)
            })),
        ),
        model(
            FROM_B,
            check_window_fraction(guarded(|v, ends| {
                1.0 - rational::window_fraction(v, ends).unwrap_or(0.0)
            })),
        ),
        model(
            NOT_FINITE,
            check_window_fraction(crossing_if(|v, e| in_front(e) && between(v, e))),
        ),
        model(
            END_BEHIND,
            check_window_fraction(crossing_if(|v, e| finite(v, e) && between(v, e))),
        ),
        model(
            OUTSIDE,
            check_window_fraction(crossing_if(|v, e| {
                finite(v, e) && in_front(e) && e[0].0 != e[1].0
            })),
        ),
    ]
}

#[test]
fn exercise_4_window_fraction() -> Result<(), judge::Verdict> {
    exercise(
        judge::find(rational::EXERCISES, "window_fraction"),
        cases_4(),
        check_window_fraction(rational::window_fraction),
        &models_4(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, a near miss is not given its name, and
/// breaking one clause of a task alone is caught (mutation tests of the
/// judge). In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{assert_each_named, assert_not_named, first_wrong};

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
        assert_each_named(&cases_3(), &models_3());
        assert_each_named(&cases_4(), &models_4());
    }

    #[test]
    fn a_near_miss_is_not_given_the_name() {
        // Divides by the blended 1/w where the first weight is large only:
        // on the other cases its answer is no divide's, not on these.
        let half = |l: [f64; 3], i: &[Internal<2>; 3]| -> [f32; 2] {
            let inv_w = blend(l, |k| i[k].inv_w);
            std::array::from_fn(|j| {
                let over = blend(l, |k| i[k].v_over_w[j]);
                (if l[0] > 0.3 { over / inv_w } else { over }) as f32
            })
        };
        assert_not_named(&cases_3(), check_smooth(half), &models_3(), NO_DIVIDE);
        // Refuses a negative w but not w = 0: wrong at w = 0 as accepting
        // every w is, right at w = -2 and at infinity.
        let zero_ok = |v: [f64; 2], w: f64| {
            (w >= 0.0 && w.is_finite() && v.iter().all(|x| x.is_finite())).then(|| by_hand(v, w))
        };
        assert_not_named(&cases_2(), check_internal(zero_ok), &models_2(), BEHIND);
    }

    #[test]
    fn breaking_one_clause_of_a_task_is_caught() {
        // Exercise 2: a NaN varying accepted, nothing else changed.
        let nan_ok = |v: [f64; 2], w: f64| {
            (w > 0.0 && w.is_finite() && v.iter().all(|x| !x.is_infinite())).then(|| by_hand(v, w))
        };
        assert!(first_wrong(&cases_2(), check_internal(nan_ok)).is_some());
        // Exercise 2: w = -0.0 accepted (it compares equal to 0, not below it).
        let neg_zero = |v: [f64; 2], w: f64| {
            (w == 0.0 && w.is_sign_negative() || rational::internal(v, w).is_some())
                .then(|| by_hand(v, w))
        };
        assert!(first_wrong(&cases_2(), check_internal(neg_zero)).is_some());
        // Exercise 4: an edge whose value does not change answered.
        let flat = |v: f64, e: [(f64, f64); 2]| {
            if e[0].0 == e[1].0 {
                Some(0.5)
            } else {
                rational::window_fraction(v, e)
            }
        };
        assert!(first_wrong(&cases_4(), check_window_fraction(flat)).is_some());
        // Exercise 4: an end with w = 0 accepted.
        let w_zero = |v: f64, e: [(f64, f64); 2]| {
            if e[0].1 == 0.0 {
                Some(0.5)
            } else {
                rational::window_fraction(v, e)
            }
        };
        assert!(first_wrong(&cases_4(), check_window_fraction(w_zero)).is_some());
    }
}
