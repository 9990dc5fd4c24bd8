//! `cargo run -p ch15 -- exercises`: every exercise of the lecture with its
//! status, found by judging each exercise of each concept crate alone
//! against the student's file, and the one to do next (what rustlings does
//! for its exercises, here for this lecture). The exercises are the
//! crates' own registries (`EXERCISES`), never the student's comments.

use crate::harness::{self, Judged, Status};
pub use crate::registry::{
    CRATES, chosen, crate_dir, reference_file, registry, student_files, student_paths, written_in,
};
use judge::Exercise;
use std::path::Path;
use std::time::Duration;

/// How long one exercise's test may run, after the build, by default.
pub const TIME_LIMIT: Duration = Duration::from_secs(20);

/// One exercise and how it stands.
pub struct Row {
    /// The exercise, from its crate's registry.
    pub exercise: &'static Exercise,
    /// Its status.
    pub status: Status,
    /// The judge's report, or what stopped it; empty when passing.
    pub report: String,
}

/// Every exercise of `crates` with its status: each crate's tests built
/// once on the student file, then each exercise's test run alone, for at
/// most `limit`.
pub fn statuses(root: &Path, crates: &[&str], limit: Duration) -> Result<Vec<Row>, String> {
    let mut out = Vec::new();
    for (k, &name) in crates.iter().enumerate() {
        let exercises = registry(name).ok_or_else(|| format!("no crate `{name}` has exercises"))?;
        eprintln!(
            "[{}/{}] building and judging {name} ...",
            k + 1,
            crates.len()
        );
        let unreadable = student_files(root, name).into_iter().find_map(|student| {
            match std::fs::metadata(&student) {
                // The compiler (or the judge) would wait forever on a FIFO.
                Ok(m) if !m.is_file() => Some(format!(
                    "{}: not a regular file (the student file must be one)",
                    student.display()
                )),
                Err(e) => Some(format!("{}: {e}", student.display())),
                Ok(_) => None,
            }
        });
        let built = match unreadable {
            Some(why) => Err(Ok(why)),
            None => harness::build(root, name),
        };
        match built {
            Ok(exe) => {
                let dir = crate_dir(root, name);
                for ex in exercises {
                    let Judged { status, report } =
                        harness::judge(&exe, &dir, &ex.test_name(), limit);
                    out.push(Row {
                        exercise: ex,
                        status,
                        report,
                    });
                }
            }
            Err(Ok(error)) => out.extend(exercises.iter().map(|ex| Row {
                exercise: ex,
                status: Status::DoesNotCompile,
                report: error.clone(),
            })),
            Err(Err(cannot)) => return Err(cannot),
        }
    }
    Ok(out)
}

/// The statuses as JSON: an array of `{"crate", "number", "function",
/// "status", "report"}` (`report` empty when passing).
pub fn json(rows: &[Row]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "  {{\"crate\": \"{}\", \"number\": {}, \"function\": \"{}\", \"status\": \"{}\", \"report\": {}}}",
                r.exercise.krate,
                r.exercise.number,
                r.exercise.function,
                r.status.word(),
                scenes::inspection::json_string(&r.report)
            )
        })
        .collect();
    format!("[\n{}\n]", rows.join(",\n"))
}

/// Runs the exercises of `filter` (every crate when empty) and prints the
/// list, or JSON; returns whether every exercise passes. The JSON is
/// written whatever the exercises do.
pub fn run(root: &Path, filter: &[String], as_json: bool, limit: Duration) -> Result<bool, String> {
    let crates = chosen(filter)?;
    let all = statuses(root, &crates, limit)?;
    if as_json {
        say!("{}", json(&all));
        return Ok(all.iter().all(|r| r.status == Status::Passing));
    }
    let done = report(&crates, &all);
    reward(root, &crates, &all);
    Ok(done)
}

/// The crates of `crates` whose exercises all pass.
pub fn passing<'a>(crates: &[&'a str], all: &[Row]) -> Vec<&'a str> {
    crates
        .iter()
        .copied()
        .filter(|c| {
            all.iter()
                .filter(|r| r.exercise.krate == *c)
                .all(|r| r.status == Status::Passing)
        })
        .collect()
}

/// [`crate::compare::compare`] for each crate of `crates` whose exercises
/// all pass; a picture that cannot be drawn is said in one line, not an
/// error.
pub fn reward(root: &Path, crates: &[&str], all: &[Row]) {
    for c in passing(crates, all) {
        if let Err(e) = crate::compare::compare(root, c) {
            say!("{e}");
        }
    }
}

/// How a report shows under the table: its first lines.
const REPORT_LINES: usize = 14;

/// A student's report: the list, under it what went wrong with each
/// exercise that is written but does not pass (the judge's report, the
/// compiler's first error, the crash or the time-out), a word for each
/// crate whose exercises all pass, and the next step; whether every
/// exercise passes.
pub fn report(crates: &[&str], all: &[Row]) -> bool {
    say!("{:<12} {:<3} {:<24} status", "crate", "#", "function");
    for r in all {
        let shown = match r.status {
            Status::DoesNotCompile => "does not compile",
            Status::NotWritten if r.exercise.krate == "opengl" => "not written (#error)",
            Status::NotWritten => "not written (todo!)",
            Status::Failing => "FAILING",
            Status::Passing => "passing",
            Status::Crashed => "CRASHED",
            Status::TimedOut => "TIMED OUT",
        };
        let ex = r.exercise;
        say!(
            "{:<12} {:<3} {:<24} {shown}",
            ex.krate,
            ex.number,
            ex.function
        );
    }
    let mut compiler_said = Vec::new();
    for r in all
        .iter()
        .filter(|r| !matches!(r.status, Status::Passing | Status::NotWritten))
    {
        let ex = r.exercise;
        if r.status == Status::DoesNotCompile {
            // A Rust student file fails once for all its exercises; a
            // shader, exercise by exercise.
            if ex.krate == "opengl" {
                say!();
                say!(
                    "{}: exercise {}, {}, does not compile; the driver says first:",
                    ex.krate,
                    ex.number,
                    written_in(ex)
                );
                say!("  {}", r.report.trim_start_matches("does not compile: "));
            } else if !compiler_said.contains(&ex.krate) {
                compiler_said.push(ex.krate);
                say!();
                say!(
                    "{}: crates/{}/src/exercise.rs does not compile; the first error:",
                    ex.krate,
                    ex.krate
                );
                say!("  {}", r.report);
            }
            continue;
        }
        say!();
        let lines: Vec<&str> = r.report.lines().collect();
        for line in lines.iter().take(REPORT_LINES) {
            say!("{line}");
        }
        if lines.len() > REPORT_LINES {
            say!(
                "  ... (all of it: cargo test -p {} --features exercise --test exercises {})",
                ex.krate,
                ex.test_name()
            );
        }
    }
    for name in passing(crates, all) {
        say!();
        if name == "opengl" {
            say!("{name}: every shader exercise passes; the references, to compare with yours:");
            say!("      lectures/opengl/shaders/ (perspective, normal_map, mirror, glass)");
            continue;
        }
        say!("{name}: every exercise passes. Your own picture, drawn with your code:");
        say!("      cargo run -p {name} --features exercise");
        say!(
            "      the reference, to compare with yours: crates/{name}/src/{}",
            reference_file(name)
        );
    }
    match all.iter().find(|r| r.status != Status::Passing) {
        Some(r) => {
            let (name, ex) = (r.exercise.krate, r.exercise);
            say!();
            say!(
                "next: exercise {} of {name}, `{}` in {}",
                ex.number,
                ex.function,
                written_in(ex)
            );
            say!("      its task is in its comments; check it with");
            say!(
                "      cargo test -p {name} --features exercise --test exercises exercise_{}",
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_registries_are_the_crates_in_lecture_order() {
        for (name, registry) in CRATES.iter().map(|c| (c, registry(c).unwrap())) {
            assert!(!registry.is_empty(), "{name}");
            for (k, ex) in registry.iter().enumerate() {
                assert_eq!(ex.krate, *name);
                assert_eq!(ex.number as usize, k + 1, "{name}: numbered in order");
            }
        }
    }

    #[test]
    fn the_reference_file_holds_each_crates_exercises() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        for name in CRATES.iter().filter(|c| **c != "opengl") {
            let file = root
                .join("crates")
                .join(name)
                .join("src")
                .join(reference_file(name));
            let text = std::fs::read_to_string(&file).unwrap();
            for ex in registry(name).unwrap() {
                assert!(
                    text.contains(&format!("pub fn {}", ex.function)),
                    "{}",
                    file.display()
                );
            }
        }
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
        let row = Row {
            exercise: &rational::EXERCISES[2],
            status: Status::Crashed,
            report: "a \"quote\"\tand a tab".into(),
        };
        assert_eq!(
            json(&[row]),
            "[\n  {\"crate\": \"rational\", \"number\": 3, \"function\": \"smooth\", \"status\": \"crashed\", \"report\": \"a \\\"quote\\\"\\u0009and a tab\"}\n]"
        );
    }
}
