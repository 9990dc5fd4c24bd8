//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p affine --features exercise` judges the student file;
//! without the feature the same tests judge the reference solution.

use affine::{AffineFunction2, AffineFunction3};
use glam::{DVec2, DVec3};
use judge::{Check, Exercise, Mistake, Verdict, exercise, wrong};
use proptest::prelude::*;

const INTERPOLANT_2D: Exercise = Exercise {
    krate: "affine",
    number: 1,
    function: "interpolant_2d",
    slides: "10-13",
};
const EVAL_ROW: Exercise = Exercise {
    krate: "affine",
    number: 2,
    function: "eval_row",
    slides: "11-12",
};
const INTERPOLANT_3D: Exercise = Exercise {
    krate: "affine",
    number: 3,
    function: "interpolant_3d",
    slides: "14",
};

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
        let k = condition(p);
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
        wrong(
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

#[test]
fn exercise_1_interpolant_2d() -> Result<(), Verdict> {
    exercise(
        &INTERPOLANT_2D,
        case_2d(),
        check_interpolant_2d(affine::interpolant_2d),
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
        wrong(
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

#[test]
fn exercise_2_eval_row() -> Result<(), Verdict> {
    exercise(&EVAL_ROW, case_row(), check_eval_row(affine::eval_row))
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
        let s = shape(p);
        let flat = s < 1e-12;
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
        wrong(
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

#[test]
fn exercise_3_interpolant_3d() -> Result<(), Verdict> {
    exercise(
        &INTERPOLANT_3D,
        case_3d(),
        check_interpolant_3d(affine::interpolant_3d),
    )
}

/// The judge's own tests, run without the feature: each classic mistake,
/// planted in a solution, is caught and named (a mutation test of the
/// diagnosis). In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{first_wrong, named};

    /// The reference, then `edit` applied to its answer (a planted mistake).
    fn planted_2d(
        edit: impl Fn(AffineFunction2, [DVec2; 3]) -> Option<AffineFunction2>,
    ) -> impl Fn([DVec2; 3], [f64; 3]) -> Option<AffineFunction2> {
        move |p, v| match affine::interpolant_2d(p, v) {
            Some(g) => edit(g, p),
            None => edit(
                AffineFunction2 {
                    a: 0.0,
                    b: 0.0,
                    c: v[0],
                },
                p,
            ),
        }
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_1() {
        let good = |g: AffineFunction2, p: [DVec2; 3]| condition(p).is_finite().then_some(g);
        let no_c = planted_2d(move |g, p| good(g, p).map(|g| AffineFunction2 { c: 0.0, ..g }));
        named(
            first_wrong(case_2d(), check_interpolant_2d(no_c)),
            NO_CONSTANT,
        );
        let swapped = planted_2d(move |g, p| {
            good(g, p).map(|g| AffineFunction2 {
                a: g.b,
                b: g.a,
                ..g
            })
        });
        named(
            first_wrong(case_2d(), check_interpolant_2d(swapped)),
            SWAPPED_AB,
        );
        let always = planted_2d(|g, _| Some(g));
        named(
            first_wrong(case_2d(), check_interpolant_2d(always)),
            COLLINEAR,
        );
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let by_b = |g: &AffineFunction2, start: DVec2, out: &mut [f64]| {
            for (k, o) in out.iter_mut().enumerate() {
                *o = g.eval(start) + k as f64 * g.b;
            }
        };
        named(first_wrong(case_row(), check_eval_row(by_b)), STEP_B);
        let late = |g: &AffineFunction2, start: DVec2, out: &mut [f64]| {
            for (k, o) in out.iter_mut().enumerate() {
                *o = g.eval(start) + (k + 1) as f64 * g.a;
            }
        };
        named(first_wrong(case_row(), check_eval_row(late)), OFF_BY_ONE);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_3() {
        let no_d = |p: [DVec3; 4], v: [f64; 4]| {
            affine::interpolant_3d(p, v).map(|g| AffineFunction3 { d: 0.0, ..g })
        };
        named(first_wrong(case_3d(), check_interpolant_3d(no_d)), NO_D);
        let always = |p: [DVec3; 4], v: [f64; 4]| {
            Some(affine::interpolant_3d(p, v).unwrap_or(AffineFunction3 {
                a: 0.0,
                b: 0.0,
                c: 0.0,
                d: v[0],
            }))
        };
        named(
            first_wrong(case_3d(), check_interpolant_3d(always)),
            COPLANAR,
        );
    }
}
