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
    /// The student file does not compile.
    DoesNotCompile,
}

impl Status {
    /// The word `--json` gives it.
    pub fn word(self) -> &'static str {
        match self {
            Status::NotWritten => "not_written",
            Status::Failing => "failing",
            Status::Passing => "passing",
            Status::DoesNotCompile => "does_not_compile",
        }
    }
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

/// How exercise `n` stands, from the output of its crate's
/// `tests/exercises.rs` in exercise mode (the `judge` crate's words): not
/// written if its test says so, failing if its test `exercise_N_...` is
/// among the failures cargo lists (one a line, indented, under
/// `failures:`), passing otherwise.
pub fn status(n: u32, output: &str) -> Status {
    if output.contains(&format!("not written: exercise {n}:")) {
        return Status::NotWritten;
    }
    let test = format!("exercise_{n}_");
    let failed = output
        .lines()
        .filter(|l| l.starts_with("    ") && !l.trim().contains(' '))
        .any(|l| l.trim().starts_with(&test));
    if failed {
        Status::Failing
    } else {
        Status::Passing
    }
}

/// The cargo that runs the tests: the one that built this binary, or
/// `CH15_CARGO` (the runner's own tests put a stand-in there).
fn cargo() -> std::ffi::OsString {
    std::env::var_os("CH15_CARGO").unwrap_or_else(|| env!("CARGO").into())
}

/// The crates named in `filter` (all of them when it is empty), in
/// lecture order; `Err` names one that has no exercises.
pub fn chosen(filter: &[String]) -> Result<Vec<&'static str>, String> {
    for name in filter {
        if !CRATES.contains(&name.as_str()) {
            return Err(format!(
                "no crate `{name}` has exercises (they are: {})",
                CRATES.join(", ")
            ));
        }
    }
    Ok(CRATES
        .iter()
        .copied()
        .filter(|c| filter.is_empty() || filter.iter().any(|f| f == c))
        .collect())
}

/// Every exercise of `crates` with its status: each crate's
/// `tests/exercises.rs` run once in exercise mode.
pub fn statuses(
    root: &Path,
    crates: &[&str],
) -> Result<Vec<(&'static str, Exercise, Status)>, String> {
    let mut out = Vec::new();
    for (k, &name) in crates.iter().enumerate() {
        let name: &'static str = CRATES.iter().copied().find(|c| *c == name).unwrap_or("?");
        let student = root.join("crates").join(name).join("src/exercise.rs");
        let text = std::fs::read_to_string(&student)
            .map_err(|e| format!("cannot read {}: {e}", student.display()))?;
        eprintln!(
            "[{}/{}] building and judging {name} ...",
            k + 1,
            crates.len()
        );
        let output = Command::new(cargo())
            .args([
                "test",
                "-q",
                "-p",
                name,
                "--features",
                "exercise",
                "--test",
                "exercises",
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
                Status::DoesNotCompile
            };
            out.push((name, ex, st));
        }
    }
    Ok(out)
}

/// The statuses as JSON: an array of `{"crate", "number", "function",
/// "status"}`.
pub fn json(statuses: &[(&str, Exercise, Status)]) -> String {
    let rows: Vec<String> = statuses
        .iter()
        .map(|(c, ex, st)| {
            format!(
                "  {{\"crate\": \"{c}\", \"number\": {}, \"function\": \"{}\", \"status\": \"{}\"}}",
                ex.number,
                ex.function,
                st.word()
            )
        })
        .collect();
    format!("[\n{}\n]", rows.join(",\n"))
}

/// Runs the exercises of `filter` (every crate when empty) and prints the
/// list, or JSON; returns whether every exercise passes.
pub fn run(root: &Path, filter: &[String], as_json: bool) -> Result<bool, String> {
    let crates = chosen(filter)?;
    let all = statuses(root, &crates)?;
    if as_json {
        say!("{}", json(&all));
        return Ok(all.iter().all(|(_, _, st)| *st == Status::Passing));
    }
    let done = report(&crates, &all);
    reward(root, &crates, &all);
    Ok(done)
}

/// The crates of `crates` whose exercises all pass.
pub fn passing<'a>(crates: &[&'a str], all: &[(&str, Exercise, Status)]) -> Vec<&'a str> {
    crates
        .iter()
        .copied()
        .filter(|c| {
            all.iter()
                .filter(|(k, _, _)| k == c)
                .all(|(_, _, st)| *st == Status::Passing)
        })
        .collect()
}

/// [`compare`] for each crate of `crates` whose exercises all pass; a
/// picture that cannot be drawn is said in one line, not an error.
pub fn reward(root: &Path, crates: &[&str], all: &[(&str, Exercise, Status)]) {
    for c in passing(crates, all) {
        if let Err(e) = compare(root, c) {
            say!("{e}");
        }
    }
}

/// A student's report: the list, a word for each crate whose exercises
/// all pass, and the next step; whether every exercise passes.
pub fn report(crates: &[&str], all: &[(&str, Exercise, Status)]) -> bool {
    say!("{:<12} {:<3} {:<24} status", "crate", "#", "function");
    for (name, ex, st) in all {
        let shown = match st {
            Status::DoesNotCompile => "does not compile",
            Status::NotWritten => "not written (todo!)",
            Status::Failing => "FAILING",
            Status::Passing => "passing",
        };
        say!("{name:<12} {:<3} {:<24} {shown}", ex.number, ex.function);
    }
    for name in passing(crates, all) {
        say!();
        say!("{name}: every exercise passes. Your own picture, drawn with your code:");
        say!("      cargo run -p {name} --features exercise");
        say!("      and beside the reference's (below): cargo run -p ch15 -- compare {name}");
    }
    match all.iter().find(|(_, _, st)| *st != Status::Passing) {
        Some((name, ex, _)) => {
            say!();
            say!(
                "next: exercise {} of {name}, `{}` in crates/{name}/src/exercise.rs",
                ex.number,
                ex.function
            );
            say!("      its task is in its doc comment; check it with");
            say!(
                "      cargo test -p {name} --features exercise exercise_{}",
                ex.number
            );
            say!(
                "      a hint, one level more each time: cargo run -p ch15 -- hint {name} {}",
                ex.number
            );
            false
        }
        None => {
            say!();
            say!("every exercise passes: well done");
            true
        }
    }
}

/// The reward: `krate`'s two raw panels drawn with the student's code
/// (`--features exercise`) and with the reference, under `out/compare/`,
/// and the number of pixels that differ (0 for a correct solution). The
/// binaries are the ones the tests built (the dev profile): no build of
/// their own.
pub fn compare(root: &Path, krate: &str) -> Result<(), String> {
    chosen(&[krate.to_string()])?;
    let dir = root.join("out/compare");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut differing = 0;
    for panel in ["affine", "correct"] {
        let mut pictures = Vec::new();
        let sides: [(&str, &str, &[&str]); 2] = [
            ("yours", "your code", &["--features", "exercise"]),
            ("reference", "the reference", &[]),
        ];
        for (name, who, features) in sides {
            let out = dir.join(format!("{krate}-{panel}-{name}.png"));
            eprintln!("drawing the {panel} panel of {krate} with {who} ...");
            let run = Command::new(cargo())
                .args(["run", "-q", "-p", krate])
                .args(features)
                .args(["--", "--panel", panel, "--out"])
                .arg(&out)
                .current_dir(root)
                .output()
                .map_err(|e| format!("cannot run cargo: {e}"))?;
            if !run.status.success() {
                let err = String::from_utf8_lossy(&run.stderr);
                let lines = || err.lines().map(str::trim).filter(|l| !l.is_empty());
                let why = lines()
                    .find(|l| l.starts_with("not yet implemented"))
                    .or_else(|| lines().rfind(|l| !l.starts_with("note:")))
                    .unwrap_or("it failed");
                return Err(format!("{krate} with {who} could not draw: {why}"));
            }
            let image = canvas::read_file(&out)
                .and_then(|bytes| image::load_from_memory(&bytes).map_err(|e| e.to_string()))
                .map_err(|e| format!("cannot read {}: {e}", out.display()))?;
            pictures.push((out, image.to_rgba16()));
        }
        let (yours, reference) = (&pictures[0].1, &pictures[1].1);
        let n = if yours.dimensions() != reference.dimensions() {
            (reference.width() * reference.height()) as usize
        } else {
            yours
                .pixels()
                .zip(reference.pixels())
                .filter(|(a, b)| a != b)
                .count()
        };
        say!(
            "{krate} {panel:<8} {n} pixels differ (out/compare/{krate}-{panel}-yours.png, -reference.png)"
        );
        differing += n;
    }
    if differing == 0 {
        say!("your {krate} draws the reference's pictures exactly");
    }
    Ok(())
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
        let out = "---- exercise_2_eval_row stdout ----\nError: not written: exercise 2: affine::eval_row in ...\n\
                   failures:\n    exercise_1_interpolant_2d\n    exercise_2_eval_row\n\ntest result: FAILED.";
        assert_eq!(status(2, out), Status::NotWritten);
        assert_eq!(status(1, out), Status::Failing);
        assert_eq!(status(3, out), Status::Passing);
    }

    #[test]
    fn a_crate_filter_names_crates_with_exercises() {
        assert_eq!(chosen(&[]).unwrap().len(), CRATES.len());
        assert_eq!(
            chosen(&["rational".into(), "affine".into()]).unwrap(),
            ["affine", "rational"]
        );
        assert!(
            chosen(&["canvas".into()])
                .unwrap_err()
                .contains("no crate `canvas`")
        );
    }

    #[test]
    fn json_has_one_object_per_exercise() {
        let ex = Exercise {
            number: 3,
            function: "smooth".into(),
        };
        let text = json(&[("rational", ex, Status::NotWritten)]);
        assert_eq!(
            text,
            "[\n  {\"crate\": \"rational\", \"number\": 3, \"function\": \"smooth\", \"status\": \"not_written\"}\n]"
        );
    }
}
