//! The judge's own tests (`crates/judge`): a right answer passes, a
//! known mistake is named, an unwritten exercise is one line, the other
//! exercises are the reference while one is judged, skipped cases are never
//! reported. They live here, in the workspace's root package, because the
//! judge is not a default member: it is built with the tests that use it,
//! never by a plain `cargo build` (see the root `Cargo.toml`).

use judge::*;

const EX: Exercise = Exercise {
    krate: "demo",
    number: 2,
    function: "double",
    slides: "1",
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

#[test]
fn a_right_answer_passes_and_a_known_mistake_is_named() {
    assert!(exercise(&EX, -100..100, check(|x| 2 * x)).is_ok());
    let w = first_wrong(-100..100, check(|x| x / 2)).unwrap();
    assert_eq!(w.mistake, Some(HALVED));
    let report = exercise(&EX, -100..100, check(|x| x / 2)).unwrap_err().0;
    assert!(report.contains("a classic mistake: halved"), "{report}");
    assert!(
        report.contains("expected:") && report.contains("got:"),
        "{report}"
    );
    let w = first_wrong(-100..100, check(|x| x + 1)).unwrap();
    assert_eq!(w.mistake, None);
}

#[test]
fn an_unwritten_exercise_is_one_line() {
    let report = exercise(&EX, 1..100, |_| -> Check {
        // What a student file's `todo!` panics with.
        panic!("not yet implemented: exercise 2: demo::double in src/exercise.rs")
    })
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
    let _ = exercise(&EX, 1..2, |_| {
        seen.borrow_mut().push((yours(2), yours(1)));
        Ok(())
    });
    assert_eq!(seen.borrow()[0], (true, false));
    assert!(yours(1));
}

#[test]
fn skipped_cases_are_never_reported() {
    assert!(exercise(&EX, -1..=1, check(|x| 2 * x)).is_ok());
}
