//! The binary as a student runs it.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::{BAD_QUAD_INPUTS, assert_refuses, assert_writes_raw_panel};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_reflection");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let quad: Vec<&[&str]> = BAD_QUAD_INPUTS
        .iter()
        .copied()
        .filter(|c| c[0] != "--shade")
        .collect();
    assert_refuses(Path::new(BIN), &quad);
    let more: &[&[&str]] = &[
        &["--eta", "0"],
        &["--eta", "-1"],
        &["--eta", "inf"],
        &["--material", "gold"],
        &["--shade", "uv"],
        &["--cubemap", "/no/such/folder"],
        &["--distance", "0.5"],
    ];
    assert_refuses(Path::new(BIN), more);
}

/// `--help` names the probe command, which the binary also runs.
#[test]
fn help_names_the_probe() {
    let r = std::process::Command::new(BIN)
        .arg("--help")
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&r.stdout).contains("reflection probe PHOTO --out DIR"));
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--panel", "correct", "--material", "glass", "--eta", "1.3"],
        false,
    );
    assert_writes_raw_panel(Path::new(BIN), &["--panel", "affine"], false);
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_reflection")), &[]);
}
