//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p cubemap --features exercise` judges the student file;
//! without the feature the same tests judge the reference solution.

use cubemap::Face;
use glam::DVec3;
use judge::{Check, Exercise, Mistake, Verdict, exercise, wrong};
use proptest::prelude::*;

const FACE: Exercise = Exercise {
    krate: "cubemap",
    number: 1,
    function: "face",
    slides: "37-38",
};
const COORDINATES: Exercise = Exercise {
    krate: "cubemap",
    number: 2,
    function: "face_coordinates",
    slides: "38",
};

const LARGEST_SIGNED: Mistake = Mistake {
    name: "picked the largest coordinate, not the largest magnitude",
    why: "(-5, 1, 0) points at -x: the major axis is the one of largest |r_i|, on r_i's side (slide 38)",
};
const TIES: Mistake = Mistake {
    name: "broke a tie the wrong way",
    why: "where two magnitudes tie, OpenGL's table (SCENES.md) prefers z, then y",
};
const ZERO: Mistake = Mistake {
    name: "gave the zero vector a face",
    why: "the zero vector points nowhere: None",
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
    if r == DVec3::ZERO {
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
                (ZERO, r == DVec3::ZERO),
                (LARGEST_SIGNED, got == Some(signed)),
                (TIES, tied),
            ],
        )
    }
}

#[test]
fn exercise_1_face() -> Result<(), Verdict> {
    exercise(&FACE, direction(), check_face(cubemap::face))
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
        wrong(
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

#[test]
fn exercise_2_face_coordinates() -> Result<(), Verdict> {
    exercise(
        &COORDINATES,
        on_a_face(),
        check_coordinates(cubemap::face_coordinates),
    )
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
        let signed = |r: DVec3| (r != DVec3::ZERO).then(|| largest_signed(r));
        named(first_wrong(direction(), check_face(signed)), LARGEST_SIGNED);
        let x_first = |r: DVec3| {
            let a = r.abs();
            cubemap::face(r).map(|f| match (a.x >= a.y && a.x >= a.z, r.x >= 0.0) {
                (true, true) => Face::PosX,
                (true, false) => Face::NegX,
                _ => f,
            })
        };
        named(first_wrong(direction(), check_face(x_first)), TIES);
        let zero = |r: DVec3| cubemap::face(r).or(Some(Face::PosZ));
        named(first_wrong(direction(), check_face(zero)), ZERO);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let signed = |f: Face, r: DVec3| {
            let (sc, tc, ma) = table(f, r);
            ((sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0)
        };
        named(
            first_wrong(on_a_face(), check_coordinates(signed)),
            SIGNED_MA,
        );
        let swapped = |f: Face, r: DVec3| {
            let (s, t) = cubemap::face_coordinates(f, r);
            (t, s)
        };
        named(
            first_wrong(on_a_face(), check_coordinates(swapped)),
            S_T_SWAPPED,
        );
        let raw = |f: Face, r: DVec3| {
            let (sc, tc, ma) = table(f, r);
            (sc / ma.abs(), tc / ma.abs())
        };
        named(
            first_wrong(on_a_face(), check_coordinates(raw)),
            NOT_REMAPPED,
        );
    }
}
