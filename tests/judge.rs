//! The judge's own tests (`crates/judge`): a right answer passes, a
//! known mistake is named only when the answer is that mistake's
//! everywhere, fixed cases come first, an unwritten exercise is one line,
//! the other exercises are the reference while one is judged, skipped
//! cases are never reported. They live here, in the workspace's root
//! package, with the judge's `cases` feature on (see the root
//! `Cargo.toml`).

use judge::*;

const EX: Exercise = Exercise {
    krate: "demo",
    number: 2,
    function: "double",
    slides: "1",
    hints: &["twice"],
};
const HALVED: Mistake = Mistake {
    name: "halved instead of doubled",
    why: "slide 1 says twice",
};

fn check(f: impl Fn(i32) -> i32) -> impl Fn(i32) -> Check {
    move |x| {
        if x == 0 {
            return Err(Fault::Skip);
        }
        let (want, got) = (2 * x, f(x));
        if got == want {
            return Ok(());
        }
        wrong(
            vec![format!("x = {x}")],
            want,
            got,
            &[(HALVED, got == x / 2)],
        )
    }
}

fn models() -> Vec<Model<'static, i32>> {
    vec![model(HALVED, check(|x| x / 2))]
}

#[test]
fn a_right_answer_passes_and_a_known_mistake_is_named() {
    let all = || Cases::from(-100..100);
    assert!(exercise(&EX, -100..100, check(|x| 2 * x), &models()).is_ok());
    let w = diagnose(&all(), check(|x| x / 2), &models()).unwrap();
    assert_eq!(w.mistake, Some(HALVED));
    let report = exercise(&EX, -100..100, check(|x| x / 2), &models())
        .unwrap_err()
        .0;
    assert!(report.contains("a classic mistake: halved"), "{report}");
    assert!(
        report.contains("expected:") && report.contains("got:"),
        "{report}"
    );
    let w = diagnose(&all(), check(|x| x + 1), &models()).unwrap();
    assert_eq!(w.mistake, None);
}

#[test]
fn a_near_miss_is_not_named_and_is_told_so() {
    // Halves only below 50: on its first failing case it is the halved
    // answer, but it doubles where halving would not.
    let near_miss = |x: i32| if x < 50 { x / 2 } else { 2 * x };
    let cases = cases([1, 60], -100..100);
    assert_not_named(&cases, check(near_miss), &models(), HALVED);
    let report = exercise(&EX, cases, check(near_miss), &models())
        .unwrap_err()
        .0;
    assert!(
        report.contains("not one of the classic mistakes"),
        "{report}"
    );
    assert!(
        report.contains("cargo run -p ch15 -- hint demo 2"),
        "{report}"
    );
}

#[test]
fn fixed_cases_are_judged_first() {
    // Wrong only at 1000, which no generated case reaches.
    let f = |x: i32| if x == 1000 { 0 } else { 2 * x };
    assert!(first_wrong(&Cases::from(-100..100), check(f)).is_none());
    let w = first_wrong(&cases([1000], -100..100), check(f)).unwrap();
    assert_eq!(w.input, ["x = 1000"]);
}

#[test]
fn a_tolerance_is_stated_in_the_report() {
    let within = |x: i32| -> Check {
        wrong_within(
            "1e-9, the rounding of one divide",
            vec![format!("x = {x}")],
            1,
            2,
            &[],
        )
    };
    let report = exercise(&EX, 1..2, within, &[]).unwrap_err().0;
    assert!(
        report.contains("(equal means within 1e-9, the rounding of one divide)"),
        "{report}"
    );
}

#[test]
fn an_unwritten_exercise_is_one_line() {
    let report = exercise(
        &EX,
        1..100,
        |_| -> Check {
            // What a student file's `todo!` panics with.
            panic!("not yet implemented: exercise 2: demo::double in src/exercise.rs")
        },
        &[],
    )
    .unwrap_err()
    .0;
    assert_eq!(
        report,
        "not written: exercise 2: demo::double in src/exercise.rs"
    );
}

#[test]
fn another_exercise_is_the_reference_while_one_is_judged() {
    let seen = std::cell::RefCell::new(Vec::new());
    let _ = exercise(
        &EX,
        1..2,
        |_| {
            seen.borrow_mut().push((yours(2), yours(1)));
            Ok(())
        },
        &[],
    );
    assert_eq!(seen.borrow()[0], (true, false));
    assert!(yours(1));
}

#[test]
fn skipped_cases_are_never_reported() {
    assert!(exercise(&EX, -1..=1, check(|x| 2 * x), &models()).is_ok());
}

#[test]
fn the_registry_names_the_test() {
    assert_eq!(EX.test_name(), "exercise_2_double");
    static REGISTRY: [Exercise; 1] = [EX];
    assert_eq!(find(&REGISTRY, "double").number, 2);
}
