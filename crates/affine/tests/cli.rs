//! The binary as a student runs it: flags in, one PNG (or one line) out.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::scratch;
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_affine");

fn run(dir: &Path, args: &[&str]) -> std::process::Output {
    command::check::run(Path::new(BIN), dir, args)
}

#[test]
fn raw_panels_have_exactly_the_panel_size() {
    let bin = Path::new(BIN);
    command::check::assert_writes_raw_panel(
        bin,
        &[
            "--tilt", "35", "--fov", "75", "--panel", "correct", "--shade", "uv",
        ],
        true,
    );
    command::check::assert_writes_raw_panel(bin, &["--panel", "affine"], false);
}

#[test]
fn the_default_writes_out_affine_png() {
    let dir = scratch("default");
    let o = run(&dir, &["--width", "64", "--height", "64"]);
    assert!(o.status.success());
    assert_eq!(String::from_utf8_lossy(&o.stdout).trim(), "out/affine.png");
    assert!(dir.join("out/affine.png").is_file());
}

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let bin = Path::new(BIN);
    command::check::assert_refuses(bin, command::check::BAD_QUAD_INPUTS);
    command::check::assert_refuses(bin, &[&["--distance", "0.5"]]); // reaches the near plane
}

/// The comparison's pictures: what they show, not their hashes.
#[test]
fn the_comparison_shows_what_the_lecture_says() {
    command::check::assert_comparison_facts(affine::demo::render);
}

/// `--texture`: a picture in place of the checkerboard (SCENES.md's 2D
/// texture rule). A texture that *is* the checkerboard, `checks x checks`
/// texels, draws the procedural panel pixel for pixel, away from the
/// texel-boundary ties SCENES.md leaves out; a JPEG reads too; a file that
/// is not an image, or is no file, is one line and exit 2.
#[test]
fn a_texture_file_takes_the_checkerboards_place() {
    let dir = scratch("texture");
    let checks = 8;
    let checker = image::RgbImage::from_fn(checks, checks, |i, r| {
        let j = checks - 1 - r; // the file's bottom row is texel row 0
        image::Rgb(if (i + j) % 2 == 0 {
            canvas::LIGHT
        } else {
            canvas::DARK
        })
    });
    let png = dir.join("checker.png");
    checker.save(&png).unwrap();
    let panel = |extra: &[&str], name: &str| {
        let out = dir.join(name);
        let mut args = vec![
            "--panel",
            "correct",
            "--tilt",
            "50",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let r = run(&dir, &args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        image::open(out).unwrap().into_rgb8()
    };
    let procedural = panel(&[], "procedural.png");
    let textured = panel(&["--texture", png.to_str().unwrap()], "textured.png");
    let quad = scenes::Quad {
        tilt_deg: 50.0,
        ..scenes::Quad::default()
    };
    let uv = affine::demo::render(&quad.scene(), scenes::Interpolation::Smooth).unwrap();
    let (mut compared, mut differ) = (0, 0);
    for j in 0..quad.height {
        for i in 0..quad.width {
            let Some(t) = uv.get(i, j) else { continue };
            let tie = |x: f32| ((x * checks as f32) - (x * checks as f32).round()).abs() < 1e-3;
            if tie(t.x) || tie(t.y) {
                continue;
            }
            compared += 1;
            let row = quad.height - 1 - j;
            differ += usize::from(procedural.get_pixel(i, row) != textured.get_pixel(i, row));
        }
    }
    assert!(compared > 10_000, "{compared}");
    assert_eq!(
        differ, 0,
        "{differ} of {compared} pixels differ from the procedural checkerboard"
    );
    // The texture is what is drawn: its colours swapped, every pixel swaps.
    let swapped = dir.join("swapped.png");
    image::RgbImage::from_fn(checks, checks, |i, r| {
        let p = checker.get_pixel(i, r).0;
        image::Rgb(if p == canvas::LIGHT {
            canvas::DARK
        } else {
            canvas::LIGHT
        })
    })
    .save(&swapped)
    .unwrap();
    let inverse = panel(
        &["--texture", swapped.to_str().unwrap()],
        "swapped-panel.png",
    );
    let same = procedural
        .pixels()
        .zip(inverse.pixels())
        .filter(|(a, b)| a == b && a.0 != canvas::BACKGROUND)
        .count();
    assert!(
        same * 100 < compared,
        "{same} pixels ignore the swapped texture"
    );

    // A photo is a JPEG: read, and close to the checker's colours (JPEG is lossy).
    let jpeg = dir.join("checker.jpg");
    let big = image::imageops::resize(&checker, 256, 256, image::imageops::FilterType::Nearest);
    big.save(&jpeg).unwrap();
    let from_jpeg = panel(&["--texture", jpeg.to_str().unwrap()], "jpeg.png");
    let far = from_jpeg
        .pixels()
        .zip(textured.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 60))
        .count();
    assert!(
        far * 50 < (quad.width * quad.height) as usize,
        "{far} pixels far from the PNG's"
    );

    let not_an_image = dir.join("notes.png");
    std::fs::write(&not_an_image, b"not a picture").unwrap();
    let truncated = dir.join("truncated.png");
    let bytes = std::fs::read(&png).unwrap();
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let dir_arg = dir.to_str().unwrap().to_string();
    command::check::assert_refuses(
        Path::new(BIN),
        &[
            &["--texture", not_an_image.to_str().unwrap()],
            &["--texture", truncated.to_str().unwrap()],
            &["--texture", &dir_arg],
            &["--texture", "/no/such/texture.png"],
            &["--texture", png.to_str().unwrap(), "--shade", "uv"],
        ],
    );
}

/// Temporaries a killed run left beside `--out` (older than
/// `canvas::unfinished::STALE_AFTER`) are removed by the next run; a
/// fresh one (another writer's, still going), a name of another pattern,
/// a file of that name that is not a PNG (a user's) and a link are not.
#[test]
fn stale_temporaries_of_its_own_pattern_go() {
    let dir = scratch("stale");
    let hour_ago = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
    let plant = |name: &str, old: bool| {
        let path = dir.join(name);
        std::fs::write(&path, b"\x89PNG\r\n\x1a\nhalf a PNG").unwrap();
        if old {
            let file = std::fs::File::options().write(true).open(&path).unwrap();
            file.set_modified(hour_ago).unwrap();
        }
        path
    };
    let stale = plant(".x.png.a1B2c3.tmp", true);
    let fresh = plant(".x.png.d4E5f6.tmp", false);
    let other = plant(".x.png.toolong7.tmp", true);
    let target = plant("keep.txt", false);
    let users = dir.join(".x.png.XYZ789.tmp");
    std::fs::write(&users, "a user's notes").unwrap();
    std::fs::File::options()
        .write(true)
        .open(&users)
        .unwrap()
        .set_modified(hour_ago)
        .unwrap();
    let link = dir.join(".x.png.g7H8i9.tmp");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = run(&dir, &["--width", "16", "--height", "16", "--out", "x.png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!stale.exists(), "a stale temporary stayed");
    assert!(fresh.exists() && other.exists(), "a file not stale went");
    assert!(users.exists(), "a user's file with a temporary's name went");
    assert!(
        link.symlink_metadata().is_ok() && target.exists(),
        "the link or its target went"
    );
}

/// Stopped by Ctrl-C (SIGINT) or `kill` (SIGTERM) while the PNG is being
/// written, the binary removes its temporary file and exits with 130.
#[test]
fn a_signal_leaves_no_temporary_file() {
    for signal in ["-INT", "-TERM"] {
        let dir = scratch(&format!("signal{signal}"));
        let mut child = std::process::Command::new(BIN)
            .args(["--width", "2400", "--height", "2400", "--out", "x.png"])
            .current_dir(&dir)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let writing = || {
            std::fs::read_dir(&dir)
                .unwrap()
                .flatten()
                .any(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        };
        let start = std::time::Instant::now();
        while !writing() && start.elapsed().as_secs() < 60 {
            if child.try_wait().unwrap().is_some() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert!(writing(), "{signal}: never saw the temporary file");
        let killed = std::process::Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(130), "{signal}: {status:?}");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert!(left.is_empty(), "{signal}: left {left:?}");
    }
}

/// A path with a newline in it (or a quote) is quoted in the message,
/// which stays one line.
#[test]
fn paths_in_messages_are_quoted() {
    let dir = scratch("quoted");
    for args in [
        ["--texture", "no\nsuch \"photo\".png"],
        ["--out", "no\nsuch/folder/x.png"],
    ] {
        let o = run(&dir, &args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains("\\n"), "{args:?}: not quoted: {stderr}");
    }
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_affine")), &[]);
}
