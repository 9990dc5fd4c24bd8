//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p cubemap --features exercise --test exercises` judges the student file;
//! without the feature the same tests judge the reference solution.

use cubemap::Face;
use glam::{DVec3, Vec3Swizzles};
use judge::{Cases, Check, Mistake, Model, Verdict, cases, exercise, model, wrong, wrong_within};
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-12 in s and t: one divide, one add and one halving of values in [-1, 1] round by a few 1e-16";

const LARGEST_SIGNED: Mistake = Mistake {
    name: "picked the largest coordinate, not the largest magnitude",
    why: "(-5, 1, 0) points at -x: the major axis is the one of largest |r_i|, on r_i's side (slide 38)",
};
const TIES: Mistake = Mistake {
    name: "broke a tie the wrong way",
    why: "where two magnitudes tie, SCENES.md prefers z, then y (the GL specification leaves ties to the implementation)",
};
const ZERO: Mistake = Mistake {
    name: "gave the zero vector (or a NaN or infinite one) a face",
    why: "the zero vector points nowhere, and NaN or infinity is no direction: None",
};
const SIGNED_MA: Mistake = Mistake {
    name: "divided by ma, not |ma|",
    why: "on a negative face ma < 0 and s, t come out mirrored: s = (sc/|ma| + 1)/2 (SCENES.md)",
};
const S_T_SWAPPED: Mistake = Mistake {
    name: "swapped s and t",
    why: "sc gives s (across the face), tc gives t (down it): OpenGL's table, SCENES.md",
};
const NOT_REMAPPED: Mistake = Mistake {
    name: "returned sc/|ma| and tc/|ma| without mapping [-1, 1] to [0, 1]",
    why: "a texture coordinate runs over [0, 1]: s = (sc/|ma| + 1)/2",
};

/// A direction: often with two or three tied magnitudes (on a small
/// integer grid), sometimes zero.
fn direction() -> impl Strategy<Value = DVec3> {
    prop_oneof![
        4 => prop::array::uniform3(-1.0..1.0f64).prop_map(DVec3::from_array),
        4 => prop::array::uniform3(-2..=2i32).prop_map(|v| DVec3::from_array(v.map(f64::from))),
        1 => Just(DVec3::ZERO),
    ]
}

/// OpenGL's choice of face, written here from SCENES.md.
fn major(r: DVec3) -> Option<Face> {
    if r == DVec3::ZERO || !r.is_finite() {
        return None;
    }
    let a = r.abs();
    Some(if a.z >= a.x && a.z >= a.y {
        if r.z >= 0.0 { Face::PosZ } else { Face::NegZ }
    } else if a.y >= a.x {
        if r.y >= 0.0 { Face::PosY } else { Face::NegY }
    } else if r.x >= 0.0 {
        Face::PosX
    } else {
        Face::NegX
    })
}

/// The mistaken face: the positive face of the largest coordinate, sign
/// and all (z first, then y, on ties).
fn largest_signed(r: DVec3) -> Face {
    let m = r.max_element();
    if r.z == m {
        Face::PosZ
    } else if r.y == m {
        Face::PosY
    } else {
        Face::PosX
    }
}

fn check_face(f: impl Fn(DVec3) -> Option<Face>) -> impl Fn(DVec3) -> Check {
    move |r| {
        let want = major(r);
        let got = f(r);
        if got == want {
            return Ok(());
        }
        let a = r.abs();
        let tied = a.x == a.y && a.x >= a.z || a.x == a.z && a.x >= a.y || a.y == a.z && a.y >= a.x;
        let signed = largest_signed(r);
        wrong(
            vec![format!("direction r = {r}")],
            want,
            got,
            &[
                (ZERO, want.is_none()),
                (LARGEST_SIGNED, got == Some(signed)),
                (TIES, tied && got == x_first(r)),
            ],
        )
    }
}

/// The tie broken for x first: the mistaken rule.
fn x_first(r: DVec3) -> Option<Face> {
    let a = r.abs();
    major(r).map(|f| match (a.x >= a.y && a.x >= a.z, r.x >= 0.0) {
        (true, true) => Face::PosX,
        (true, false) => Face::NegX,
        _ => f,
    })
}

/// The six axes, each the middle of its face.
const AXES: [DVec3; 6] = [
    DVec3::X,
    DVec3::NEG_X,
    DVec3::Y,
    DVec3::NEG_Y,
    DVec3::Z,
    DVec3::NEG_Z,
];

/// Each face's axis, the task's (0.2, -0.9, 0.3), ties of two and of
/// three, the zero vector, NaN and infinity; then any.
fn cases_1() -> Cases<impl Strategy<Value = DVec3>> {
    let v = DVec3::new;
    cases(
        AXES.into_iter().chain([
            v(0.2, -0.9, 0.3),
            v(-0.5, 0.1, 0.4),
            v(1.0, 1.0, 0.0),
            v(-1.0, 0.0, -1.0),
            v(1.0, 1.0, 1.0),
            v(-1.0, -1.0, -1.0),
            DVec3::ZERO,
            v(f64::NAN, 0.0, 1.0),
            v(f64::INFINITY, 0.0, 0.0),
        ]),
        direction(),
    )
}

fn models_1() -> Vec<Model<'static, DVec3>> {
    vec![
        model(ZERO, check_face(|r| cubemap::face(r).or(Some(Face::PosZ)))),
        model(
            LARGEST_SIGNED,
            check_face(|r| cubemap::face(r).map(|_| largest_signed(r))),
        ),
        model(TIES, check_face(x_first)),
    ]
}

#[test]
fn exercise_1_face() -> Result<(), Verdict> {
    exercise(
        judge::find(cubemap::EXERCISES, "face"),
        cases_1(),
        check_face(cubemap::face),
        &models_1(),
    )
}

fn table(face: Face, r: DVec3) -> (f64, f64, f64) {
    match face {
        Face::PosX => (-r.z, -r.y, r.x),
        Face::NegX => (r.z, -r.y, r.x),
        Face::PosY => (r.x, r.z, r.y),
        Face::NegY => (r.x, -r.z, r.y),
        Face::PosZ => (r.x, -r.y, r.z),
        Face::NegZ => (-r.x, -r.y, r.z),
    }
}

fn on_a_face() -> impl Strategy<Value = (Face, DVec3)> {
    prop::array::uniform3(-1.0..1.0f64)
        .prop_map(DVec3::from_array)
        .prop_filter_map("not zero", |r| major(r).map(|f| (f, r)))
}

fn check_coordinates(f: impl Fn(Face, DVec3) -> (f64, f64)) -> impl Fn((Face, DVec3)) -> Check {
    move |(face, r)| {
        let (sc, tc, ma) = table(face, r);
        let want = ((sc / ma.abs() + 1.0) / 2.0, (tc / ma.abs() + 1.0) / 2.0);
        let got = f(face, r);
        let is = |x: (f64, f64)| (x.0 - got.0).abs() <= 1e-12 && (x.1 - got.1).abs() <= 1e-12;
        if is(want) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            vec![format!("face {face:?}"), format!("direction r = {r}")],
            want,
            got,
            &[
                (
                    SIGNED_MA,
                    is(((sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0)),
                ),
                (S_T_SWAPPED, is((want.1, want.0))),
                (NOT_REMAPPED, is((sc / ma.abs(), tc / ma.abs()))),
            ],
        )
    }
}

/// The task's two worked cases, and each face's centre; then any.
fn cases_2() -> Cases<impl Strategy<Value = (Face, DVec3)>> {
    let v = DVec3::new;
    let centres = AXES.map(|r| (major(r).unwrap(), r + 0.25 * r.yzx() - 0.5 * r.zxy()));
    cases(
        [
            (Face::PosX, v(1.0, 0.5, -0.5)),
            (Face::NegY, v(0.5, -1.0, 0.0)),
        ]
        .into_iter()
        .chain(centres),
        on_a_face(),
    )
}

fn models_2() -> Vec<Model<'static, (Face, DVec3)>> {
    vec![
        model(
            SIGNED_MA,
            check_coordinates(|f, r| {
                let (sc, tc, ma) = table(f, r);
                ((sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0)
            }),
        ),
        model(
            S_T_SWAPPED,
            check_coordinates(|f, r| {
                let (s, t) = cubemap::face_coordinates(f, r);
                (t, s)
            }),
        ),
        model(
            NOT_REMAPPED,
            check_coordinates(|f, r| {
                let (sc, tc, ma) = table(f, r);
                (sc / ma.abs(), tc / ma.abs())
            }),
        ),
    ]
}

#[test]
fn exercise_2_face_coordinates() -> Result<(), Verdict> {
    exercise(
        judge::find(cubemap::EXERCISES, "face_coordinates"),
        cases_2(),
        check_coordinates(cubemap::face_coordinates),
        &models_2(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, and a near miss is not given its name. In
/// exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{assert_each_named, assert_not_named};

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
    }

    #[test]
    fn a_near_miss_is_not_given_the_name() {
        // z's sign flipped: wrong at the tie (1, 1, 1), but not as the tie
        // rule is, and wrong along z, where the tie rule is right.
        let flipped_z = |r: DVec3| {
            cubemap::face(r).map(|f| match f {
                Face::PosZ => Face::NegZ,
                Face::NegZ => Face::PosZ,
                f => f,
            })
        };
        let found = judge::first_wrong(&cases_1(), check_face(flipped_z)).expect("passed");
        assert_eq!(found.mistake, None, "{found:?}");
        let named = judge::diagnose(&cases_1(), check_face(flipped_z), &models_1()).unwrap();
        assert_eq!(named.mistake, None, "{named:?}");
        // Ties broken for x first only where x is positive: at (1, 1, 0)
        // the tie rule's answer, at (-1, 0, -1) the right one.
        let positive_x_first = |r: DVec3| {
            if r.x > 0.0 {
                x_first(r)
            } else {
                cubemap::face(r)
            }
        };
        assert_not_named(&cases_1(), check_face(positive_x_first), &models_1(), TIES);
    }
}
