//! One crate's exercise tests, built once, then each exercise's test run
//! alone in its own process with a time limit: a crash, an `exit`, or an
//! endless loop in one exercise is that exercise's status, never the
//! runner's, and never "passing".

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How an exercise stands after its test ran in exercise mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Every case its test judges is right.
    Passing,
    /// Its test found a wrong answer (or a panic).
    Failing,
    /// Still the student file's stub (its `todo` macro fires).
    NotWritten,
    /// The student file does not compile.
    DoesNotCompile,
    /// Its test ended on a signal (a stack overflow, an abort) or without
    /// the test harness's own summary (`std::process::exit`).
    Crashed,
    /// Its test did not end within the time limit.
    TimedOut,
}

impl Status {
    /// The word `--json` gives it.
    pub fn word(self) -> &'static str {
        match self {
            Status::Passing => "passing",
            Status::Failing => "failing",
            Status::NotWritten => "not_written",
            Status::DoesNotCompile => "does_not_compile",
            Status::Crashed => "crashed",
            Status::TimedOut => "timed_out",
        }
    }
}

/// The cargo that runs the tests: the one that built this binary, or
/// `CH15_CARGO` (the runner's own tests put a stand-in there).
pub fn cargo() -> std::ffi::OsString {
    std::env::var_os("CH15_CARGO").unwrap_or_else(|| env!("CARGO").into())
}

/// Builds `krate`'s exercise tests on the student file: the test
/// executable, or `Err` with the compiler's first error (`file:line:col:
/// error: message`), or a line saying why cargo could not run.
pub fn build(root: &Path, krate: &str) -> Result<PathBuf, Result<String, String>> {
    let output = Command::new(cargo())
        .args([
            "test",
            "-p",
            krate,
            "--features",
            "exercise",
            "--test",
            "exercises",
        ])
        .args(["--no-run", "--message-format=short"])
        .current_dir(root)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| Err(format!("cannot run cargo: {e}")))?;
    let log = String::from_utf8_lossy(&output.stderr);
    if output.status.success() {
        // cargo says `Executable tests/exercises.rs (target/debug/deps/exercises-...)`.
        let exe = log
            .lines()
            .filter_map(|l| l.trim().strip_prefix("Executable "))
            .find_map(|l| l.rsplit_once(" (")?.1.strip_suffix(')'))
            .ok_or_else(|| {
                Err(format!(
                    "cargo built {krate}'s tests but named no executable"
                ))
            })?;
        return Ok(root.join(exe));
    }
    Err(Ok(first_error(&log).unwrap_or_else(|| {
        let last = log.lines().rev().find(|l| !l.trim().is_empty());
        last.unwrap_or("cargo failed and said nothing")
            .trim()
            .to_string()
    })))
}

/// The compiler's first error in cargo's short messages: the line
/// `file:line:col: error...`, or cargo's own `error:` line.
pub fn first_error(log: &str) -> Option<String> {
    let located = log.lines().find(|l| {
        let mut parts = l.splitn(4, ':');
        let (_, line, col, rest) = (parts.next(), parts.next(), parts.next(), parts.next());
        let number = |p: Option<&str>| p.is_some_and(|s| s.trim().parse::<u32>().is_ok());
        number(line) && number(col) && rest.is_some_and(|r| r.trim_start().starts_with("error"))
    });
    located
        .or_else(|| {
            log.lines()
                .find(|l| l.starts_with("error") && !l.starts_with("error: could not compile"))
        })
        .map(|l| l.trim().to_string())
}

/// What one exercise's test came to, and the words a student reads.
pub struct Judged {
    /// Its status.
    pub status: Status,
    /// The judge's report, or what stopped the test; empty when passing.
    pub report: String,
}

/// Runs the test `test` of the executable `exe` alone (in `dir`, as
/// cargo would), killed after `limit`.
pub fn judge(exe: &Path, dir: &Path, test: &str, limit: Duration) -> Judged {
    let child = Command::new(exe)
        .args([test, "--exact", "--test-threads=1"])
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => {
            return Judged {
                status: Status::Crashed,
                report: format!("cannot run {}: {e}", exe.display()),
            };
        }
    };
    let read = |pipe: Option<Box<dyn Read + Send>>| {
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let mut text = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut text);
            }
            let _ = tx.send(text);
        });
        rx
    };
    let out = read(child.stdout.take().map(|p| Box::new(p) as _));
    let err = read(child.stderr.take().map(|p| Box::new(p) as _));
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if start.elapsed() < limit => std::thread::sleep(Duration::from_millis(10)),
            _ => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
        }
    };
    // A pipe a grandchild still holds is not waited for long.
    let text = |rx: mpsc::Receiver<Vec<u8>>| {
        let bytes = rx.recv_timeout(Duration::from_secs(2)).unwrap_or_default();
        String::from_utf8_lossy(&bytes).into_owned()
    };
    let (stdout, stderr) = (text(out), text(err));
    let Some(status) = status else {
        return Judged {
            status: Status::TimedOut,
            report: format!(
                "`{test}` did not finish within {} s (an endless loop?); stopped it. \
                 `--time-limit SECONDS` gives it longer",
                limit.as_secs_f64()
            ),
        };
    };
    read_outcome(test, &stdout, &stderr, signal(&status))
}

#[cfg(unix)]
fn signal(status: &std::process::ExitStatus) -> Option<i32> {
    use std::os::unix::process::ExitStatusExt;
    status.signal()
}

#[cfg(not(unix))]
fn signal(status: &std::process::ExitStatus) -> Option<i32> {
    status.code().is_none().then_some(0)
}

/// The status and report of one test, from what its process printed and
/// the signal it ended on, if any.
pub fn read_outcome(test: &str, stdout: &str, stderr: &str, signal: Option<i32>) -> Judged {
    let tail = |k: usize| {
        let lines: Vec<&str> = stdout.lines().chain(stderr.lines()).collect();
        lines[lines.len().saturating_sub(k)..].join("\n")
    };
    if let Some(sig) = signal {
        return Judged {
            status: Status::Crashed,
            report: format!(
                "`{test}` crashed (signal {sig}); its last lines:\n{}",
                tail(6)
            ),
        };
    }
    let Some(summary) = stdout.lines().find(|l| l.starts_with("test result: ")) else {
        return Judged {
            status: Status::Crashed,
            report: format!(
                "`{test}` ended before the test harness could report \
                 (did the code call std::process::exit?); its last lines:\n{}",
                tail(6)
            ),
        };
    };
    if summary.contains(" 1 passed;") {
        return Judged {
            status: Status::Passing,
            report: String::new(),
        };
    }
    if !summary.contains(" 1 failed;") {
        return Judged {
            status: Status::Crashed,
            report: format!("no test `{test}` ran: {summary}"),
        };
    }
    let report = verdict(test, stdout);
    let status = if report.starts_with("not written: ") {
        Status::NotWritten
    } else if report.starts_with("does not compile: ") {
        // The shader exercises: the driver's first message (a Rust
        // student file that does not compile never gets this far).
        Status::DoesNotCompile
    } else {
        Status::Failing
    };
    Judged { status, report }
}

/// The judge's report in a failed test's captured output: the lines
/// under `---- TEST stdout ----`, without the harness's `Error: ` and its
/// panic boilerplate.
fn verdict(test: &str, stdout: &str) -> String {
    let head = format!("---- {test} stdout ----");
    let Some((_, rest)) = stdout.split_once(&head) else {
        return "failed (the test printed no report)".to_string();
    };
    let body = rest.split("\nfailures:").next().unwrap_or(rest);
    body.lines()
        .filter(|l| !l.starts_with("note: run with `RUST_BACKTRACE"))
        .map(|l| l.strip_prefix("Error: ").unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n")
        .trim()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    const PASSED: &str = "running 1 test\ntest exercise_1_face ... ok\n\ntest result: ok. 1 passed; 0 failed; 0 ignored";

    #[test]
    fn a_summary_of_one_pass_is_passing() {
        let j = read_outcome("exercise_1_face", PASSED, "", None);
        assert_eq!(j.status, Status::Passing);
    }

    #[test]
    fn a_failure_carries_the_judges_report() {
        let out = "running 1 test\ntest exercise_3_smooth ... FAILED\n\nfailures:\n\n\
                   ---- exercise_3_smooth stdout ----\nError: exercise 3 of rational: wrong answer\n  input: x\n\n\
                   failures:\n    exercise_3_smooth\n\ntest result: FAILED. 0 passed; 1 failed;";
        let j = read_outcome("exercise_3_smooth", out, "", None);
        assert_eq!(j.status, Status::Failing);
        assert_eq!(j.report, "exercise 3 of rational: wrong answer\n  input: x");
        let todo = out.replace(
            "exercise 3 of rational: wrong answer",
            "not written: exercise 3: ...",
        );
        assert_eq!(
            read_outcome("exercise_3_smooth", &todo, "", None).status,
            Status::NotWritten
        );
    }

    #[test]
    fn a_signal_or_a_missing_summary_is_a_crash() {
        let j = read_outcome(
            "t",
            "running 1 test\n",
            "thread 't' has overflowed its stack",
            Some(6),
        );
        assert_eq!(j.status, Status::Crashed);
        assert!(j.report.contains("overflowed its stack"), "{}", j.report);
        assert_eq!(
            read_outcome("t", "running 1 test\n", "", None).status,
            Status::Crashed
        );
        // An exit(0) after another test's summary is still no summary of its own:
        let none = "running 0 tests\n\ntest result: ok. 0 passed; 0 failed; 1 filtered out";
        assert_eq!(read_outcome("t", none, "", None).status, Status::Crashed);
    }

    #[test]
    fn the_first_compiler_error_is_found() {
        let log = "warning: unused variable\n   Compiling rational v0.1.0\n\
                   crates/rational/src/exercise.rs:27:5: error[E0308]: mismatched types\n\
                   crates/rational/src/exercise.rs:40:1: error: expected item\n\
                   error: could not compile `rational` (lib) due to 2 previous errors";
        assert_eq!(
            first_error(log).unwrap(),
            "crates/rational/src/exercise.rs:27:5: error[E0308]: mismatched types"
        );
        assert_eq!(
            first_error("error: no matching package named `x` found").unwrap(),
            "error: no matching package named `x` found"
        );
    }
}
