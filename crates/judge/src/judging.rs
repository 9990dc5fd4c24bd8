//! Judging one exercise: its cases in order, the first that is not right,
//! and the name of the mistake it is, if it is one.

use crate::{ALONE, Exercise, Mistake};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::Cell;
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

/// What a check found wrong with one case.
#[derive(Clone, Debug, PartialEq)]
pub struct Wrong {
    /// The case in the lecture's terms, one `name = value` a line.
    pub input: Vec<String>,
    /// What the right answer is.
    pub expected: String,
    /// What came back.
    pub got: String,
    /// How close counts as equal, and why, where answers are compared
    /// with a tolerance.
    pub within: Option<String>,
    /// The catalogued mistakes whose answer this is, on this case alone.
    pub matches: Vec<Mistake>,
    /// The judge's diagnosis over every case: the mistake whose model the
    /// answer agrees with everywhere, if any.
    pub mistake: Option<Mistake>,
}

/// Why a check did not accept a case.
#[derive(Clone, Debug, PartialEq)]
pub enum Fault {
    /// The case does not meet the check's precondition: not a failure.
    Skip,
    /// The answer is wrong.
    Wrong(Box<Wrong>),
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
/// got, and each of `mistakes` paired with whether this answer is that
/// mistake's on this case.
pub fn wrong(
    input: Vec<String>,
    expected: impl fmt::Debug,
    got: impl fmt::Debug,
    mistakes: &[(Mistake, bool)],
) -> Check {
    Err(Fault::Wrong(Box::new(Wrong {
        input,
        expected: format!("{expected:?}"),
        got: format!("{got:?}"),
        within: None,
        matches: mistakes
            .iter()
            .filter(|(_, is)| *is)
            .map(|(m, _)| *m)
            .collect(),
        mistake: None,
    })))
}

/// [`wrong`] for answers compared with a tolerance: `within` says how
/// close counts as equal and why, and the report shows it.
pub fn wrong_within(
    within: &str,
    input: Vec<String>,
    expected: impl fmt::Debug,
    got: impl fmt::Debug,
    mistakes: &[(Mistake, bool)],
) -> Check {
    let mut check = wrong(input, expected, got, mistakes);
    if let Err(Fault::Wrong(w)) = &mut check {
        w.within = Some(within.to_string());
    }
    check
}

/// How many generated cases an exercise is judged on, after its fixed ones.
pub const CASES: u32 = 256;

/// An exercise's cases: the fixed ones written by hand (each clause of its
/// task reached, boundary cases included), judged first, then [`CASES`]
/// drawn from `random` in a fixed order.
pub struct Cases<S: Strategy> {
    /// Written by hand, judged first.
    pub fixed: Vec<S::Value>,
    /// Drawn after them.
    pub random: S,
}

/// The cases `fixed`, then [`CASES`] drawn from `random`.
pub fn cases<S: Strategy>(fixed: impl IntoIterator<Item = S::Value>, random: S) -> Cases<S> {
    Cases {
        fixed: fixed.into_iter().collect(),
        random,
    }
}

impl<S: Strategy> From<S> for Cases<S> {
    fn from(random: S) -> Self {
        cases([], random)
    }
}

impl<S: Strategy> Cases<S>
where
    S::Value: Clone,
{
    /// Every case, in the order judged (the same every run).
    fn all(&self) -> Vec<S::Value> {
        let config = Config {
            failure_persistence: None,
            ..Config::default()
        };
        let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
        let mut runner = TestRunner::new_with_rng(config, rng);
        let mut out = self.fixed.clone();
        let mut tries = 0;
        while out.len() < self.fixed.len() + CASES as usize && tries < 64 * CASES {
            tries += 1;
            // A draw the strategy's own filter gave up on is drawn again.
            if let Ok(tree) = self.random.new_tree(&mut runner) {
                out.push(tree.current());
            }
        }
        out
    }
}

/// A catalogued mistake and its model: the exercise's check applied to
/// the mistaken answer (so the judge can see where the model is wrong, and
/// what it answers there).
pub type Model<'a, C> = (Mistake, Box<dyn Fn(C) -> Check + 'a>);

/// The [`Model`] of `mistake`: `check` is the exercise's check of the
/// mistaken answer.
pub fn model<'a, C>(mistake: Mistake, check: impl Fn(C) -> Check + 'a) -> Model<'a, C> {
    (mistake, Box::new(check))
}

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

/// No exercise has this number: judged "alone", it makes every exercise
/// the reference's.
const EVERY_EXERCISE_THE_REFERENCE: u32 = u32::MAX;

/// `check` on one case, exercise `number` judged alone meanwhile.
fn one<C>(number: u32, check: &dyn Fn(C) -> Check, case: C) -> Outcome {
    quiet_while_judging();
    ALONE.with(|a| a.set(Some(number)));
    let outcome = catch_unwind(AssertUnwindSafe(|| check(case)));
    ALONE.with(|a| a.set(None));
    match outcome {
        Ok(Ok(())) => Outcome::Right,
        Ok(Err(Fault::Skip)) => Outcome::Skipped,
        Ok(Err(Fault::Wrong(w))) => Outcome::Wrong(*w),
        Err(payload) => Outcome::Panicked(panic_text(&*payload)),
    }
}

/// The first of `models` the answer agrees with on every case: wrong
/// exactly where the model is wrong (at least once), and there the
/// model's answer (the mistake among the check's matches).
fn diagnosis<C: Clone>(cases: &[C], answers: &[Outcome], models: &[Model<C>]) -> Option<Mistake> {
    models.iter().find_map(|(mistake, check)| {
        let mut discriminating = 0;
        for (case, answer) in cases.iter().zip(answers) {
            let model = one(EVERY_EXERCISE_THE_REFERENCE, &**check, case.clone());
            match (model, answer) {
                (_, Outcome::Skipped) | (Outcome::Right | Outcome::Skipped, Outcome::Right) => {}
                (Outcome::Wrong(_), Outcome::Wrong(w)) if w.matches.contains(mistake) => {
                    discriminating += 1;
                }
                _ => return None,
            }
        }
        (discriminating > 0).then_some(*mistake)
    })
}

/// Judges `check` on every case, exercise `number` alone: the first case
/// that is not right (its `Debug`) and what it came to, a wrong answer
/// with its diagnosis among `models`.
fn first_fault<C: Clone + fmt::Debug>(
    number: u32,
    cases: &[C],
    check: &dyn Fn(C) -> Check,
    models: &[Model<C>],
) -> Option<(String, Outcome)> {
    let mut answers = Vec::with_capacity(cases.len());
    for case in cases {
        let answer = one(number, check, case.clone());
        if matches!(answer, Outcome::Right | Outcome::Skipped) {
            answers.push(answer);
            continue;
        }
        let shown = format!("{case:?}");
        let Outcome::Wrong(mut w) = answer else {
            return Some((shown, answer));
        };
        let k = answers.len();
        answers.push(Outcome::Right); // stands in for the one found; replaced below
        answers.extend(cases[k + 1..].iter().map(|c| one(number, check, c.clone())));
        answers[k] = Outcome::Wrong(w.clone());
        w.mistake = diagnosis(cases, &answers, models);
        return Some((shown, Outcome::Wrong(w)));
    }
    None
}

/// The first wrong answer `check` finds on `cases`, named as the judge
/// names it among `models`, with every exercise of the crate the
/// reference's meanwhile (so a planted mistake may be built on the
/// reference): what the catalogue's own tests look at. `None` if every
/// case is right (or one panics).
pub fn diagnose<S: Strategy>(
    cases: &Cases<S>,
    check: impl Fn(S::Value) -> Check,
    models: &[Model<S::Value>],
) -> Option<Wrong>
where
    S::Value: Clone,
{
    let all = cases.all();
    match first_fault(EVERY_EXERCISE_THE_REFERENCE, &all, &check, models) {
        Some((_, Outcome::Wrong(w))) => Some(w),
        _ => None,
    }
}

/// The first wrong answer `check` finds on `cases`, unnamed: what a
/// mutation test of a task's clause looks at.
pub fn first_wrong<S: Strategy>(
    cases: &Cases<S>,
    check: impl Fn(S::Value) -> Check,
) -> Option<Wrong>
where
    S::Value: Clone,
{
    diagnose(cases, check, &[])
}

/// Asserts that each of `models`, judged as a student's answer, is caught
/// and given its own name, and that its nearest miss is not: the answer
/// that is the model's on the model's first wrong case and right on every
/// other (the catalogue's mutation tests). With `JUDGE_CATALOGUE` set it
/// prints each mistake's discriminating cases: how many of the cases the
/// model is wrong on, and the first.
#[track_caller]
pub fn assert_each_named<S: Strategy>(cases: &Cases<S>, models: &[Model<S::Value>])
where
    S::Value: Clone,
{
    let all = cases.all();
    for (mistake, check) in models {
        let answers: Vec<Outcome> = all
            .iter()
            .map(|c| one(EVERY_EXERCISE_THE_REFERENCE, &**check, c.clone()))
            .collect();
        let wrong: Vec<usize> = (0..all.len())
            .filter(|&k| matches!(answers[k], Outcome::Wrong(_)))
            .collect();
        let Some(&first) = wrong.first() else {
            panic!("the model of {:?} passed", mistake.name);
        };
        assert_eq!(
            diagnosis(&all, &answers, models),
            Some(*mistake),
            "the model of {:?} is not given its name: {:?}",
            mistake.name,
            all[first]
        );
        assert!(
            wrong.len() >= 2,
            "{:?} has one discriminating case only: an answer wrong there alone could not be told from it",
            mistake.name
        );
        let mut near_miss: Vec<Outcome> = answers
            .iter()
            .map(|a| match a {
                Outcome::Skipped => Outcome::Skipped,
                _ => Outcome::Right,
            })
            .collect();
        near_miss[first] = one(EVERY_EXERCISE_THE_REFERENCE, &**check, all[first].clone());
        assert_ne!(
            diagnosis(&all, &near_miss, models),
            Some(*mistake),
            "{:?}: an answer wrong on its first case alone gets its name",
            mistake.name
        );
        if std::env::var_os("JUDGE_CATALOGUE").is_some() {
            eprintln!(
                "catalogue: {:?}: wrong on {} of {} cases ({} fixed), first {:?}",
                mistake.name,
                wrong.len(),
                all.len(),
                cases.fixed.len(),
                all[first]
            );
        }
    }
}

/// Asserts that a near miss of `mistake` (an answer that agrees with its
/// model on the first case it fails, and is wrong another way elsewhere)
/// is caught and *not* given that name.
#[track_caller]
pub fn assert_not_named<S: Strategy>(
    cases: &Cases<S>,
    near_miss: impl Fn(S::Value) -> Check,
    models: &[Model<S::Value>],
    mistake: Mistake,
) where
    S::Value: Clone,
{
    let found = diagnose(cases, near_miss, models).expect("the near miss passed");
    assert!(
        found.matches.contains(&mistake),
        "not a near miss of {:?}: its first failing case is not that mistake's answer: {found:?}",
        mistake.name
    );
    assert_ne!(found.mistake, Some(mistake), "{found:?}");
}

/// Judges exercise `ex` on `cases`: `Ok` if `check` accepts every one,
/// else the report of the first it does not, its mistake named among
/// `models` where the answer is that mistake's.
pub fn exercise<S: Strategy>(
    ex: &Exercise,
    cases: impl Into<Cases<S>>,
    check: impl Fn(S::Value) -> Check,
    models: &[Model<S::Value>],
) -> Result<(), Verdict>
where
    S::Value: Clone,
{
    let all = cases.into().all();
    match first_fault(ex.number, &all, &check, models) {
        None => Ok(()),
        Some((case, outcome)) => Err(Verdict(report(ex, &case, outcome))),
    }
}

fn report(ex: &Exercise, case: &str, outcome: Outcome) -> String {
    let Exercise {
        krate,
        number,
        function,
        slides,
        ..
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
            format!("{title}: panicked: {text}\n  on the case {case}\n  {hint}")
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
            if let Some(within) = &w.within {
                out += &format!("  (equal means within {within})\n");
            }
            match w.mistake {
                Some(m) => out += &format!("  a classic mistake: {}. {}\n", m.name, m.why),
                None => {
                    out += "  not one of the classic mistakes the judge knows: compare your steps with the task\n";
                    out += &format!("  {hint}\n");
                }
            }
            out.trim_end().to_string()
        }
        Outcome::Right | Outcome::Skipped => unreachable!("only faults are reported"),
    }
}
