//! `cargo run -p ch15 -- exercises`: every exercise of the lecture with its
//! status, found by running each concept crate's tests against the
//! student's file, and the one to do next (what rustlings does for its
//! exercises, here for this lecture).

use std::path::Path;
use std::process::Command;

/// The concept crates with exercises, in the order the lecture teaches them.
pub const CRATES: [&str; 7] = [
    "affine",
    "barycentric",
    "rational",
    "clipping",
    "normals",
    "cubemap",
    "reflection",
];

/// One exercise of a student file.
#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    /// Its number in its crate.
    pub number: u32,
    /// The function to write.
    pub function: String,
}

/// How an exercise stands after its crate's tests ran in exercise mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Still the student file's stub (its `todo` macro fires).
    NotWritten,
    /// Written, but a test that judges it fails.
    Failing,
    /// Every test that judges it passes.
    Passing,
}

/// The exercises of a student file: each `/// Exercise N` doc comment and
/// the `pub fn` it documents.
pub fn exercises_in(student_file: &str) -> Vec<Exercise> {
    let mut out = Vec::new();
    let mut number = None;
    for line in student_file.lines().map(str::trim) {
        if let Some(rest) = line.strip_prefix("/// Exercise ") {
            number = rest
                .split(|c: char| !c.is_ascii_digit())
                .next()
                .and_then(|n| n.parse().ok());
        } else if let (Some(n), Some(rest)) = (number, line.strip_prefix("pub fn ")) {
            let function = rest.split(['<', '(']).next().unwrap_or(rest).to_string();
            out.push(Exercise {
                number: n,
                function,
            });
            number = None;
        }
    }
    out
}

/// The exercise numbers a test's name says it judges:
/// `exercise_2_...` judges 2, `exercise_1_and_3_...` judges 1 and 3.
fn judged(test: &str) -> Vec<u32> {
    let numbers = test.strip_prefix("exercise_").unwrap_or("");
    numbers
        .split('_')
        .take_while(|w| *w == "and" || w.parse::<u32>().is_ok())
        .filter_map(|w| w.parse().ok())
        .collect()
}

/// The status of exercise `n` from the output of `cargo test` in exercise
/// mode: not written if its `todo!` fired; failing if a failed test judges
/// it and no other exercise that test judges is still unwritten (whose
/// `todo!` would explain the failure); passing otherwise. Failed tests are
/// the names cargo lists, one a line and indented, under `failures:`.
pub fn status(n: u32, output: &str) -> Status {
    let unwritten = |k: u32| output.contains(&format!("not yet implemented: exercise {k}:"));
    if unwritten(n) {
        return Status::NotWritten;
    }
    let blames_n = |test: &str| {
        let judges = judged(test);
        judges.contains(&n) && !judges.iter().any(|&k| k != n && unwritten(k))
    };
    let failed = output
        .lines()
        .filter(|l| l.starts_with("    ") && !l.trim().contains(' '))
        .map(str::trim);
    if failed.into_iter().any(blames_n) {
        Status::Failing
    } else {
        Status::Passing
    }
}

/// Runs every crate's tests in exercise mode and prints the list; returns
/// whether every exercise passes.
pub fn run(root: &Path) -> Result<bool, String> {
    let mut next: Option<(String, Exercise)> = None;
    say!("{:<12} {:<3} {:<24} status", "crate", "#", "function");
    for name in CRATES {
        let student = root.join("crates").join(name).join("src/exercise.rs");
        let text = std::fs::read_to_string(&student)
            .map_err(|e| format!("cannot read {}: {e}", student.display()))?;
        eprintln!("testing {name} in exercise mode ...");
        let output = Command::new(env!("CARGO"))
            .args([
                "test",
                "-q",
                "-p",
                name,
                "--features",
                "exercise",
                "--no-fail-fast",
            ])
            .current_dir(root)
            .output()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        let log = format!(
            "{}{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
        let compiled = !log.contains("error: could not compile");
        for ex in exercises_in(&text) {
            let st = if compiled {
                status(ex.number, &log)
            } else {
                Status::Failing
            };
            let shown = match (st, compiled) {
                (_, false) => "does not compile",
                (Status::NotWritten, _) => "not written (todo!)",
                (Status::Failing, _) => "FAILING",
                (Status::Passing, _) => "passing",
            };
            say!("{name:<12} {:<3} {:<24} {shown}", ex.number, ex.function);
            if st != Status::Passing && next.is_none() {
                next = Some((name.to_string(), ex));
            }
        }
    }
    match next {
        Some((name, ex)) => {
            say!();
            say!(
                "next: exercise {} of {name}, `{}` in crates/{name}/src/exercise.rs",
                ex.number,
                ex.function
            );
            say!("      its task and a hint are in its doc comment; check it with");
            say!(
                "      cargo test -p {name} --features exercise exercise_{}",
                ex.number
            );
            Ok(false)
        }
        None => {
            say!();
            say!("every exercise passes: well done");
            Ok(true)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const STUDENT: &str = "\
/// Exercise 1 (slide 13): the interpolant.
pub fn interpolant_2d(points: [DVec2; 3]) -> Option<AffineFunction2> {
/// Exercise 2 (slide 12): rows.
pub fn eval_row<const N: usize>(f: &AffineFunction2) {
";

    #[test]
    fn the_student_file_lists_its_exercises() {
        let e = exercises_in(STUDENT);
        assert_eq!(
            e,
            [
                Exercise {
                    number: 1,
                    function: "interpolant_2d".into()
                },
                Exercise {
                    number: 2,
                    function: "eval_row".into()
                },
            ]
        );
    }

    #[test]
    fn statuses_come_from_the_test_output() {
        let out = "thread 'x' panicked at src/exercise.rs:3:5:\nnot yet implemented: exercise 2: affine::eval_row in ...\n\
                   failures:\n    exercise_1_and_3_never_return_nan\n    exercise_2_rows\n\ntest result: FAILED.";
        assert_eq!(status(2, out), Status::NotWritten);
        // exercise_1_and_3_... fails, and neither 1 nor 3 is unwritten.
        assert_eq!(status(1, out), Status::Failing);
        assert_eq!(status(3, out), Status::Failing);
        assert_eq!(status(4, out), Status::Passing);
        // A test of 1 and 2 failing while 2 is still unwritten does not blame 1.
        let out = "not yet implemented: exercise 2: x\nfailures:\n    exercise_1_and_2_both\n";
        assert_eq!(status(1, out), Status::Passing);
    }
}
