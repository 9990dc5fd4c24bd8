//! `ch15 figure NN`, as a student runs it, with their own picture.

use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_ch15");

/// `--texture` puts the picture on the quad of a comparison figure (the
/// figure changes), and a picture that cannot be read is one line, exit 2.
#[test]
fn a_figure_takes_a_texture() {
    let dir = std::env::temp_dir().join(format!("ch15-figure-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let photo = dir.join("photo.png");
    image::RgbImage::from_fn(30, 20, |x, y| image::Rgb([x as u8 * 8, y as u8 * 12, 200]))
        .save(&photo)
        .unwrap();
    let figure = |extra: &[&str]| {
        let r = Command::new(BIN)
            .args(["figure", "02"])
            .args(extra)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let path = String::from_utf8(r.stdout).unwrap();
        std::fs::read(dir.join(Path::new(path.trim()))).unwrap()
    };
    let plain = figure(&[]);
    let textured = figure(&["--texture", photo.to_str().unwrap()]);
    assert_ne!(plain, textured, "the texture did not reach the figure");
    let r = Command::new(BIN)
        .args(["figure", "02", "--texture", "missing.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&r.stderr).lines().count(), 1);
    let _ = std::fs::remove_dir_all(dir);
}

/// Every number `ch15` gives a figure, the animation's (the last) too,
/// makes that figure alone; the number after it is one line, exit 2.
#[test]
fn the_last_number_is_the_animation() {
    let dir = std::env::temp_dir().join(format!("ch15-figure-last-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |n: &str| {
        Command::new(BIN)
            .args(["figure", n])
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let r = run("24");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let path = String::from_utf8(r.stdout).unwrap();
    assert!(path.trim().ends_with(".gif"), "{path}");
    assert!(dir.join(path.trim()).is_file());
    let r = run("25");
    assert_eq!(r.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("01 to 24"), "{stderr}");
    let _ = std::fs::remove_dir_all(dir);
}
