//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p reflection --features exercise --test exercises` judges the student
//! file; without the feature the same tests judge the reference solution.

use glam::DVec3;
use judge::{Cases, Check, Mistake, Model, Verdict, cases, exercise, model, wrong_within};
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-12 relative in B(w) (a dot product and two scalings, a few f64 roundings), 1e-9 in a refracted direction (a square root of k, away from the critical angle where k is near 0)";

const GLSL_REFLECT: Mistake = Mistake {
    name: "wrote GLSL's reflect(w, n) = w - 2 (n · w) n",
    why: "that is -B(w): reflect takes the direction travelling *to* the surface, B takes w pointing *away*, to the eye (slide 34)",
};
const NO_TWO: Mistake = Mistake {
    name: "left out the factor 2",
    why: "(w · n) n - w is the projection of w onto the surface, negated; B(w) goes twice as far along n (slide 34)",
};
const BOUNCED_N: Mistake = Mistake {
    name: "bounced n about w",
    why: "the formula is symmetric-looking but not symmetric: B(w) = 2 (w · n) n - w reflects w about n (slide 34)",
};
const ETA_INVERTED: Mistake = Mistake {
    name: "used η₂/η₁ where η₁/η₂ belongs",
    why: "eta = η₁ / η₂, from the side the light comes from: air to glass is about 1/1.5 (slide 43)",
};
const NO_TIR: Mistake = Mistake {
    name: "missed total internal reflection",
    why: "when k = 1 - η² (1 - (n · i)²) < 0 no refracted ray exists: None (slide 43)",
};
const SIGN_COS: Mistake = Mistake {
    name: "took the wrong sign of n · i",
    why: "i travels towards the surface, so n · i < 0 on n's side; the formula is η i - (η (n · i) + √k) n",
};

fn unit() -> impl Strategy<Value = DVec3> {
    prop::array::uniform3(-1.0..1.0f64)
        .prop_map(DVec3::from_array)
        .prop_filter_map("not zero", |v| v.try_normalize())
}

fn near(a: DVec3, b: DVec3) -> bool {
    (a - b).length() <= 1e-12 * (1.0 + b.length())
}

fn check_bounce(f: impl Fn(DVec3, DVec3) -> DVec3) -> impl Fn((DVec3, DVec3, f64)) -> Check {
    move |(w, n, length)| {
        let w = w * length;
        let want = 2.0 * w.dot(n) * n - w;
        let got = f(w, n);
        if near(got, want) {
            return Ok(());
        }
        wrong_within(
            CLOSE,
            vec![
                format!("w (to the eye) = {w}"),
                format!("unit normal n = {n}"),
            ],
            want,
            got,
            &[
                (GLSL_REFLECT, near(got, -want)),
                (NO_TWO, near(got, w.dot(n) * n - w)),
                (BOUNCED_N, near(got, 2.0 * w.dot(n) * w - n)),
            ],
        )
    }
}

type Case1 = (DVec3, DVec3, f64);

/// Straight on (B(w) = w), along the surface (B(w) = -w), at 45 degrees,
/// a long w; then any.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    let tilted = DVec3::new(1.0, 1.0, 0.0).normalize();
    cases(
        [
            (DVec3::Y, DVec3::Y, 1.0),
            (DVec3::X, DVec3::Y, 1.0),
            (tilted, DVec3::Y, 1.0),
            (tilted, DVec3::Z.lerp(DVec3::Y, 0.5).normalize(), 2.5),
        ],
        (unit(), unit(), 0.5..3.0f64),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    vec![
        model(GLSL_REFLECT, check_bounce(|w, n| w - 2.0 * n.dot(w) * n)),
        model(NO_TWO, check_bounce(|w, n| w.dot(n) * n - w)),
        model(BOUNCED_N, check_bounce(|w, n| 2.0 * w.dot(n) * w - n)),
    ]
}

#[test]
fn exercise_1_bounce() -> Result<(), Verdict> {
    exercise(
        judge::find(reflection::EXERCISES, "bounce"),
        cases_1(),
        check_bounce(reflection::bounce),
        &models_1(),
    )
}

/// An incident direction on n's side (n · i < 0), and eta from glass to
/// air (1.5, where total internal reflection happens) to air to glass.
fn refraction() -> impl Strategy<Value = (DVec3, DVec3, f64)> {
    (
        unit(),
        unit(),
        prop_oneof![Just(1.5f64), Just(1.0 / 1.5), 0.3..2.0f64],
    )
        .prop_map(|(i, n, eta)| (if i.dot(n) > 0.0 { -i } else { i }, n, eta))
        .prop_filter("not grazing", |(i, n, _)| i.dot(*n) < -0.05)
}

fn glsl(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let cos = n.dot(i);
    let k = 1.0 - eta * eta * (1.0 - cos * cos);
    (k >= 0.0).then(|| eta * i - (eta * cos + k.sqrt()) * n)
}

fn check_refract(
    f: impl Fn(DVec3, DVec3, f64) -> Option<DVec3>,
) -> impl Fn((DVec3, DVec3, f64)) -> Check {
    move |(i, n, eta)| {
        let k = 1.0 - eta * eta * (1.0 - n.dot(i).powi(2));
        if k.abs() < 1e-9 {
            return Err(judge::Fault::Skip); // grazing the critical angle
        }
        let want = glsl(i, n, eta);
        let got = f(i, n, eta);
        let same = |a: Option<DVec3>, b: Option<DVec3>| match (a, b) {
            (Some(a), Some(b)) => (a - b).length() <= 1e-9,
            (a, b) => a.is_none() && b.is_none(),
        };
        if same(got, want) {
            return Ok(());
        }
        let flipped_cos = {
            let cos = -n.dot(i);
            let k = 1.0 - eta * eta * (1.0 - cos * cos);
            (k >= 0.0).then(|| eta * i - (eta * cos + k.sqrt()) * n)
        };
        wrong_within(
            CLOSE,
            vec![
                format!("incident i (towards the surface) = {i}"),
                format!("unit normal n = {n}, n · i = {}", n.dot(i)),
                format!("eta = η₁/η₂ = {eta}, so k = {k}"),
            ],
            want,
            got,
            &[
                (NO_TIR, want.is_none() && got.is_some()),
                (ETA_INVERTED, same(got, glsl(i, n, 1.0 / eta))),
                (SIGN_COS, same(got, flipped_cos)),
            ],
        )
    }
}

type Case2 = (DVec3, DVec3, f64);

/// Straight in (no bend), eta = 1 (no bend), air to glass at 45 degrees,
/// glass to air past the critical angle (total internal reflection);
/// then any.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    let oblique = DVec3::new(1.0, -1.0, 0.0).normalize();
    cases(
        [
            (DVec3::NEG_Y, DVec3::Y, 1.0 / 1.5),
            (oblique, DVec3::Y, 1.0),
            (oblique, DVec3::Y, 1.0 / 1.5),
            (oblique, DVec3::Y, 1.5),
        ],
        refraction(),
    )
}

fn models_2() -> Vec<Model<'static, Case2>> {
    let no_tir = |i: DVec3, n: DVec3, eta: f64| {
        let cos = n.dot(i);
        let k = (1.0 - eta * eta * (1.0 - cos * cos)).max(0.0);
        Some(eta * i - (eta * cos + k.sqrt()) * n)
    };
    let flipped = |i: DVec3, n: DVec3, eta: f64| {
        let cos = -n.dot(i);
        let k = 1.0 - eta * eta * (1.0 - cos * cos);
        (k >= 0.0).then(|| eta * i - (eta * cos + k.sqrt()) * n)
    };
    vec![
        model(NO_TIR, check_refract(no_tir)),
        model(
            ETA_INVERTED,
            check_refract(|i, n, eta| reflection::refract(i, n, 1.0 / eta)),
        ),
        model(SIGN_COS, check_refract(flipped)),
    ]
}

#[test]
fn exercise_2_refract() -> Result<(), Verdict> {
    exercise(
        judge::find(reflection::EXERCISES, "refract"),
        cases_2(),
        check_refract(reflection::refract),
        &models_2(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named. In exercise mode the output is the
/// student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::assert_each_named;

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
    }
}
