//! The binary as a student runs it: flags in, one PNG (or one line) out.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("affine-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_affine"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    let dir = scratch("raw");
    for (shade, depth) in [
        ("checker", image::ColorType::Rgb8),
        ("uv", image::ColorType::Rgb16),
    ] {
        let out = dir.join(format!("{shade}.png"));
        let o = run(
            &dir,
            &[
                "--width",
                "333",
                "--height",
                "217",
                "--tilt",
                "35",
                "--fov",
                "75",
                "--panel",
                "correct",
                "--shade",
                shade,
                "--out",
                out.to_str().unwrap(),
            ],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(
            String::from_utf8_lossy(&o.stdout).trim(),
            out.to_str().unwrap()
        );
        let img = image::open(&out).unwrap();
        assert_eq!((img.width(), img.height(), img.color()), (333, 217, depth));
    }
    std::fs::remove_dir_all(dir).unwrap();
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
    let dir = scratch("bad");
    let out = dir.join("x.png");
    std::fs::write(&out, b"keep me").unwrap();
    let o = out.to_str().unwrap();
    let missing = dir.join("no/such/folder/x.png");
    let cases: Vec<Vec<&str>> = vec![
        vec!["--bogus"],
        vec!["--width"],
        vec!["--width", "-5"],
        vec!["--width", "0"],
        vec!["--height", "99999"],
        vec!["--checks", "0"],
        vec!["--tilt", "90"],
        vec!["--tilt", "-120"],
        vec!["--fov", "180"],
        vec!["--fov", "nan"],
        vec!["--distance", "0.5"],
        vec!["--pitch", "10"],
        vec!["--panel", "left"],
        vec!["--shade", "normal"],
    ];
    for args in &cases {
        let mut args = args.clone();
        args.extend(["--out", o]);
        let r = run(&dir, &args);
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert_eq!(
            std::fs::read(&out).unwrap(),
            b"keep me",
            "{args:?} touched --out"
        );
    }
    let r = run(
        &dir,
        &[
            "--out",
            missing.to_str().unwrap(),
            "--width",
            "8",
            "--height",
            "8",
        ],
    );
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&r.stderr).lines().count(), 1);
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["x.png"], "no stray files");
    std::fs::remove_dir_all(dir).unwrap();
}
