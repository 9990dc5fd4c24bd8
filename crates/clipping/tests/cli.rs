//! The binary as a student runs it.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::{assert_refuses, assert_writes_raw_panel};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_clipping");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let cases: &[&[&str]] = &[
        &["--bogus"],
        &["--width", "0"],
        &["--pitch", "95"],
        &["--extent", "0"],
        &["--extent", "-3"],
        &["--fov", "180"],
        &["--checks", "0"],
        &["--tilt", "30"],
        &["--scene", "quad"],
        &["--shade", "lit"],
    ];
    assert_refuses(Path::new(BIN), cases);
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--pitch", "35", "--panel", "correct", "--shade", "uv"],
        true,
    );
    assert_writes_raw_panel(Path::new(BIN), &["--panel", "affine"], false);
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_clipping")), &[]);
}
