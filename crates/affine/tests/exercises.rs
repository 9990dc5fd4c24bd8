//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p affine --features exercise --test exercises` judges the student file;
//! without the feature the same tests judge the reference solution.

use affine::{AffineFunction2, AffineFunction3};
use glam::{DVec2, DVec3};
use judge::{Cases, Check, Mistake, Model, Verdict, cases, exercise, model, wrong, wrong_within};
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-9 times 1 + 100 (|a| + |b| (+ |c|)) for an interpolant, 1e-6 along a row: the value at points up to 100 away is a sum of terms up to 100 times the gradient, rounded by a few 1e-16 each, an f64 solve of a triangle no thinner than 1/sin = 100 loses a few digits more, and 40 steps of a row add 40 roundings of values up to a few thousand";

const NO_CONSTANT: Mistake = Mistake {
    name: "left out the constant term",
    why: "the gradient alone gives a linear function through the origin; the constant makes it take v0 at p0 (slide 13)",
};
const SWAPPED_AB: Mistake = Mistake {
    name: "swapped the x and y coefficients",
    why: "a multiplies x and b multiplies y: check it at the three points (slide 13)",
};
const COLLINEAR: Mistake = Mistake {
    name: "answered for points on one line",
    why: "three collinear points do not fix a plane over (x, y): there is no interpolant, so the answer is None (slide 13)",
};
const STEP_B: Mistake = Mistake {
    name: "stepped by b along the row",
    why: "one pixel to the right changes x by 1, so the value changes by a; b is the step down a column (slide 12)",
};
const OFF_BY_ONE: Mistake = Mistake {
    name: "started one pixel late",
    why: "out[0] is the value at start itself (slide 12)",
};
const NO_D: Mistake = Mistake {
    name: "left out the constant term d",
    why: "the four values fix a, b, c and d; without d the function is 0 at the origin (slide 14)",
};
const COPLANAR: Mistake = Mistake {
    name: "answered for four points in one plane",
    why: "they do not fix a function of x, y, z: the answer is None (slide 14)",
};

fn point2() -> impl Strategy<Value = DVec2> {
    (-100.0..100.0f64, -100.0..100.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}
fn point3() -> impl Strategy<Value = DVec3> {
    (-100.0..100.0f64, -100.0..100.0f64, -100.0..100.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Three points, one case in four collinear (the third on the line of the
/// first two), and values.
fn case_2d() -> impl Strategy<Value = ([DVec2; 3], [f64; 3])> {
    let points = prop_oneof![
        3 => [point2(), point2(), point2()],
        1 => (point2(), point2(), -2.0..2.0f64).prop_map(|(a, b, t)| [a, b, a + t * (b - a)]),
    ];
    (points, prop::array::uniform3(-10.0..10.0f64))
}

/// `1 / sin` of the smallest angle: how much rounding an interpolant of
/// the triangle may amplify; infinite for a line.
fn condition(p: [DVec2; 3]) -> f64 {
    let sines = (0..3).map(|k| {
        let (a, b) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
        a.perp_dot(b).abs() / (a.length() * b.length())
    });
    1.0 / sines.fold(f64::INFINITY, f64::min)
}

fn near(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale.max(1.0)
}

fn check_interpolant_2d(
    f: impl Fn([DVec2; 3], [f64; 3]) -> Option<AffineFunction2>,
) -> impl Fn(([DVec2; 3], [f64; 3])) -> Check {
    move |(p, v)| {
        // Collinear or not finite: no interpolant (NaN is not finite).
        let finite = v.iter().all(|x| x.is_finite()) && p.iter().all(|q| q.is_finite());
        let k = if finite { condition(p) } else { f64::INFINITY };
        if k.is_finite() && k > 100.0 {
            return Err(judge::Fault::Skip); // too thin to judge either way
        }
        let got = f(p, v);
        let input = vec![
            format!("points p0, p1, p2 = {:?}", p.map(|q| q.to_array())),
            format!("values v0, v1, v2 = {v:?}"),
        ];
        let Some(g) = got else {
            return if k.is_finite() {
                wrong(input, "an interpolant", "None", &[])
            } else {
                Ok(())
            };
        };
        if !k.is_finite() {
            return wrong(input, "None", g, &[(COLLINEAR, true)]);
        }
        let scale = 1.0 + 100.0 * (g.a.abs() + g.b.abs());
        let reproduces = |h: &AffineFunction2| (0..3).all(|j| near(h.eval(p[j]), v[j], scale));
        if reproduces(&g) {
            return Ok(());
        }
        let offsets = [0, 1, 2].map(|j| g.eval(p[j]) - v[j]);
        let swapped = AffineFunction2 {
            a: g.b,
            b: g.a,
            c: g.c,
        };
        wrong_within(
            CLOSE,
            input,
            format!(
                "a function with v(p_k) = v_k; yours gives {:?} there",
                p.map(|q| g.eval(q))
            ),
            g,
            &[
                (
                    NO_CONSTANT,
                    g.c == 0.0
                        && near(offsets[0], offsets[1], scale)
                        && near(offsets[1], offsets[2], scale),
                ),
                (SWAPPED_AB, reproduces(&swapped)),
            ],
        )
    }
}

type Case1 = ([DVec2; 3], [f64; 3]);

/// A right triangle, three collinear points, a repeated point, a NaN
/// value, a point at infinity; then any.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    let p = DVec2::new;
    let right = [p(0.0, 0.0), p(4.0, 0.0), p(0.0, 3.0)];
    cases(
        [
            (right, [1.0, 2.0, -3.0]),
            ([p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)], [1.0, 2.0, 3.0]),
            ([p(1.0, 2.0), p(1.0, 2.0), p(5.0, 0.0)], [1.0, 1.0, 2.0]),
            (right, [1.0, f64::NAN, 0.0]),
            (
                [p(0.0, 0.0), p(f64::INFINITY, 0.0), p(0.0, 3.0)],
                [1.0, 2.0, 3.0],
            ),
        ],
        case_2d(),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    vec![
        model(
            NO_CONSTANT,
            check_interpolant_2d(|p, v| {
                affine::interpolant_2d(p, v).map(|g| AffineFunction2 { c: 0.0, ..g })
            }),
        ),
        model(
            SWAPPED_AB,
            check_interpolant_2d(|p, v| {
                affine::interpolant_2d(p, v).map(|g| AffineFunction2 {
                    a: g.b,
                    b: g.a,
                    ..g
                })
            }),
        ),
        model(
            COLLINEAR,
            check_interpolant_2d(|p: [DVec2; 3], v: [f64; 3]| {
                affine::interpolant_2d(p, v).or_else(|| {
                    (v.iter().all(|x| x.is_finite()) && p.iter().all(|q| q.is_finite())).then_some(
                        AffineFunction2 {
                            a: 0.0,
                            b: 0.0,
                            c: v[0],
                        },
                    )
                })
            }),
        ),
    ]
}

#[test]
fn exercise_1_interpolant_2d() -> Result<(), Verdict> {
    exercise(
        judge::find(affine::EXERCISES, "interpolant_2d"),
        cases_1(),
        check_interpolant_2d(affine::interpolant_2d),
        &models_1(),
    )
}

fn case_row() -> impl Strategy<Value = (AffineFunction2, DVec2, usize)> {
    (
        prop::array::uniform3(-10.0..10.0f64).prop_map(|[a, b, c]| AffineFunction2 { a, b, c }),
        point2(),
        1..40usize,
    )
}

fn check_eval_row(
    f: impl Fn(&AffineFunction2, DVec2, &mut [f64]),
) -> impl Fn((AffineFunction2, DVec2, usize)) -> Check {
    move |(g, start, n)| {
        let mut got = vec![f64::NAN; n];
        f(&g, start, &mut got);
        let at = |k: f64| g.eval(start + DVec2::new(k, 0.0));
        let want: Vec<f64> = (0..n).map(|k| at(k as f64)).collect();
        let scale = 1000.0;
        let all = |h: &dyn Fn(usize) -> f64| (0..n).all(|k| near(got[k], h(k), scale));
        if all(&|k| want[k]) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            vec![
                format!("v(x, y) = {} x + {} y + {}", g.a, g.b, g.c),
                format!("start = {start}, {n} pixels"),
            ],
            &want,
            &got,
            &[
                (STEP_B, n > 1 && all(&|k| at(0.0) + k as f64 * g.b)),
                (OFF_BY_ONE, all(&|k| at(k as f64 + 1.0))),
            ],
        )
    }
}

type Case2 = (AffineFunction2, DVec2, usize);

/// A row of one pixel, of none, a constant function; then any.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    let f = AffineFunction2 {
        a: 0.5,
        b: -2.0,
        c: 3.0,
    };
    let constant = AffineFunction2 {
        a: 0.0,
        b: 0.0,
        ..f
    };
    let start = DVec2::new(10.5, 20.5);
    cases(
        [
            (f, start, 1),
            (f, start, 0),
            (f, start, 5),
            (constant, start, 4),
        ],
        case_row(),
    )
}

fn models_2() -> Vec<Model<'static, Case2>> {
    let by_b = |g: &AffineFunction2, start: DVec2, out: &mut [f64]| {
        for (k, o) in out.iter_mut().enumerate() {
            *o = g.eval(start) + k as f64 * g.b;
        }
    };
    let late = |g: &AffineFunction2, start: DVec2, out: &mut [f64]| {
        for (k, o) in out.iter_mut().enumerate() {
            *o = g.eval(start) + (k + 1) as f64 * g.a;
        }
    };
    vec![
        model(STEP_B, check_eval_row(by_b)),
        model(OFF_BY_ONE, check_eval_row(late)),
    ]
}

#[test]
fn exercise_2_eval_row() -> Result<(), Verdict> {
    exercise(
        judge::find(affine::EXERCISES, "eval_row"),
        cases_2(),
        check_eval_row(affine::eval_row),
        &models_2(),
    )
}

/// Four points, one case in four coplanar, and values.
fn case_3d() -> impl Strategy<Value = ([DVec3; 4], [f64; 4])> {
    let points = prop_oneof![
        3 => [point3(), point3(), point3(), point3()],
        1 => (point3(), point3(), point3(), -1.0..1.0f64, -1.0..1.0f64)
            .prop_map(|(a, b, c, s, t)| [a, b, c, a + s * (b - a) + t * (c - a)]),
    ];
    (points, prop::array::uniform4(-10.0..10.0f64))
}

/// The volume of the tetrahedron over the product of its edges from p0:
/// 0 for coplanar points.
fn shape(p: [DVec3; 4]) -> f64 {
    let (a, b, c) = (p[1] - p[0], p[2] - p[0], p[3] - p[0]);
    a.dot(b.cross(c)).abs() / (a.length() * b.length() * c.length())
}

fn check_interpolant_3d(
    f: impl Fn([DVec3; 4], [f64; 4]) -> Option<AffineFunction3>,
) -> impl Fn(([DVec3; 4], [f64; 4])) -> Check {
    move |(p, v)| {
        let finite = v.iter().all(|x| x.is_finite()) && p.iter().all(|q| q.is_finite());
        let s = shape(p);
        // Coplanar or not finite: no interpolant.
        let flat = s.is_nan() || s < 1e-12 || !finite;
        if !flat && s < 0.02 {
            return Err(judge::Fault::Skip); // too thin to judge either way
        }
        let got = f(p, v);
        let input = vec![
            format!("points p0..p3 = {:?}", p.map(|q| q.to_array())),
            format!("values v0..v3 = {v:?}"),
        ];
        let g = match (got, flat) {
            (None, true) => return Ok(()),
            (None, false) => return wrong(input, "an interpolant", "None", &[]),
            (Some(g), true) => return wrong(input, "None", g, &[(COPLANAR, true)]),
            (Some(g), false) => g,
        };
        let scale = 1.0 + 100.0 * (g.a.abs() + g.b.abs() + g.c.abs());
        let offsets = [0, 1, 2, 3].map(|j| g.eval(p[j]) - v[j]);
        if offsets.iter().all(|o| near(*o, 0.0, scale)) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            input,
            format!(
                "a function with v(p_k) = v_k; yours gives {:?} there",
                p.map(|q| g.eval(q))
            ),
            g,
            &[(
                NO_D,
                g.d == 0.0 && offsets.iter().all(|o| near(*o, offsets[0], scale)),
            )],
        )
    }
}

type Case3 = ([DVec3; 4], [f64; 4]);

/// The unit tetrahedron, four coplanar points, a NaN value; then any.
fn cases_3() -> Cases<impl Strategy<Value = Case3>> {
    let unit = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
    cases(
        [
            (unit, [1.0, 2.0, 3.0, 4.0]),
            (
                [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)],
                [1.0, 2.0, 3.0, 4.0],
            ),
            (unit, [1.0, 2.0, f64::NAN, 4.0]),
        ],
        case_3d(),
    )
}

fn models_3() -> Vec<Model<'static, Case3>> {
    let no_d = |p: [DVec3; 4], v: [f64; 4]| {
        affine::interpolant_3d(p, v).map(|g| AffineFunction3 { d: 0.0, ..g })
    };
    let always = |p: [DVec3; 4], v: [f64; 4]| {
        let finite = v.iter().all(|x| x.is_finite()) && p.iter().all(|q| q.is_finite());
        affine::interpolant_3d(p, v).or(finite.then_some(AffineFunction3 {
            a: 0.0,
            b: 0.0,
            c: 0.0,
            d: v[0],
        }))
    };
    vec![
        model(NO_D, check_interpolant_3d(no_d)),
        model(COPLANAR, check_interpolant_3d(always)),
    ]
}

#[test]
fn exercise_3_interpolant_3d() -> Result<(), Verdict> {
    exercise(
        judge::find(affine::EXERCISES, "interpolant_3d"),
        cases_3(),
        check_interpolant_3d(affine::interpolant_3d),
        &models_3(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, and breaking one clause of a task alone is
/// caught. In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{assert_each_named, first_wrong};

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
        assert_each_named(&cases_3(), &models_3());
    }

    #[test]
    fn breaking_one_clause_of_a_task_is_caught() {
        // Exercise 1 accepting a NaN value (its points are fine).
        let nan = |p: [DVec2; 3], v: [f64; 3]| {
            affine::interpolant_2d(p, v.map(|x| if x.is_nan() { 0.0 } else { x }))
        };
        assert!(first_wrong(&cases_1(), check_interpolant_2d(nan)).is_some());
        // Exercise 3 accepting a NaN value.
        let nan3 = |p: [DVec3; 4], v: [f64; 4]| {
            affine::interpolant_3d(p, v.map(|x| if x.is_nan() { 0.0 } else { x }))
        };
        assert!(first_wrong(&cases_3(), check_interpolant_3d(nan3)).is_some());
    }
}
