//! # judge: how the exercises are judged (support, ground floor)
//!
//! *Floor: ground (support). Uses no crate of the workspace; each concept
//! crate names its exercises with it (its `EXERCISES` registry) and its
//! `tests/exercises.rs` judges them with it.*
//!
//! Every concept crate's `tests/exercises.rs` judges its student file
//! through this crate. Four rules make a judgement a lesson rather than a
//! stack trace, and one a student can trust:
//!
//! 1. **Each exercise alone.** While exercise `N` is judged, every other
//!    exercise of its crate is the reference solution ([`yours`], which the
//!    crate's exercise-mode functions ask), so exercise 2 can pass
//!    while exercises 1 and 3 are still `todo!`.
//! 2. **Every clause reached.** An exercise is judged first on fixed cases
//!    written by hand, one or more for each clause of its task (the
//!    boundary cases a generator never draws: a zero vector, a vertical
//!    triangle, `w = 0`, a tie), then on generated ones, in a fixed order
//!    (the same failing case every run), never shrunk: the report shows the
//!    case that failed, not one a shrinker walked to. A case that fails the
//!    check's own precondition is skipped ([`Fault::Skip`]), never reported.
//! 3. **A mistake named only when it is that mistake.** Each classic
//!    [`Mistake`] comes with its *model*, the mistaken answer itself. A
//!    wrong answer gets the mistake's name only when it agrees with the
//!    model on every case judged: wrong exactly where the model is wrong,
//!    and there the model's answer. One failing case in common is not
//!    enough; an answer that is wrong in a way the catalogue does not know
//!    is told so, with its case and the hint.
//! 4. **One registry.** Each concept crate names its exercises once, in its
//!    `EXERCISES` table of [`Exercise`]s (number, function, slides, hints):
//!    its tests, `cargo run -p ch15 -- exercises` and `ch15 hint` all read
//!    it, never the student's comments.
//!
//! An exercise still `todo!` is reported in one line, `not written:`
//! and the text of its `todo!` (what `cargo run -p ch15 -- exercises` and
//! CI read).
//!
//! Without its `cases` feature (on by default) the crate is only the
//! registry's types and [`yours`]: what the concept crates' libraries use,
//! with no proptest in a plain build. Its own tests are the workspace
//! root's `tests/judge.rs`.

use std::cell::Cell;

#[cfg(feature = "cases")]
mod judging;
#[cfg(feature = "cases")]
pub use judging::*;

/// One exercise, as its crate's registry names it: the one place it is
/// named.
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
    /// Its hints, from a nudge to nearly the answer (`ch15 hint`).
    pub hints: &'static [&'static str],
}

impl Exercise {
    /// The name of the test that judges it: `exercise_{number}_{function}`.
    pub fn test_name(&self) -> String {
        format!("exercise_{}_{}", self.number, self.function)
    }
}

/// The exercise of `registry` whose function is `function`.
///
/// # Panics
///
/// If there is none: a test that names an exercise its crate does not
/// list is a bug of the workspace, found by that test.
pub fn find(registry: &'static [Exercise], function: &str) -> &'static Exercise {
    registry
        .iter()
        .find(|e| e.function == function)
        .unwrap_or_else(|| panic!("no exercise `{function}` in the registry"))
}

/// A classic mistake: its name, and in one line why it is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mistake {
    /// A few words, as a teaching assistant would say it.
    pub name: &'static str,
    /// Why it is wrong, with the slide that says so.
    pub why: &'static str,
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
