//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p clipping --features exercise` judges the student file;
//! without the feature the same tests judge the reference solution.

use clipping::{ClipVertex, Plane, Polygon};
use glam::DVec4;
use judge::{Check, Exercise, Mistake, Verdict, exercise, wrong};
use proptest::prelude::*;

const DISTANCE: Exercise = Exercise {
    krate: "clipping",
    number: 1,
    function: "signed_distance",
    slides: "24",
};
const INTERSECT: Exercise = Exercise {
    krate: "clipping",
    number: 2,
    function: "intersect",
    slides: "24",
};
const PASS: Exercise = Exercise {
    krate: "clipping",
    number: 3,
    function: "clip_against",
    slides: "24",
};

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
        wrong(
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

#[test]
fn exercise_1_signed_distance() -> Result<(), Verdict> {
    exercise(
        &DISTANCE,
        (plane(), clip()),
        check_distance(clipping::signed_distance),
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
        wrong(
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

#[test]
fn exercise_2_intersect() -> Result<(), Verdict> {
    exercise(&INTERSECT, crossing(), check_intersect(clipping::intersect))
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

/// Sutherland-Hodgman written here, with the choices the mistakes make.
fn pass(
    v: &[ClipVertex<2>],
    plane: Plane,
    crossings: bool,
    on_plane_crosses: bool,
    wrap: bool,
) -> Vec<ClipVertex<2>> {
    let mut out = Vec::new();
    let n = v.len();
    for k in 0..if wrap { n } else { n - 1 } {
        let (a, b) = (&v[k], &v[(k + 1) % n]);
        let (da, db) = (distance(plane, a.clip), distance(plane, b.clip));
        if da >= 0.0 {
            out.push(*a);
        }
        let strict = (da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0);
        let touching = on_plane_crosses && ((da >= 0.0 && db < 0.0) || (da < 0.0 && db >= 0.0));
        if crossings && (strict || touching) {
            let (i, o, di, dout) = if da >= 0.0 {
                (a, b, da, db)
            } else {
                (b, a, db, da)
            };
            out.push(lerp(i, o, di / (di - dout)));
        }
    }
    out
}

fn check_pass(
    f: impl Fn(&Polygon<2>, Plane) -> Polygon<2>,
) -> impl Fn((Plane, Vec<ClipVertex<2>>)) -> Check {
    move |(plane, v)| {
        let want = pass(&v, plane, true, false, true);
        let got = f(&polygon(&v), plane).vertices().to_vec();
        let is = |w: &[ClipVertex<2>]| {
            w.len() == got.len() && w.iter().zip(&got).all(|(a, b)| same(a, b))
        };
        if is(&want) {
            return Ok(());
        }
        let d: Vec<f64> = v.iter().map(|x| distance(plane, x.clip)).collect();
        wrong(
            vec![
                format!("plane {plane:?}"),
                format!(
                    "polygon (clip x, y, z, w) = {:?}",
                    v.iter().map(|x| x.clip.to_array()).collect::<Vec<_>>()
                ),
                format!("its vertices' distances = {d:?}"),
            ],
            want.iter().map(|x| x.clip.to_array()).collect::<Vec<_>>(),
            got.iter().map(|x| x.clip.to_array()).collect::<Vec<_>>(),
            &[
                (NO_CROSSINGS, is(&pass(&v, plane, false, false, true))),
                (DOUBLED, is(&pass(&v, plane, true, true, true))),
                (NO_WRAP, is(&pass(&v, plane, true, false, false))),
            ],
        )
    }
}

#[test]
fn exercise_3_clip_against() -> Result<(), Verdict> {
    exercise(&PASS, pass_case(), check_pass(clipping::clip_against))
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
        let divided = |p: Plane, c: DVec4| distance(p, c) / c.w;
        named(
            first_wrong((plane(), clip()), check_distance(divided)),
            DIVIDED,
        );
        let mirrored = |p: Plane, c: DVec4| distance(opposite(p), c);
        named(
            first_wrong((plane(), clip()), check_distance(mirrored)),
            MIRRORED,
        );
        let inside_out = |p: Plane, c: DVec4| -distance(p, c);
        named(
            first_wrong((plane(), clip()), check_distance(inside_out)),
            INSIDE_OUT,
        );
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let from_b =
            |a: &ClipVertex<2>, b: &ClipVertex<2>, da: f64, db: f64| lerp(a, b, db / (db - da));
        named(first_wrong(crossing(), check_intersect(from_b)), T_FROM_B);
        let kept = |a: &ClipVertex<2>, b: &ClipVertex<2>, da: f64, db: f64| ClipVertex {
            varyings: a.varyings,
            ..lerp(a, b, da / (da - db))
        };
        named(
            first_wrong(crossing(), check_intersect(kept)),
            VARYINGS_KEPT,
        );
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_3() {
        let planted = |crossings, touching, wrap| {
            move |p: &Polygon<2>, plane: Plane| {
                polygon(&pass(p.vertices(), plane, crossings, touching, wrap))
            }
        };
        named(
            first_wrong(pass_case(), check_pass(planted(false, false, true))),
            NO_CROSSINGS,
        );
        named(
            first_wrong(pass_case(), check_pass(planted(true, true, true))),
            DOUBLED,
        );
        named(
            first_wrong(pass_case(), check_pass(planted(true, false, false))),
            NO_WRAP,
        );
    }
}
