//! # judge: how the exercises are judged (support, ground floor)
//!
//! *Floor: ground (support). Uses no crate of the workspace; each concept crate's exercise mode and its `tests/exercises.rs` use it.*
//!
//! Every concept crate's `tests/exercises.rs` judges its student file
//! through this crate. Three rules make a judgement a lesson rather than a
//! stack trace:
//!
//! 1. **Each exercise alone.** While exercise `N` is judged, every other
//!    exercise of its crate is the reference solution ([`yours`], which the
//!    crate's exercise-mode functions ask), so exercise 2 can pass
//!    while exercises 1 and 3 are still `todo!`.
//! 2. **The plain case.** Cases come from a proptest strategy, in a fixed
//!    order (the same failing case every run), and are never shrunk: the
//!    report shows the case that failed, not a degenerate one a shrinker
//!    walked to. A case that fails the check's own precondition is skipped
//!    ([`Fault::Skip`]), never reported.
//! 3. **Named mistakes.** A check that finds a wrong answer says what it
//!    expected and got, in the lecture's terms, and where the answer is
//!    the one a classic [`Mistake`] gives, names it with its reason.
//!
//! An exercise still `todo!` is reported in one line, `not written:`
//! and the text of its `todo!` (what `cargo run -p ch15 -- exercises` and
//! CI read).
//!
//! Only tests use this crate, so a plain `cargo build` leaves it out (it is
//! not among the workspace's `default-members`); its own tests are the
//! workspace root's `tests/judge.rs`.

use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, TestRunner};
use std::cell::Cell;
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

/// One exercise, as its student file and its slides name it.
#[derive(Clone, Copy, Debug)]
pub struct Exercise {
    /// The crate whose `src/exercise.rs` holds it.
    pub krate: &'static str,
    /// Its number in that file.
    pub number: u32,
    /// The function the student writes.
    pub function: &'static str,
    /// The slides that explain it, as `"28-29"`.
    pub slides: &'static str,
}

/// A classic mistake: its name, and in one line why it is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mistake {
    /// A few words, as a teaching assistant would say it.
    pub name: &'static str,
    /// Why it is wrong, with the slide that says so.
    pub why: &'static str,
}

/// What a check found wrong with one case.
#[derive(Clone, Debug, PartialEq)]
pub struct Wrong {
    /// The case in the lecture's terms, one `name = value` a line.
    pub input: Vec<String>,
    /// What the right answer is.
    pub expected: String,
    /// What came back.
    pub got: String,
    /// The classic mistake whose answer this is, if any.
    pub mistake: Option<Mistake>,
}

/// Why a check did not accept a case.
#[derive(Clone, Debug, PartialEq)]
pub enum Fault {
    /// The case does not meet the check's precondition: not a failure.
    Skip,
    /// The answer is wrong.
    Wrong(Wrong),
}

/// The result of checking one case.
pub type Check = Result<(), Fault>;

/// The error of a judging test: its `Debug` is the report itself, so that
/// `cargo test` prints it as it is, with no stack trace.
pub struct Verdict(pub String);

impl fmt::Debug for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// A wrong answer: `Err(Fault::Wrong(..))` with the case, expected and
/// got, and the first of `mistakes` that the answer matches (each paired
/// with whether it does).
pub fn wrong(
    input: Vec<String>,
    expected: impl fmt::Debug,
    got: impl fmt::Debug,
    mistakes: &[(Mistake, bool)],
) -> Check {
    Err(Fault::Wrong(Wrong {
        input,
        expected: format!("{expected:?}"),
        got: format!("{got:?}"),
        mistake: mistakes.iter().find(|(_, is)| *is).map(|(m, _)| *m),
    }))
}

thread_local! {
    /// The exercise being judged alone on this thread, if any.
    static ALONE: Cell<Option<u32>> = const { Cell::new(None) };
}

/// Whether exercise `number`, as the crate calls it, is the student's own:
/// true unless another exercise of the crate is being judged alone on
/// this thread (then the reference solution stands in for it).
pub fn yours(number: u32) -> bool {
    ALONE.with(Cell::get).is_none_or(|judged| judged == number)
}

/// How many cases an exercise is judged on.
pub const CASES: u32 = 256;

/// The panic hook stays quiet for a panic caught while judging: the
/// report says what it meant.
fn quiet_while_judging() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if ALONE.with(Cell::get).is_none() {
                previous(info);
            }
        }));
    });
}

/// What one case came to.
enum Outcome {
    Right,
    Skipped,
    Wrong(Wrong),
    Panicked(String),
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_string())
}

/// Runs `check` on the cases of `strategy`, in a fixed order, the
/// exercise judged alone, until one is not right. `Err` is the case's
/// `Debug` and what it came to.
fn first_fault<S: Strategy>(
    number: u32,
    strategy: &S,
    check: &impl Fn(S::Value) -> Check,
) -> Option<(String, Outcome)> {
    quiet_while_judging();
    let config = Config {
        cases: CASES,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        config,
        proptest::test_runner::TestRng::deterministic_rng(
            proptest::test_runner::RngAlgorithm::ChaCha,
        ),
    );
    let (mut right, mut tries) = (0, 0);
    while right < CASES && tries < 64 * CASES {
        tries += 1;
        let Ok(tree) = strategy.new_tree(&mut runner) else {
            continue; // the strategy's own filter gave up on this draw
        };
        let case = tree.current();
        let shown = format!("{case:?}");
        ALONE.with(|a| a.set(Some(number)));
        let outcome = catch_unwind(AssertUnwindSafe(|| check(case)));
        ALONE.with(|a| a.set(None));
        let outcome = match outcome {
            Ok(Ok(())) => Outcome::Right,
            Ok(Err(Fault::Skip)) => Outcome::Skipped,
            Ok(Err(Fault::Wrong(w))) => Outcome::Wrong(w),
            Err(payload) => Outcome::Panicked(panic_text(&*payload)),
        };
        match outcome {
            Outcome::Right => right += 1,
            Outcome::Skipped => {}
            fault => return Some((shown, fault)),
        }
    }
    None
}

/// The first wrong answer `check` finds on the cases of `strategy`, with
/// every exercise of the crate the reference's meanwhile (so a planted
/// mistake may be built on the reference): what a mutation test of a
/// diagnosis looks at. `None` if every case is right (or one panics).
pub fn first_wrong<S: Strategy>(strategy: S, check: impl Fn(S::Value) -> Check) -> Option<Wrong> {
    match first_fault(EVERY_EXERCISE_THE_REFERENCE, &strategy, &check) {
        Some((_, Outcome::Wrong(w))) => Some(w),
        _ => None,
    }
}

/// Asserts that a planted mistake was caught and named: `found` (what
/// [`first_wrong`] found) is a wrong answer recognised as `mistake`.
#[track_caller]
pub fn named(found: Option<Wrong>, mistake: Mistake) {
    let found = found.expect("the planted mistake passed the check");
    assert_eq!(found.mistake, Some(mistake), "{found:?}");
}

/// No exercise has this number: judged "alone", it makes every exercise
/// the reference's.
const EVERY_EXERCISE_THE_REFERENCE: u32 = u32::MAX;

/// Judges exercise `ex` on the cases of `strategy`: `Ok` if `check`
/// accepts every one, else the report of the first it does not.
pub fn exercise<S: Strategy>(
    ex: &Exercise,
    strategy: S,
    check: impl Fn(S::Value) -> Check,
) -> Result<(), Verdict> {
    let Some((case, outcome)) = first_fault(ex.number, &strategy, &check) else {
        return Ok(());
    };
    Err(Verdict(report(ex, &case, outcome)))
}

fn report(ex: &Exercise, case: &str, outcome: Outcome) -> String {
    let Exercise {
        krate,
        number,
        function,
        slides,
    } = *ex;
    let title = format!("exercise {number} of {krate}, `{function}` (slides {slides})");
    let hint = format!("a hint: cargo run -p ch15 -- hint {krate} {number}");
    match outcome {
        Outcome::Panicked(text) => {
            if let Some(todo) = text.strip_prefix("not yet implemented: ") {
                if todo.starts_with(&format!("exercise {number}:")) {
                    return format!("not written: {todo}");
                }
                return format!(
                    "{title}: it called another exercise that is not written yet ({todo});\n\
                     call it as `crate::{{name}}`, which is the reference while this one is judged alone"
                );
            }
            format!("{title}: panicked: {text}\n  on the case {case}\n{hint}")
        }
        Outcome::Wrong(w) => {
            let mut out = format!("{title}: wrong answer\n");
            for (k, line) in w.input.iter().enumerate() {
                let label = if k == 0 {
                    "  input:    "
                } else {
                    "            "
                };
                out += &format!("{label}{line}\n");
            }
            out += &format!("  expected: {}\n  got:      {}\n", w.expected, w.got);
            match w.mistake {
                Some(m) => out += &format!("  a classic mistake: {}. {}\n", m.name, m.why),
                None => out += &format!("  {hint}\n"),
            }
            out.trim_end().to_string()
        }
        Outcome::Right | Outcome::Skipped => unreachable!("only faults are reported"),
    }
}
