//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p barycentric --features exercise --test exercises` judges the student
//! file; without the feature the same tests judge the reference solution.

use affine::AffineFunction2;
use glam::{DVec2, DVec3};
use judge::{
    Cases, Check, Fault, Mistake, Model, Verdict, cases, exercise, model, wrong, wrong_within,
};
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-9 in each weight: weights of size up to a few, from an f64 solve of a triangle no thinner than the cases allow (sides within 100, no sliver), round by well under 1e-12";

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
const PROJECTED: Mistake = Mistake {
    name: "measured the areas in the xy plane",
    why: "a triangle in 3D need not face z: a vertical one has no area there at all; measure along its own normal n (slides 15-17)",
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
        // Collinear, or not finite: no functions.
        let flat = thin.is_nan() || thin < 1e-12 || !p.iter().all(|q| q.is_finite());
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
        wrong_within(
            CLOSE,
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

type Case1 = [DVec2; 3];

/// A right triangle, a clockwise one, three collinear points, a repeated
/// vertex, a vertex at NaN and at infinity; then any.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    let p = |x, y| DVec2::new(x, y);
    cases(
        [
            [p(0.0, 0.0), p(4.0, 0.0), p(0.0, 3.0)],
            [p(0.0, 0.0), p(0.0, 3.0), p(4.0, 0.0)],
            [p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)],
            [p(1.0, 2.0), p(1.0, 2.0), p(5.0, 0.0)],
            [p(f64::NAN, 0.0), p(4.0, 0.0), p(0.0, 3.0)],
            [p(0.0, 0.0), p(4.0, f64::INFINITY), p(0.0, 3.0)],
        ],
        triangle(),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    let raw = |p: [DVec2; 3]| {
        barycentric::barycentric_functions(p)
            .map(|_| [0, 1, 2].map(|k| AffineFunction2::edge(p[(k + 1) % 3], p[(k + 2) % 3])))
    };
    let shifted = |p: [DVec2; 3]| barycentric::barycentric_functions(p).map(|l| [l[1], l[2], l[0]]);
    let always = |p: [DVec2; 3]| {
        let zero = AffineFunction2 {
            a: 0.0,
            b: 0.0,
            c: 0.0,
        };
        Some(barycentric::barycentric_functions(p).unwrap_or([zero; 3]))
    };
    vec![
        model(RAW_EDGES, check_functions(raw)),
        model(WRONG_EDGE, check_functions(shifted)),
        model(COLLINEAR, check_functions(always)),
    ]
}

#[test]
fn exercise_1_barycentric_functions() -> Result<(), Verdict> {
    exercise(
        judge::find(barycentric::EXERCISES, "barycentric_functions"),
        cases_1(),
        check_functions(barycentric::barycentric_functions),
        &models_1(),
    )
}

/// A directed edge on a small integer grid, so that horizontal and
/// vertical edges come often.
fn edge() -> impl Strategy<Value = (DVec2, DVec2)> {
    let p = (-3..=3i32, -3..=3i32).prop_map(|(x, y)| DVec2::new(x as f64, y as f64));
    (p.clone(), p).prop_filter("an edge has two ends", |(a, b)| a != b)
}

/// The mistaken rules.
fn y_down(p: DVec2, q: DVec2) -> bool {
    (p.y == q.y && q.x > p.x) || q.y > p.y
}

fn both_own_horizontal(p: DVec2, q: DVec2) -> bool {
    (p.y == q.y && q.x < p.x) || q.y <= p.y
}

fn only_left(p: DVec2, q: DVec2) -> bool {
    q.y < p.y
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
        wrong(
            vec![
                format!("the edge p -> q of a counter-clockwise triangle, p = {p}, q = {q}"),
                format!("its inside is on its left; window y grows upward"),
            ],
            want,
            got,
            &[
                (BOTH_OWN_HORIZONTAL, got == both_own_horizontal(p, q)),
                (ONLY_LEFT, got == only_left(p, q)),
                (Y_DOWN, got == y_down(p, q)),
            ],
        )
    }
}

type Case2 = (DVec2, DVec2);

/// The edges of the two splits of the unit square (the task's drawing):
/// each direction of a horizontal, a vertical and a diagonal edge.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    let p = |x, y| DVec2::new(x, y);
    let (a, b, c, d) = (p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0));
    cases(
        [
            (a, b),
            (b, a),
            (c, d),
            (d, c),
            (b, c),
            (c, b),
            (d, a),
            (a, d),
            (a, c),
            (c, a),
            (b, d),
            (d, b),
        ],
        edge(),
    )
}

fn models_2() -> Vec<Model<'static, Case2>> {
    vec![
        model(Y_DOWN, check_top_left(y_down)),
        model(BOTH_OWN_HORIZONTAL, check_top_left(both_own_horizontal)),
        model(ONLY_LEFT, check_top_left(only_left)),
    ]
}

#[test]
fn exercise_2_is_top_left() -> Result<(), Verdict> {
    exercise(
        judge::find(barycentric::EXERCISES, "is_top_left"),
        cases_2(),
        check_top_left(barycentric::is_top_left),
        &models_2(),
    )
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
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        let sides = (t[1] - t[0]).length() * (t[2] - t[0]).length();
        let finite = t.iter().all(|q| q.is_finite()) && p.is_finite();
        if !(finite && n.length() > 1e-12 * sides) {
            return match f(t, p) {
                None => Ok(()),
                Some(got) => wrong(input, "None (degenerate or not finite)", got, &[]),
            };
        }
        let projected = projected(t, p).unwrap_or([f64::NAN; 3]);
        let Some(got) = f(t, p) else {
            return wrong(input, l, "None", &[]);
        };
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-9);
        if close(got, l) {
            return Ok(());
        }
        let sum = l.map(f64::abs).iter().sum::<f64>();
        let same = |a: f64, b: f64| a.is_nan() && b.is_nan() || (a - b).abs() <= 1e-9;
        wrong_within(
            CLOSE,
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
                (PROJECTED, (0..3).all(|k| same(got[k], projected[k]))),
            ],
        )
    }
}

type Case3 = ([DVec3; 3], [f64; 3]);

/// A triangle facing z, vertical ones (in the xz and the yz plane, which
/// have no area in the xy plane), a point outside, a degenerate
/// triangle, a NaN weight; then any.
fn cases_3() -> Cases<impl Strategy<Value = Case3>> {
    let p = DVec3::new;
    let facing_z = [p(0.0, 0.0, 1.0), p(4.0, 0.0, 1.0), p(0.0, 3.0, 1.0)];
    let xz = [p(0.0, 2.0, 0.0), p(4.0, 2.0, 0.0), p(0.0, 2.0, 3.0)];
    let yz = [p(1.0, 0.0, 0.0), p(1.0, 4.0, 1.0), p(1.0, 0.0, 3.0)];
    let line = [p(0.0, 0.0, 0.0), p(1.0, 1.0, 1.0), p(2.0, 2.0, 2.0)];
    cases(
        [
            (facing_z, [0.2, 0.3, 0.5]),
            (xz, [0.2, 0.3, 0.5]),
            (yz, [0.6, 0.3, 0.1]),
            (yz, [-0.5, 1.0, 0.5]),
            (line, [0.2, 0.3, 0.5]),
            (facing_z, [f64::NAN, 0.5, 0.5]),
        ],
        case_3d(),
    )
}

fn models_3() -> Vec<Model<'static, Case3>> {
    let unsigned = |t: [DVec3; 3], p: DVec3| {
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        let area = |a: DVec3, b: DVec3| (a - p).cross(b - p).length() / n.length();
        barycentric::barycentric_3d(t, p)
            .map(|_| [area(t[1], t[2]), area(t[2], t[0]), area(t[0], t[1])])
    };
    let raw = |t: [DVec3; 3], p: DVec3| {
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        let area = |a: DVec3, b: DVec3| n.dot((a - p).cross(b - p));
        barycentric::barycentric_3d(t, p)
            .map(|_| [area(t[1], t[2]), area(t[2], t[0]), area(t[0], t[1])])
    };
    vec![
        model(UNSIGNED, check_3d(unsigned)),
        model(NOT_NORMALIZED, check_3d(raw)),
        model(PROJECTED, check_3d(projected)),
    ]
}

/// The weights of the triangle's shadow on the xy plane.
fn projected(t: [DVec3; 3], p: DVec3) -> Option<[f64; 3]> {
    barycentric::barycentric_3d(t, p)?;
    let w = barycentric::barycentric_functions(t.map(|q| q.truncate()));
    Some(w.map_or([f64::NAN; 3], |l| l.map(|lk| lk.eval(p.truncate()))))
}

#[test]
fn exercise_3_barycentric_3d() -> Result<(), Verdict> {
    exercise(
        judge::find(barycentric::EXERCISES, "barycentric_3d"),
        cases_3(),
        check_3d(barycentric::barycentric_3d),
        &models_3(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, a near miss is not given its name, and
/// breaking one clause of a task alone is caught. In exercise mode the
/// output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{assert_each_named, assert_not_named, first_wrong};

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
        assert_each_named(&cases_3(), &models_3());
    }

    #[test]
    fn a_near_miss_is_not_given_the_name() {
        // Left edges only where they are vertical: wrong on a slanted left
        // edge, as the y-down rule is, but right on every other edge.
        let vertical_left =
            |p: DVec2, q: DVec2| (p.y == q.y && q.x < p.x) || (p.x == q.x && q.y < p.y);
        assert_not_named(
            &cases_2(),
            check_top_left(vertical_left),
            &models_2(),
            Y_DOWN,
        );
    }

    #[test]
    fn breaking_one_clause_of_a_task_is_caught() {
        // Exercise 3 projected onto the xy plane: right for every triangle
        // that faces z enough, NaN for a vertical one.
        assert!(first_wrong(&cases_3(), check_3d(projected)).is_some());
        // Exercise 3 answering for a degenerate triangle.
        let degenerate =
            |t: [DVec3; 3], p: DVec3| barycentric::barycentric_3d(t, p).or(Some([1.0, 0.0, 0.0]));
        assert!(first_wrong(&cases_3(), check_3d(degenerate)).is_some());
        // Exercise 1 answering for a NaN vertex.
        let nan = |p: [DVec2; 3]| {
            if p.iter().any(|q| q.is_nan()) {
                barycentric::barycentric_functions([DVec2::ZERO, DVec2::X, DVec2::Y])
            } else {
                barycentric::barycentric_functions(p)
            }
        };
        assert!(first_wrong(&cases_1(), check_functions(nan)).is_some());
    }
}
