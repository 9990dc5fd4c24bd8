//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p clipping --features exercise --test exercises` judges the student file;
//! without the feature the same tests judge the reference solution.

use clipping::{ClipVertex, Plane, Polygon};
use glam::DVec4;
use judge::{Cases, Check, Mistake, Model, Verdict, cases, exercise, model, wrong, wrong_within};
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-12 relative in a distance (one add of two f64 values), 1e-9 in a vertex: t = da/(da - db) and the blend round by a few 1e-16 times coordinates of size up to 10";

const DIVIDED: Mistake = Mistake {
    name: "divided by w before comparing",
    why: "x/w <= 1 is x <= w only when w > 0; behind the eye w < 0 flips it. Clip space exists to compare before the divide (slide 24)",
};
const INSIDE_OUT: Mistake = Mistake {
    name: "made the distance positive outside",
    why: "the view volume is where every distance is >= 0: x <= w is w - x >= 0",
};
const MIRRORED: Mistake = Mistake {
    name: "mixed up a plane with its opposite",
    why: "Left is x = -w (inside: w + x >= 0), Right is x = w (inside: w - x >= 0)",
};
const T_FROM_B: Mistake = Mistake {
    name: "measured t from the other end",
    why: "t = da / (da - db) is the fraction of the way from a to b, so the point is a + t (b - a) (slide 24)",
};
const VARYINGS_KEPT: Mistake = Mistake {
    name: "moved the position but not the varyings",
    why: "the new vertex needs its varyings too, interpolated with the same t (slide 24)",
};
const NO_CROSSINGS: Mistake = Mistake {
    name: "kept the inside vertices but added no crossings",
    why: "where an edge leaves the volume the polygon needs a new vertex on the plane",
};
const DOUBLED: Mistake = Mistake {
    name: "added a crossing at a vertex that lies on the plane",
    why: "a vertex with d = 0 is its own crossing; adding another makes a doubled vertex and an empty triangle",
};
const EDGE_ORDER: Mistake = Mistake {
    name: "made the crossing from the edge's own direction",
    why: "the neighbour walks a shared edge the other way, so t and 1 - t round differently and a crack opens: always go from the inside end to the outside one (slide 24)",
};
const NO_WRAP: Mistake = Mistake {
    name: "forgot the edge from the last vertex back to the first",
    why: "a polygon is closed: walk its edges (v[k], v[(k + 1) % n])",
};

const PLANES: [Plane; 6] = Plane::ALL;

fn clip() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-10.0..10.0f64).prop_map(DVec4::from_array)
}

fn plane() -> impl Strategy<Value = Plane> {
    (0..6usize).prop_map(|k| PLANES[k])
}

/// The signed distance as SCENES.md's view volume has it, written here.
fn distance(plane: Plane, c: DVec4) -> f64 {
    match plane {
        Plane::Left => c.w + c.x,
        Plane::Right => c.w - c.x,
        Plane::Bottom => c.w + c.y,
        Plane::Top => c.w - c.y,
        Plane::Near => c.w + c.z,
        Plane::Far => c.w - c.z,
    }
}

fn opposite(plane: Plane) -> Plane {
    match plane {
        Plane::Left => Plane::Right,
        Plane::Right => Plane::Left,
        Plane::Bottom => Plane::Top,
        Plane::Top => Plane::Bottom,
        Plane::Near => Plane::Far,
        Plane::Far => Plane::Near,
    }
}

fn check_distance(f: impl Fn(Plane, DVec4) -> f64) -> impl Fn((Plane, DVec4)) -> Check {
    move |(plane, c)| {
        let want = distance(plane, c);
        let got = f(plane, c);
        let near = |x: f64| (got - x).abs() <= 1e-12 * (1.0 + x.abs());
        if near(want) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            vec![
                format!("plane {plane:?}"),
                format!("clip point (x, y, z, w) = {:?}", c.to_array()),
            ],
            want,
            got,
            &[
                (DIVIDED, near(want / c.w)),
                (MIRRORED, near(distance(opposite(plane), c))),
                (INSIDE_OUT, near(-want)),
            ],
        )
    }
}

type Case1 = (Plane, DVec4);

/// Each plane at a point inside, and at one with w < 0 (where dividing
/// by w flips the sign); then any.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    let inside = DVec4::new(0.2, -0.3, 0.5, 2.0);
    let behind = DVec4::new(0.5, 1.0, -3.0, -1.5);
    cases(
        PLANES.iter().flat_map(|&p| [(p, inside), (p, behind)]),
        (plane(), clip()),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    vec![
        model(DIVIDED, check_distance(|p, c| distance(p, c) / c.w)),
        model(MIRRORED, check_distance(|p, c| distance(opposite(p), c))),
        model(INSIDE_OUT, check_distance(|p, c| -distance(p, c))),
    ]
}

#[test]
fn exercise_1_signed_distance() -> Result<(), Verdict> {
    exercise(
        judge::find(clipping::EXERCISES, "signed_distance"),
        cases_1(),
        check_distance(clipping::signed_distance),
        &models_1(),
    )
}

fn vertex() -> impl Strategy<Value = ClipVertex<2>> {
    (clip(), prop::array::uniform2(-1.0..1.0f64))
        .prop_map(|(clip, varyings)| ClipVertex { clip, varyings })
}

/// An edge from inside to outside a plane, with its two distances.
fn crossing() -> impl Strategy<Value = (Plane, ClipVertex<2>, ClipVertex<2>)> {
    (plane(), vertex(), vertex()).prop_filter("the ends on opposite sides", |(p, a, b)| {
        let (da, db) = (distance(*p, a.clip), distance(*p, b.clip));
        da > 0.1 && db < -0.1 || da < -0.1 && db > 0.1
    })
}

fn lerp(a: &ClipVertex<2>, b: &ClipVertex<2>, t: f64) -> ClipVertex<2> {
    ClipVertex {
        clip: a.clip + t * (b.clip - a.clip),
        varyings: [0, 1].map(|j| a.varyings[j] + t * (b.varyings[j] - a.varyings[j])),
    }
}

fn same(a: &ClipVertex<2>, b: &ClipVertex<2>) -> bool {
    (a.clip - b.clip).abs().max_element() <= 1e-9
        && (0..2).all(|j| (a.varyings[j] - b.varyings[j]).abs() <= 1e-9)
}

fn check_intersect(
    f: impl Fn(&ClipVertex<2>, &ClipVertex<2>, f64, f64) -> ClipVertex<2>,
) -> impl Fn((Plane, ClipVertex<2>, ClipVertex<2>)) -> Check {
    move |(plane, a, b)| {
        let (da, db) = (distance(plane, a.clip), distance(plane, b.clip));
        let t = da / (da - db);
        let want = lerp(&a, &b, t);
        let got = f(&a, &b, da, db);
        if same(&got, &want) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            vec![
                format!("a = {a:?}, its distance da = {da}"),
                format!("b = {b:?}, its distance db = {db}"),
            ],
            want,
            got,
            &[
                (T_FROM_B, same(&got, &lerp(&a, &b, 1.0 - t))),
                (
                    VARYINGS_KEPT,
                    same(
                        &got,
                        &ClipVertex {
                            varyings: a.varyings,
                            ..want
                        },
                    ),
                ),
            ],
        )
    }
}

type Case2 = (Plane, ClipVertex<2>, ClipVertex<2>);

fn models_2() -> Vec<Model<'static, Case2>> {
    vec![
        model(
            T_FROM_B,
            check_intersect(|a, b, da, db| lerp(a, b, db / (db - da))),
        ),
        model(
            VARYINGS_KEPT,
            check_intersect(|a, b, da, db| ClipVertex {
                varyings: a.varyings,
                ..lerp(a, b, da / (da - db))
            }),
        ),
    ]
}

/// An edge through the near plane with w < 0 at its outside end, then any.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    let a = ClipVertex {
        clip: DVec4::new(0.0, 0.0, 0.0, 1.0),
        varyings: [0.0, 1.0],
    };
    let b = ClipVertex {
        clip: DVec4::new(1.0, 2.0, -3.0, -1.0),
        varyings: [1.0, -1.0],
    };
    cases([(Plane::Near, a, b), (Plane::Near, b, a)], crossing())
}

#[test]
fn exercise_2_intersect() -> Result<(), Verdict> {
    exercise(
        judge::find(clipping::EXERCISES, "intersect"),
        cases_2(),
        check_intersect(clipping::intersect),
        &models_2(),
    )
}

/// A polygon: a triangle or a quad, and one case in four has a vertex
/// exactly on the plane.
fn pass_case() -> impl Strategy<Value = (Plane, Vec<ClipVertex<2>>)> {
    (
        plane(),
        prop::collection::vec(vertex(), 3..=4),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(plane, mut v, on, _)| {
            if on {
                // Move the first vertex onto the plane: w - d makes its distance 0.
                let d = distance(plane, v[0].clip);
                v[0].clip.w -= d;
            }
            (plane, v)
        })
}

fn polygon(v: &[ClipVertex<2>]) -> Polygon<2> {
    let mut p = Polygon::empty();
    for x in v {
        p.push(*x);
    }
    p
}

/// The choices a clipping pass makes, right or mistaken.
#[derive(Clone, Copy)]
struct Rule {
    /// Adds the crossing where an edge crosses the plane.
    crossings: bool,
    /// Also where one end lies on the plane.
    on_plane_crosses: bool,
    /// Walks the closing edge, last vertex to first.
    wrap: bool,
    /// Makes a crossing from the inside end (else from the edge's first end).
    inside_first: bool,
}

const RIGHT: Rule = Rule {
    crossings: true,
    on_plane_crosses: false,
    wrap: true,
    inside_first: true,
};

/// Sutherland-Hodgman written here, with the choices of `rule`.
fn pass(v: &[ClipVertex<2>], plane: Plane, rule: Rule) -> Vec<ClipVertex<2>> {
    let mut out = Vec::new();
    let n = v.len();
    for k in 0..if rule.wrap { n } else { n - 1 } {
        let (a, b) = (&v[k], &v[(k + 1) % n]);
        let (da, db) = (distance(plane, a.clip), distance(plane, b.clip));
        if da >= 0.0 {
            out.push(*a);
        }
        let strict = (da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0);
        let touching =
            rule.on_plane_crosses && ((da >= 0.0 && db < 0.0) || (da < 0.0 && db >= 0.0));
        if rule.crossings && (strict || touching) {
            let (i, o, di, dout) = if da >= 0.0 || !rule.inside_first {
                (a, b, da, db)
            } else {
                (b, a, db, da)
            };
            out.push(clipping::intersect(i, o, di, dout));
        }
    }
    out
}

/// Whether `a` is `b` up to a rotation (any first vertex), each vertex
/// within `same`.
fn rotated(a: &[ClipVertex<2>], b: &[ClipVertex<2>]) -> bool {
    a.len() == b.len()
        && (a.is_empty()
            || (0..a.len()).any(|r| (0..a.len()).all(|k| same(&a[(k + r) % a.len()], &b[k]))))
}

/// The neighbour across the polygon's first edge: the triangle that walks
/// it the other way, `v1 -> v0`, to a point beyond it.
fn neighbour(v: &[ClipVertex<2>]) -> Vec<ClipVertex<2>> {
    let beyond = ClipVertex {
        clip: v[0].clip + v[1].clip - v[2].clip,
        varyings: [0, 1].map(|j| v[0].varyings[j] + v[1].varyings[j] - v[2].varyings[j]),
    };
    vec![v[1], v[0], beyond]
}

/// The vertices of `out` that lie on the edge `a b` strictly between its
/// ends (the crossings made on it).
fn on_edge(out: &[ClipVertex<2>], a: &ClipVertex<2>, b: &ClipVertex<2>) -> Vec<ClipVertex<2>> {
    let ab = b.clip - a.clip;
    out.iter()
        .filter(|x| {
            let t = (x.clip - a.clip).dot(ab) / ab.dot(ab);
            t > 1e-9 && t < 1.0 - 1e-9 && same(x, &lerp(a, b, t))
        })
        .copied()
        .collect()
}

fn check_pass(
    f: impl Fn(&Polygon<2>, Plane) -> Polygon<2>,
) -> impl Fn((Plane, Vec<ClipVertex<2>>)) -> Check {
    move |(plane, v)| {
        let want = pass(&v, plane, RIGHT);
        let got = f(&polygon(&v), plane).vertices().to_vec();
        let d: Vec<f64> = v.iter().map(|x| distance(plane, x.clip)).collect();
        let clips = |p: &[ClipVertex<2>]| p.iter().map(|x| x.clip.to_array()).collect::<Vec<_>>();
        let mut input = vec![
            format!("plane {plane:?}"),
            format!("polygon (clip x, y, z, w) = {:?}", clips(&v)),
            format!("its vertices' distances = {d:?}"),
        ];
        let is = |w: &[ClipVertex<2>]| rotated(&got, w);
        if !is(&want) {
            let rule = |r: Rule| is(&pass(&v, plane, r));
            return wrong_within(
                CLOSE,
                input,
                clips(&want),
                clips(&got),
                &[
                    (
                        NO_CROSSINGS,
                        rule(Rule {
                            crossings: false,
                            ..RIGHT
                        }),
                    ),
                    (
                        DOUBLED,
                        rule(Rule {
                            on_plane_crosses: true,
                            ..RIGHT
                        }),
                    ),
                    (
                        NO_WRAP,
                        rule(Rule {
                            wrap: false,
                            ..RIGHT
                        }),
                    ),
                    (
                        EDGE_ORDER,
                        rule(Rule {
                            inside_first: false,
                            ..RIGHT
                        }),
                    ),
                ],
            );
        }
        // The neighbour across the first edge makes the very same crossing.
        let other = neighbour(&v);
        let theirs = f(&polygon(&other), plane).vertices().to_vec();
        let (mine, its) = (on_edge(&got, &v[0], &v[1]), on_edge(&theirs, &v[0], &v[1]));
        if mine.len() != its.len() || mine.iter().zip(&its).any(|(a, b)| a != b) {
            input.push(format!(
                "and its neighbour across the edge v0 v1, walked v1 -> v0: {:?}",
                clips(&other)
            ));
            let edge_order = pass(
                &v,
                plane,
                Rule {
                    inside_first: false,
                    ..RIGHT
                },
            );
            let theirs_too = pass(
                &other,
                plane,
                Rule {
                    inside_first: false,
                    ..RIGHT
                },
            );
            return wrong(
                input,
                format!(
                    "the same crossing on the shared edge, bit for bit: {:?}",
                    clips(&mine)
                ),
                format!("the neighbour's is {:?}", clips(&its)),
                &[(EDGE_ORDER, is(&edge_order) && rotated(&theirs, &theirs_too))],
            );
        }
        Ok(())
    }
}

type Case3 = (Plane, Vec<ClipVertex<2>>);

/// Every vertex inside; every vertex outside; one vertex on the plane;
/// an edge crossing with w < 0 at one end; then any.
fn cases_3() -> Cases<impl Strategy<Value = Case3>> {
    let v = |x, y, z, w, s| ClipVertex {
        clip: DVec4::new(x, y, z, w),
        varyings: [s, 1.0 - s],
    };
    let inside = vec![
        v(0.0, 0.0, 0.0, 1.0, 0.0),
        v(0.5, 0.0, 0.0, 1.0, 1.0),
        v(0.0, 0.5, 0.0, 1.0, 0.5),
    ];
    let outside = vec![
        v(3.0, 0.0, 0.0, 1.0, 0.0),
        v(4.0, 0.0, 0.0, 1.0, 1.0),
        v(3.0, 0.5, 0.0, 1.0, 0.5),
    ];
    let touching = vec![
        v(1.0, 0.0, 0.0, 1.0, 0.0),
        v(2.0, 1.0, 0.0, 1.0, 1.0),
        v(0.0, 0.5, 0.0, 1.0, 0.5),
    ];
    let behind = vec![
        v(0.0, 0.0, 0.5, 1.0, 0.0),
        v(0.3, 0.2, -2.0, -1.0, 1.0),
        v(0.0, 0.5, 0.0, 2.0, 0.5),
    ];
    cases(
        [
            (Plane::Right, inside),
            (Plane::Right, outside),
            (Plane::Right, touching),
            (Plane::Near, behind),
        ],
        pass_case(),
    )
}

fn models_3() -> Vec<Model<'static, Case3>> {
    let planted =
        |rule: Rule| move |p: &Polygon<2>, plane: Plane| polygon(&pass(p.vertices(), plane, rule));
    vec![
        model(
            NO_CROSSINGS,
            check_pass(planted(Rule {
                crossings: false,
                ..RIGHT
            })),
        ),
        model(
            DOUBLED,
            check_pass(planted(Rule {
                on_plane_crosses: true,
                ..RIGHT
            })),
        ),
        model(
            NO_WRAP,
            check_pass(planted(Rule {
                wrap: false,
                ..RIGHT
            })),
        ),
        model(
            EDGE_ORDER,
            check_pass(planted(Rule {
                inside_first: false,
                ..RIGHT
            })),
        ),
    ]
}

#[test]
fn exercise_3_clip_against() -> Result<(), Verdict> {
    exercise(
        judge::find(clipping::EXERCISES, "clip_against"),
        cases_3(),
        check_pass(clipping::clip_against),
        &models_3(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, a right answer in another rotation passes,
/// and breaking one clause of a task alone is caught. In exercise mode
/// the output is the student's alone.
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

    /// The textbook's loop: for each vertex, the edge from the one before
    /// it. The same polygon from another first vertex.
    fn textbook(p: &Polygon<2>, plane: Plane) -> Polygon<2> {
        let v = p.vertices();
        let n = v.len();
        let mut out = Polygon::empty();
        for k in 0..n {
            let (s, e) = (&v[(k + n - 1) % n], &v[k]);
            let (ds, de) = (distance(plane, s.clip), distance(plane, e.clip));
            if de >= 0.0 {
                if ds < 0.0 && de > 0.0 {
                    out.push(clipping::intersect(e, s, de, ds));
                }
                out.push(*e);
            } else if ds > 0.0 {
                out.push(clipping::intersect(s, e, ds, de));
            }
        }
        out
    }

    #[test]
    fn a_right_answer_from_another_first_vertex_passes() {
        let found = first_wrong(&cases_3(), check_pass(textbook));
        assert!(found.is_none(), "{found:?}");
    }

    #[test]
    fn breaking_one_clause_of_a_task_is_caught() {
        // Exercise 3: crossings made in the edge's own direction, so
        // neighbours disagree in the last bits; nothing else changed.
        let order = |p: &Polygon<2>, plane: Plane| {
            polygon(&pass(
                p.vertices(),
                plane,
                Rule {
                    inside_first: false,
                    ..RIGHT
                },
            ))
        };
        let found = first_wrong(&cases_3(), check_pass(order)).expect("passed");
        assert!(found.matches.contains(&EDGE_ORDER), "{found:?}");
    }
}
