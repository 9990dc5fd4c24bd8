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

/// A cargo that "tests" `crates/NAME/src/exercise.rs`: every exercise
/// passes once the file contains `WRITTEN`, else each is "not written"
/// as the judge says it. Each run adds the crate's name to `runs.log`.
/// `run` (a binary drawing a panel) copies `same.png` to its `--out`, or
/// `different.png` for the student's code when `DIFFERENT` exists.
const FAKE_CARGO: &str = r#"#!/bin/sh
if [ "$1" = run ]; then
  picture=same.png
  prev=""
  for a in "$@"; do
    [ "$prev" = --out ] && out=$a
    [ "$a" = --features ] && [ -e DIFFERENT ] && picture=different.png
    prev=$a
  done
  cp "$picture" "$out"
  exit 0
fi
name=$4
file=crates/$name/src/exercise.rs
echo "$name" >> runs.log
if grep -q WRITTEN "$file"; then
  echo "test result: ok. 9 passed; 0 failed"
else
  grep -o 'exercise [0-9]*: [a-z_]*::[a-z_]*' "$file" | sed 's/^/Error: not written: /'
  echo "failures:"
  exit 101
fi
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
    let cargo = root.join("fake-cargo");
    std::fs::write(&cargo, FAKE_CARGO).unwrap();
    std::fs::set_permissions(&cargo, std::fs::Permissions::from_mode(0o755)).unwrap();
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
    let file = root.join("crates").join(krate).join("src/exercise.rs");
    let mut text = std::fs::read_to_string(&file).unwrap();
    text.push_str("// WRITTEN\n");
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
    assert_eq!(
        rows[0].trim(),
        r#"{"crate": "cubemap", "number": 1, "function": "face", "status": "not_written"},"#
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
    let mut child = ch15(&root)
        .args(["exercises", "cubemap", "--watch"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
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
            .take(12)
            .any(|l| l.contains("face") && l.contains("passing")),
        "{seen:?}"
    );
    assert_eq!(runs(&root), 2);
    // Every exercise of the crate passes: its pictures against the reference's.
    assert!(
        seen.iter()
            .any(|l| l.contains("cubemap affine") && l.contains("0 pixels differ")),
        "{seen:?}"
    );
    assert!(
        seen.iter()
            .any(|l| l.contains("your cubemap draws the reference's pictures exactly"))
    );

    // Enter judges again by hand (where file events do not arrive).
    writeln!(child.stdin.as_mut().unwrap()).unwrap();
    until(&lines, "judging cubemap again", &mut seen);
    until(&lines, "watching", &mut seen);
    assert_eq!(runs(&root), 3);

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
    assert!(text.contains("cubemap affine   5 pixels differ"), "{text}");
    assert!(text.contains("cubemap correct  5 pixels differ"), "{text}");
    assert!(!text.contains("exactly"), "{text}");
    let out = ch15(&root).args(["compare", "canvas"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&root);
}
