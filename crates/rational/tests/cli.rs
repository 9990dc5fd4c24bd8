//! The binary as a student runs it.

use scenes::check::{BAD_QUAD_INPUTS, assert_refuses, run, scratch};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_rational");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    assert_refuses(Path::new(BIN), BAD_QUAD_INPUTS);
    assert_refuses(Path::new(BIN), &[&["--distance", "0.5"]]);
}

#[test]
fn a_raw_panel_has_exactly_the_panel_size() {
    let dir = scratch("rational-raw");
    let out = dir.join("p.png");
    let args = [
        "--width",
        "333",
        "--height",
        "217",
        "--panel",
        "affine",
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
