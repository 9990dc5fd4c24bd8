//! The binary as a student runs it.

use command::check::{BAD_QUAD_INPUTS, assert_refuses, assert_writes_raw_panel};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_pipeline");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let quad: Vec<&[&str]> = BAD_QUAD_INPUTS
        .iter()
        .copied()
        .filter(|c| c[0] != "--pitch")
        .collect();
    assert_refuses(Path::new(BIN), &quad);
    let floor: &[&[&str]] = &[
        &["--scene", "floor", "--tilt", "30"],
        &["--scene", "floor", "--pitch", "91"],
        &["--scene", "floor", "--extent", "0"],
        &["--scene", "skybox"],
        &["--scene", "floor", "--distance", "2"],
    ];
    assert_refuses(Path::new(BIN), floor);
}

#[test]
fn both_scenes_write_raw_panels_of_the_panel_size() {
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--scene", "floor", "--panel", "correct", "--shade", "uv"],
        true,
    );
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--scene", "quad", "--panel", "affine"],
        false,
    );
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_pipeline")), &[]);
}
