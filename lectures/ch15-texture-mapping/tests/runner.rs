//! The exercise runner end to end, as an instructor and a student use it:
//! `exercises --json` and `exercises --watch`, on a copy of the student
//! files and with a stand-in for cargo (`CH15_ROOT`, `CH15_CARGO`), so
//! that the test judges the runner, not the crates (CI runs the real
//! thing: `.ci/exercises`).
#![cfg(unix)]

use std::io::{BufRead, BufReader, Write};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_ch15");

/// A cargo that builds `crates/NAME/src/exercise.rs`'s tests: a file
/// containing `BROKEN` does not compile, else the "executable" is
/// `fake-test`. Each build adds the crate's name to `runs.log`. `run` (a
/// binary drawing a panel) copies `same.png` to its `--out`, or
/// `different.png` for the student's code when `DIFFERENT` exists, or
/// writes nothing for the student's code when `EXIT 1` is in the file.
const FAKE_CARGO: &str = r#"#!/bin/sh
if [ "$1" = run ]; then
  picture=same.png
  prev=""
  for a in "$@"; do
    [ "$prev" = --out ] && out=$a
    [ "$prev" = -p ] && name=$a
    [ "$a" = --features ] && mine=1
    prev=$a
  done
  if [ -n "$mine" ]; then
    grep -q "EXIT 1" "crates/$name/src/exercise.rs" && exit 0
    [ -e DIFFERENT ] && picture=different.png
  fi
  cp "$picture" "$out"
  exit 0
fi
name=$3
file=crates/$name/src/exercise.rs
echo "$name" >> runs.log
if grep -q BROKEN "$file"; then
  echo "warning: unused variable" >&2
  echo "crates/$name/src/exercise.rs:3:5: error[E0308]: mismatched types" >&2
  echo "error: could not compile \`$name\` (lib) due to 1 previous error" >&2
  exit 101
fi
echo "   Compiling $name v0.1.0" >&2
echo "  Executable tests/exercises.rs (fake-test)" >&2
"#;

/// A test executable for one exercise, run in `crates/NAME` as cargo
/// would: by the markers in the student file, exercise N crashes (`CRASH
/// N`), exits early (`EXIT N`), loops (`LOOP N`), is wrong (`WRONG N`);
/// every exercise passes once the file contains `WRITTEN`; otherwise it is
/// "not written" as the judge says it.
const FAKE_TEST: &str = r#"#!/bin/sh
test=$1
n=$(echo "$test" | sed 's/^exercise_\([0-9]*\)_.*/\1/')
file=src/exercise.rs
echo "running 1 test"
grep -q "CRASH $n" $file && kill -ABRT $$
grep -q "EXIT $n" $file && exit 0
grep -q "LOOP $n" $file && exec sleep 60
if grep -q "WRONG $n" $file; then
  printf 'test %s ... FAILED\n\nfailures:\n\n---- %s stdout ----\nError: exercise %s: wrong answer\n  expected: 2\n  got:      3\n\nfailures:\n    %s\n\ntest result: FAILED. 0 passed; 1 failed; 0 ignored\n' $test $test $n $test
  exit 101
fi
if grep -q WRITTEN $file; then
  printf 'test %s ... ok\n\ntest result: ok. 1 passed; 0 failed; 0 ignored\n' $test
  exit 0
fi
todo=$(grep -o "exercise $n: [a-z_]*::[a-z_]*" $file | head -n 1)
printf 'test %s ... FAILED\n\nfailures:\n\n---- %s stdout ----\nError: not written: %s\n\nfailures:\n    %s\n\ntest result: FAILED. 0 passed; 1 failed; 0 ignored\n' $test $test "$todo" $test
exit 101
"#;

/// A workspace root with the real student files of `crates` and the
/// stand-in cargo.
fn workspace(name: &str, crates: &[&str]) -> PathBuf {
    let root = std::env::temp_dir().join(format!("ch15-runner-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let real = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for c in crates {
        let src = root.join("crates").join(c).join("src");
        std::fs::create_dir_all(&src).unwrap();
        std::fs::copy(
            real.join("crates").join(c).join("src/exercise.rs"),
            src.join("exercise.rs"),
        )
        .unwrap();
    }
    let picture = |changed: u32| {
        image::RgbImage::from_fn(4, 3, |i, j| {
            let c = if i + 4 * j < changed { 0 } else { 200 };
            image::Rgb([c, 90, 140])
        })
    };
    picture(0).save(root.join("same.png")).unwrap();
    picture(5).save(root.join("different.png")).unwrap();
    for (file, text) in [("fake-cargo", FAKE_CARGO), ("fake-test", FAKE_TEST)] {
        let path = root.join(file);
        std::fs::write(&path, text).unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    root
}

fn ch15(root: &Path) -> Command {
    let mut c = Command::new(BIN);
    c.env("CH15_ROOT", root)
        .env("CH15_CARGO", root.join("fake-cargo"));
    c
}

fn runs(root: &Path) -> usize {
    std::fs::read_to_string(root.join("runs.log")).map_or(0, |s| s.lines().count())
}

fn mark_written(root: &Path, krate: &str) {
    mark(root, krate, "WRITTEN");
}

/// Adds a marker line to the student file of `krate`.
fn mark(root: &Path, krate: &str, marker: &str) {
    let file = root.join("crates").join(krate).join("src/exercise.rs");
    let mut text = std::fs::read_to_string(&file).unwrap();
    text.push_str(&format!("// {marker}\n"));
    std::fs::write(&file, text).unwrap();
}

#[test]
fn json_lists_every_exercise_with_its_status() {
    let root = workspace("json", &["cubemap", "reflection"]);
    let out = ch15(&root)
        .args(["exercises", "reflection", "cubemap", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "not every exercise passes");
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<&str> = text.lines().filter(|l| l.contains("\"crate\"")).collect();
    assert_eq!(rows.len(), 4, "{text}");
    // In lecture order, whatever order the filter names them.
    assert!(
        rows[0].trim().starts_with(
            r#"{"crate": "cubemap", "number": 1, "function": "face", "status": "not_written", "report": "not written: exercise 1: cubemap::face"#
        ),
        "{text}"
    );
    assert!(rows[3].contains(r#""crate": "reflection", "number": 2, "function": "refract""#));

    mark_written(&root, "cubemap");
    let out = ch15(&root)
        .args(["exercises", "cubemap", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.matches(r#""status": "passing""#).count(), 2, "{text}");

    let out = ch15(&root).args(["exercises", "canvas"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(String::from_utf8(out.stderr).unwrap().lines().count(), 1);
    let _ = std::fs::remove_dir_all(&root);
}

/// A crash, an early exit, an endless loop, a wrong answer and a file
/// that does not compile: each is its exercise's own status, the JSON is
/// written, and nothing is called passing.
#[test]
fn crashes_exits_loops_and_compile_errors_are_never_passing() {
    let root = workspace("hostile", &["rational", "clipping"]);
    for marker in ["CRASH 1", "EXIT 2", "LOOP 3", "WRONG 4"] {
        mark(&root, "rational", marker);
    }
    mark(&root, "clipping", "BROKEN");
    let started = Instant::now();
    let out = ch15(&root)
        .args([
            "exercises",
            "rational",
            "clipping",
            "--json",
            "--time-limit",
            "1",
        ])
        .output()
        .unwrap();
    assert!(
        started.elapsed() < Duration::from_secs(20),
        "the loop was not stopped"
    );
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    let status = |krate: &str, n: u32| {
        let row = text
            .lines()
            .find(|l| l.contains(&format!(r#""crate": "{krate}", "number": {n},"#)))
            .unwrap_or_else(|| panic!("no row for {krate} {n}: {text}"));
        row.split(r#""status": ""#)
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(status("rational", 1), "crashed", "{text}");
    assert_eq!(status("rational", 2), "crashed", "{text}");
    assert_eq!(status("rational", 3), "timed_out", "{text}");
    assert_eq!(status("rational", 4), "failing", "{text}");
    for n in 1..=3 {
        assert_eq!(status("clipping", n), "does_not_compile", "{text}");
    }
    assert!(
        text.contains("exercise.rs:3:5: error[E0308]: mismatched types"),
        "{text}"
    );

    // The table shows what went wrong under it, and never "well done".
    let out = ch15(&root)
        .args(["exercises", "rational", "clipping", "--time-limit", "1"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("CRASHED") && text.contains("TIMED OUT"),
        "{text}"
    );
    assert!(
        text.contains("did the code call std::process::exit?"),
        "{text}"
    );
    assert!(text.contains("exercise 4: wrong answer"), "{text}");
    assert!(
        text.contains(
            "clipping: crates/clipping/src/exercise.rs does not compile; the first error:"
        ),
        "{text}"
    );
    assert!(!text.contains("well done"), "{text}");
    let _ = std::fs::remove_dir_all(&root);
}

/// A student file that is a FIFO is refused in one row each, not handed
/// to the compiler (which would wait on it forever).
#[test]
fn a_student_file_that_is_a_fifo_never_hangs_the_runner() {
    let root = workspace("fifo", &["cubemap"]);
    let file = root.join("crates/cubemap/src/exercise.rs");
    std::fs::remove_file(&file).unwrap();
    let made = Command::new("mkfifo").arg(&file).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped: mkfifo is not available here");
        return;
    }
    let started = Instant::now();
    let out = ch15(&root)
        .args(["exercises", "cubemap", "--json"])
        .output()
        .unwrap();
    assert!(started.elapsed() < Duration::from_secs(20));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.matches(r#""status": "does_not_compile""#).count(),
        2,
        "{text}"
    );
    assert!(text.contains("not a regular file"), "{text}");
    assert_eq!(runs(&root), 0, "cargo was run on a FIFO");
    let _ = std::fs::remove_dir_all(&root);
}

/// The watching runner, killed if the test fails before it stops it.
struct Watcher(std::process::Child);

impl Drop for Watcher {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Waits until a line of `lines` contains `text`, keeping every line seen.
fn until(lines: &mpsc::Receiver<String>, text: &str, seen: &mut Vec<String>) {
    let deadline = Instant::now() + Duration::from_secs(30);
    while Instant::now() < deadline {
        if let Ok(line) = lines.recv_timeout(Duration::from_millis(100)) {
            let found = line.contains(text);
            seen.push(line);
            if found {
                return;
            }
        }
    }
    panic!("no line with {text:?} in 30 s:\n{}", seen.join("\n"));
}

#[test]
fn watch_judges_a_saved_file_again_and_stops_on_ctrl_c() {
    let root = workspace("watch", &["cubemap"]);
    let mut child = Watcher(
        ch15(&root)
            .args(["exercises", "cubemap", "--watch"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    let child = &mut child.0;
    let (tx, lines) = mpsc::channel();
    let stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    let mut seen = Vec::new();
    until(&lines, "watching", &mut seen);
    assert!(
        seen.iter()
            .any(|l| l.contains("face") && l.contains("not written"))
    );
    assert_eq!(runs(&root), 1);

    // An editor's swap and backup files are not a save.
    std::fs::write(root.join("crates/cubemap/src/.exercise.rs.swp"), "x").unwrap();
    std::fs::write(root.join("crates/cubemap/src/exercise.rs~"), "x").unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    assert_eq!(runs(&root), 1, "a swap file woke the watcher");

    // A save is judged again.
    mark_written(&root, "cubemap");
    until(&lines, "judging cubemap again", &mut seen);
    until(&lines, "watching", &mut seen);
    assert!(
        seen.iter()
            .rev()
            .take(40)
            .any(|l| l.contains("face") && l.contains("passing")),
        "{seen:?}"
    );
    assert_eq!(runs(&root), 2);
    // Every exercise of the crate passes: its pictures against the reference's.
    assert!(
        seen.iter()
            .any(|l| l.contains("cubemap -x affine") && l.contains("0 pixels differ")),
        "{seen:?}"
    );
    assert!(
        seen.iter()
            .any(|l| l.contains("your cubemap draws the reference's pictures exactly"))
    );
    // A wrong answer saved: its report stands under the table.
    mark(&root, "cubemap", "WRONG 2");
    until(&lines, "judging cubemap again", &mut seen);
    until(&lines, "watching", &mut seen);
    assert!(
        seen.iter()
            .rev()
            .take(20)
            .any(|l| l.contains("exercise 2: wrong answer")),
        "{seen:?}"
    );

    // Enter judges again by hand (where file events do not arrive).
    writeln!(child.stdin.as_mut().unwrap()).unwrap();
    until(&lines, "judging cubemap again", &mut seen);
    until(&lines, "watching", &mut seen);
    assert_eq!(runs(&root), 4);

    // Ctrl-C stops it cleanly.
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    until(&lines, "stopped watching", &mut seen);
    assert!(child.wait().unwrap().success());
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn compare_counts_the_pixels_that_differ_from_the_reference() {
    let root = workspace("compare", &["cubemap"]);
    std::fs::write(root.join("DIFFERENT"), "").unwrap();
    let out = ch15(&root).args(["compare", "cubemap"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    // The sky box face by face: all six, both panels.
    for face in ["-z", "+x", "+z", "-x", "+y", "-y"] {
        assert!(
            text.contains(&format!("cubemap {face} affine   5 pixels differ")),
            "{text}"
        );
        assert!(
            text.contains(&format!("cubemap {face} correct  5 pixels differ")),
            "{text}"
        );
    }
    assert!(!text.contains("exactly"), "{text}");
    // A student's code that exits without drawing is never read as a
    // picture (the one left from the run before).
    std::fs::remove_file(root.join("DIFFERENT")).unwrap();
    mark(&root, "cubemap", "EXIT 1");
    let out = ch15(&root).args(["compare", "cubemap"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("exited without writing"), "{err}");
    let out = ch15(&root).args(["compare", "canvas"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&root);
}
