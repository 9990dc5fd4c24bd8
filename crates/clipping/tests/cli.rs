//! The binary as a student runs it.

use scenes::check::{assert_refuses, run, scratch};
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
fn a_raw_panel_has_exactly_the_panel_size() {
    let dir = scratch("clipping-raw");
    let out = dir.join("p.png");
    let args = [
        "--width",
        "333",
        "--height",
        "217",
        "--pitch",
        "35",
        "--panel",
        "correct",
        "--shade",
        "uv",
        "--out",
        out.to_str().unwrap(),
    ];
    assert!(run(Path::new(BIN), &dir, &args).status.success());
    let img = image::open(&out).unwrap();
    assert_eq!(
        (img.width(), img.height(), img.color()),
        (333, 217, image::ColorType::Rgb16)
    );
    std::fs::remove_dir_all(dir).unwrap();
}
