//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p barycentric --features exercise` judges the student
//! file; without the feature the same tests judge the reference solution.

use affine::AffineFunction2;
use glam::{DVec2, DVec3};
use judge::{Check, Exercise, Fault, Mistake, Verdict, exercise, wrong};
use proptest::prelude::*;

const FUNCTIONS: Exercise = Exercise {
    krate: "barycentric",
    number: 1,
    function: "barycentric_functions",
    slides: "12-13",
};
const TOP_LEFT: Exercise = Exercise {
    krate: "barycentric",
    number: 2,
    function: "is_top_left",
    slides: "12 (and SCENES.md, coverage)",
};
const THREE_D: Exercise = Exercise {
    krate: "barycentric",
    number: 3,
    function: "barycentric_3d",
    slides: "14-17",
};

const RAW_EDGES: Mistake = Mistake {
    name: "returned the edge functions without dividing by twice the area",
    why: "an edge function is 0 on its edge but 2A, not 1, at the opposite vertex (slide 13)",
};
const WRONG_EDGE: Mistake = Mistake {
    name: "built λ_k from the wrong edge",
    why: "λ_k must vanish on the edge opposite p_k, the one through p_{k+1} and p_{k+2} (slide 13)",
};
const COLLINEAR: Mistake = Mistake {
    name: "answered for a triangle of collinear points",
    why: "its area is 0 and nothing can be 1 at one vertex and 0 on the line through the others: None (slide 13)",
};
const Y_DOWN: Mistake = Mistake {
    name: "used the rule of a y-down window",
    why: "window y grows upward here (SCENES.md): a top edge has the triangle below it and runs right to left",
};
const BOTH_OWN_HORIZONTAL: Mistake = Mistake {
    name: "gave a horizontal edge to both triangles that share it",
    why: "with q.y <= p.y for 'left', both directions of a horizontal edge count; only the top one may",
};
const ONLY_LEFT: Mistake = Mistake {
    name: "forgot top edges",
    why: "a centre on a horizontal shared edge then belongs to neither triangle: a one-pixel crack",
};
const UNSIGNED: Mistake = Mistake {
    name: "measured the areas without their sign",
    why: "outside the triangle a weight is negative; |n × ..| loses that, and the weights stop adding up to 1 (slide 15)",
};
const NOT_NORMALIZED: Mistake = Mistake {
    name: "forgot to divide by the whole area n · n",
    why: "each λ_k is a ratio of areas, so the three add up to 1 (slide 15)",
};

fn point2() -> impl Strategy<Value = DVec2> {
    (-100.0..100.0f64, -100.0..100.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

/// A triangle, one case in four collinear.
fn triangle() -> impl Strategy<Value = [DVec2; 3]> {
    prop_oneof![
        3 => [point2(), point2(), point2()],
        1 => (point2(), point2(), -2.0..2.0f64).prop_map(|(a, b, t)| [a, b, a + t * (b - a)]),
    ]
}

fn area2(p: [DVec2; 3]) -> f64 {
    (p[1] - p[0]).perp_dot(p[2] - p[0])
}

/// How thin: `2A` over the product of two sides (0 for a line).
fn thinness(p: [DVec2; 3]) -> f64 {
    area2(p).abs() / ((p[1] - p[0]).length() * (p[2] - p[0]).length()).max(1e-300)
}

fn check_functions(
    f: impl Fn([DVec2; 3]) -> Option<[AffineFunction2; 3]>,
) -> impl Fn([DVec2; 3]) -> Check {
    move |p| {
        let thin = thinness(p);
        let flat = thin < 1e-12;
        if !flat && thin < 0.01 {
            return Err(Fault::Skip); // a sliver: too thin to judge either way
        }
        let input = vec![format!(
            "triangle p0, p1, p2 = {:?}",
            p.map(|q| q.to_array())
        )];
        let l = match (f(p), flat) {
            (None, true) => return Ok(()),
            (None, false) => return wrong(input, "three functions", "None", &[]),
            (Some(l), true) => return wrong(input, "None", l, &[(COLLINEAR, true)]),
            (Some(l), false) => l,
        };
        let table = |s: f64| l.map(|lk| p.map(|q| lk.eval(q) / s));
        let is_table = |t: [[f64; 3]; 3], want: [[f64; 3]; 3]| {
            (0..3).all(|k| (0..3).all(|m| (t[k][m] - want[k][m]).abs() <= 1e-9))
        };
        let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        if is_table(table(1.0), identity) {
            return Ok(());
        }
        let shifted = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let shifted_back = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];
        wrong(
            input,
            "λ_k(p_m) = 1 if k = m, else 0",
            format!("λ_k(p_m) = {:?}", table(1.0)),
            &[
                (
                    RAW_EDGES,
                    is_table(table(area2(p)), identity) || is_table(table(-area2(p)), identity),
                ),
                (
                    WRONG_EDGE,
                    is_table(table(1.0), shifted) || is_table(table(1.0), shifted_back),
                ),
            ],
        )
    }
}

#[test]
fn exercise_1_barycentric_functions() -> Result<(), Verdict> {
    exercise(
        &FUNCTIONS,
        triangle(),
        check_functions(barycentric::barycentric_functions),
    )
}

/// A directed edge on a small integer grid, so that horizontal and
/// vertical edges come often.
fn edge() -> impl Strategy<Value = (DVec2, DVec2)> {
    let p = (-3..=3i32, -3..=3i32).prop_map(|(x, y)| DVec2::new(x as f64, y as f64));
    (p.clone(), p).prop_filter("an edge has two ends", |(a, b)| a != b)
}

fn check_top_left(f: impl Fn(DVec2, DVec2) -> bool) -> impl Fn((DVec2, DVec2)) -> Check {
    move |(p, q)| {
        let top = p.y == q.y && q.x < p.x;
        let left = q.y < p.y;
        let want = top || left;
        let got = f(p, q);
        if got == want {
            return Ok(());
        }
        let horizontal = p.y == q.y;
        wrong(
            vec![
                format!("the edge p -> q of a counter-clockwise triangle, p = {p}, q = {q}"),
                format!("its inside is on its left; window y grows upward"),
            ],
            want,
            got,
            &[
                (BOTH_OWN_HORIZONTAL, horizontal && got && q.x > p.x),
                (ONLY_LEFT, horizontal && !got),
                (Y_DOWN, !horizontal),
            ],
        )
    }
}

#[test]
fn exercise_2_is_top_left() -> Result<(), Verdict> {
    exercise(&TOP_LEFT, edge(), check_top_left(barycentric::is_top_left))
}

/// A 3D triangle, not a sliver, and a point on its plane with weights
/// that are often negative (outside the triangle).
fn case_3d() -> impl Strategy<Value = ([DVec3; 3], [f64; 3])> {
    let point =
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z));
    let triangle = [point.clone(), point.clone(), point].prop_filter("not a sliver", |p| {
        let (a, b) = (p[1] - p[0], p[2] - p[0]);
        a.cross(b).length() > 0.05 * a.length() * b.length()
    });
    let weights = (-1.0..2.0f64, -1.0..2.0f64).prop_map(|(a, b)| [1.0 - a - b, a, b]);
    (triangle, weights)
}

fn check_3d(
    f: impl Fn([DVec3; 3], DVec3) -> Option<[f64; 3]>,
) -> impl Fn(([DVec3; 3], [f64; 3])) -> Check {
    move |(t, l)| {
        let p = l[0] * t[0] + l[1] * t[1] + l[2] * t[2];
        let input = vec![
            format!("triangle p0, p1, p2 = {:?}", t.map(|q| q.to_array())),
            format!("point p = {:?} (on its plane)", p.to_array()),
        ];
        let Some(got) = f(t, p) else {
            return wrong(input, l, "None", &[]);
        };
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-9);
        if close(got, l) {
            return Ok(());
        }
        let sum = l.map(f64::abs).iter().sum::<f64>();
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        wrong(
            input,
            l,
            got,
            &[
                (
                    UNSIGNED,
                    close(got, l.map(f64::abs)) && l.iter().any(|x| *x < 0.0),
                ),
                (
                    NOT_NORMALIZED,
                    close(got.map(|x| x / n.dot(n)), l) || close(got.map(|x| x / n.length()), l),
                ),
                (
                    UNSIGNED,
                    sum > 1.0 + 1e-6 && close(got.map(|x| x / sum), l.map(|x| x.abs() / sum)),
                ),
            ],
        )
    }
}

#[test]
fn exercise_3_barycentric_3d() -> Result<(), Verdict> {
    exercise(&THREE_D, case_3d(), check_3d(barycentric::barycentric_3d))
}

/// The judge's own tests, run without the feature: each classic mistake,
/// planted in a solution, is caught and named (a mutation test of the
/// diagnosis). In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{first_wrong, named};

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_1() {
        let raw = |p: [DVec2; 3]| {
            (thinness(p) >= 1e-12)
                .then(|| [0, 1, 2].map(|k| AffineFunction2::edge(p[(k + 1) % 3], p[(k + 2) % 3])))
        };
        named(first_wrong(triangle(), check_functions(raw)), RAW_EDGES);
        let shifted =
            |p: [DVec2; 3]| barycentric::barycentric_functions(p).map(|l| [l[1], l[2], l[0]]);
        named(
            first_wrong(triangle(), check_functions(shifted)),
            WRONG_EDGE,
        );
        let always = |p: [DVec2; 3]| {
            let zero = AffineFunction2 {
                a: 0.0,
                b: 0.0,
                c: 0.0,
            };
            Some(barycentric::barycentric_functions(p).unwrap_or([zero; 3]))
        };
        named(first_wrong(triangle(), check_functions(always)), COLLINEAR);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let y_down = |p: DVec2, q: DVec2| (p.y == q.y && q.x > p.x) || q.y > p.y;
        named(first_wrong(edge(), check_top_left(y_down)), Y_DOWN);
        let both = |p: DVec2, q: DVec2| (p.y == q.y && q.x < p.x) || q.y <= p.y;
        named(
            first_wrong(edge(), check_top_left(both)),
            BOTH_OWN_HORIZONTAL,
        );
        let only_left = |p: DVec2, q: DVec2| q.y < p.y;
        named(first_wrong(edge(), check_top_left(only_left)), ONLY_LEFT);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_3() {
        let unsigned = |t: [DVec3; 3], p: DVec3| {
            let n = (t[1] - t[0]).cross(t[2] - t[0]);
            let area = |a: DVec3, b: DVec3| (a - p).cross(b - p).length() / n.length();
            Some([area(t[1], t[2]), area(t[2], t[0]), area(t[0], t[1])])
        };
        named(first_wrong(case_3d(), check_3d(unsigned)), UNSIGNED);
        let raw = |t: [DVec3; 3], p: DVec3| {
            let n = (t[1] - t[0]).cross(t[2] - t[0]);
            let area = |a: DVec3, b: DVec3| n.dot((a - p).cross(b - p));
            Some([area(t[1], t[2]), area(t[2], t[0]), area(t[0], t[1])])
        };
        named(first_wrong(case_3d(), check_3d(raw)), NOT_NORMALIZED);
    }
}
