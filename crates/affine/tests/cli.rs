//! The binary as a student runs it: flags in, one PNG (or one line) out.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use scenes::check::scratch;
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_affine");

fn run(dir: &Path, args: &[&str]) -> std::process::Output {
    scenes::check::run(Path::new(BIN), dir, args)
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    let bin = Path::new(BIN);
    scenes::check::assert_writes_raw_panel(
        bin,
        &[
            "--tilt", "35", "--fov", "75", "--panel", "correct", "--shade", "uv",
        ],
        true,
    );
    scenes::check::assert_writes_raw_panel(bin, &["--panel", "affine"], false);
}

#[test]
fn the_default_writes_out_affine_png() {
    let dir = scratch("default");
    let o = run(&dir, &["--width", "64", "--height", "64"]);
    assert!(o.status.success());
    assert_eq!(String::from_utf8_lossy(&o.stdout).trim(), "out/affine.png");
    assert!(dir.join("out/affine.png").is_file());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let bin = Path::new(BIN);
    scenes::check::assert_refuses(bin, scenes::check::BAD_QUAD_INPUTS);
    scenes::check::assert_refuses(bin, &[&["--distance", "0.5"]]); // reaches the near plane
}

/// The comparison's pictures: what they show, not their hashes.
#[test]
fn the_comparison_shows_what_the_lecture_says() {
    scenes::check::assert_comparison_facts(affine::demo::render);
}
