//! The binary as a student runs it, with normal maps that are missing,
//! broken, or claim to be enormous.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::{
    BAD_QUAD_INPUTS, assert_refuses, assert_writes_raw_panel, claimed_png, scratch,
};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_normals");

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let dir = scratch("normals-maps");
    let huge = dir.join("huge.png");
    std::fs::write(&huge, claimed_png(100_000, 100_000)).unwrap();
    let text = dir.join("text.png");
    std::fs::write(&text, "not an image").unwrap();
    let (huge, text) = (huge.to_str().unwrap(), text.to_str().unwrap());
    let missing = dir.join("missing.png");
    let missing = missing.to_str().unwrap();
    let quad: Vec<&[&str]> = BAD_QUAD_INPUTS
        .iter()
        .copied()
        .filter(|c| c[0] != "--shade")
        .collect();
    assert_refuses(Path::new(BIN), &quad);
    let maps: &[&[&str]] = &[
        &["--normal-map", huge],
        &["--normal-map", text],
        &["--normal-map", missing],
        &["--normal-map", dir.to_str().unwrap()],
        &["--convention", "opengl"],
        // The procedural map of 4096 checks would need 16384 texels a side
        // (it asked for 64 GiB and aborted); refused before allocating.
        &["--checks", "4096", "--width", "16", "--height", "16"],
        &["--shade", "shiny"],
        &["--cubemap", "sky"],
    ];
    assert_refuses(Path::new(BIN), maps);
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    assert_writes_raw_panel(
        Path::new(BIN),
        &[
            "--panel",
            "correct",
            "--shade",
            "normal",
            "--convention",
            "dx",
        ],
        false,
    );
    assert_writes_raw_panel(
        Path::new(BIN),
        &["--panel", "affine", "--shade", "uv"],
        true,
    );
    assert_writes_raw_panel(Path::new(BIN), &["--panel", "correct"], false);
}

#[test]
fn a_users_normal_map_is_read() {
    let dir = scratch("normals-user-map");
    let path = dir.join("map.png");
    image::RgbImage::from_fn(16, 16, |x, _| {
        image::Rgb([if x < 8 { 60 } else { 196 }, 128, 230])
    })
    .save(&path)
    .unwrap();
    assert_writes_raw_panel(
        Path::new(BIN),
        &[
            "--normal-map",
            path.to_str().unwrap(),
            "--panel",
            "correct",
            "--shade",
            "normal",
        ],
        false,
    );
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_normals")), &[]);
}
