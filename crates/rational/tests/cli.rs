//! The binary as a student runs it, and what its pictures show.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::{BAD_QUAD_INPUTS, assert_refuses, assert_writes_raw_panel};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_rational");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    assert_refuses(Path::new(BIN), BAD_QUAD_INPUTS);
    assert_refuses(Path::new(BIN), &[&["--distance", "0.5"]]);
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--panel", "affine", "--shade", "uv", "--tilt", "35"],
        true,
    );
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--panel", "correct", "--fov", "75"],
        false,
    );
}

/// The comparison's pictures: what they show, not their hashes.
#[test]
fn the_comparison_shows_what_the_lecture_says() {
    command::check::assert_comparison_facts(rational::demo::render);
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_rational")), &[]);
}
