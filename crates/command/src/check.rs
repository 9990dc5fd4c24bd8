//! Checks every comparison binary's tests run on the binary itself, as a
//! student runs it: what `SCENES.md` asks of its command line.

use std::path::Path;
use std::process::{Command, Output};

/// Command lines that every binary of the `quad` scene must refuse.
pub const BAD_QUAD_INPUTS: &[&[&str]] = &[
    &["--bogus"],
    &["--width"],
    &["--width", "-5"],
    &["--width", "0"],
    &["--width", "abc"],
    &["--height", "99999"],
    &["--checks", "0"],
    &["--tilt", "90"],
    &["--tilt", "-120"],
    &["--fov", "0"],
    &["--fov", "180"],
    &["--fov", "nan"],
    &["--distance", "-1"],
    &["--pitch", "10"],
    &["--panel", "left"],
    &["--shade", "normal"],
];

/// A fresh, empty scratch folder for one test, never another's (two
/// tests of one binary may ask for the same name at once). It is removed
/// with everything in it when the value is dropped, also when the test
/// fails: a test run leaves nothing behind in the temporary folder.
pub fn scratch(name: &str) -> Scratch {
    let dir = tempfile::Builder::new()
        .prefix(&format!("command-check-{name}-"))
        .tempdir()
        .expect("a scratch folder in the temporary folder");
    Scratch(dir)
}

/// A test's scratch folder: a [`Path`], removed when dropped.
pub struct Scratch(tempfile::TempDir);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        self.0.path()
    }
}

/// Runs `binary` with `args` in the folder `dir`.
pub fn run(binary: &Path, dir: &Path, args: &[&str]) -> Output {
    Command::new(binary)
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// Asserts that `binary` refuses each command line of `cases` (plus an
/// `--out` into a folder that does not exist, an `--out` that is a folder,
/// and one under a file): exit status 2, exactly one line on standard
/// error, an existing `--out` file left untouched, and no other file
/// written.
pub fn assert_refuses(binary: &Path, cases: &[&[&str]]) {
    let dir = scratch(&format!(
        "bad-{}",
        binary.file_name().unwrap_or_default().to_string_lossy()
    ));
    let out = dir.join("x.png");
    std::fs::write(&out, b"keep me").expect("write");
    let out_arg = out.to_str().expect("utf-8 path").to_string();
    let missing = dir.join("no/such/folder/x.png");
    let missing_arg = missing.to_str().expect("utf-8 path").to_string();
    // An --out that is a folder, and one whose folder is a file.
    let folder = dir.join("a-folder");
    std::fs::create_dir_all(&folder).expect("folder");
    let folder_arg = folder.to_str().expect("utf-8 path").to_string();
    let under_file_arg = out.join("x.png").to_str().expect("utf-8 path").to_string();
    let mut all: Vec<Vec<&str>> = cases
        .iter()
        .map(|c| c.iter().copied().chain(["--out", &out_arg]).collect())
        .collect();
    for bad_out in [&missing_arg, &folder_arg, &under_file_arg] {
        all.push(vec!["--width", "8", "--height", "8", "--out", bad_out]);
    }
    for args in &all {
        let r = run(binary, &dir, args);
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(
            stderr.lines().count(),
            1,
            "{args:?}: not one line: {stderr}"
        );
        assert!(r.stdout.is_empty(), "{args:?} printed a path");
        assert_eq!(
            std::fs::read(&out).expect("read"),
            b"keep me",
            "{args:?} touched --out"
        );
    }
    let names: Vec<_> = std::fs::read_dir(&dir)
        .expect("read dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    let mut names = names;
    names.sort();
    assert_eq!(names, ["a-folder", "x.png"], "stray files were left");
    assert_eq!(
        std::fs::read_dir(&folder).expect("folder").count(),
        0,
        "a file was left in the --out folder"
    );
}

/// Asserts the facts every comparison of the `quad` scene shows, whatever
/// crate draws it with `render`:
///
/// - at tilt 0 every vertex has the same `w`, and the two panels are the
///   same picture, bit for bit (`SCENES.md`);
/// - tilted, both panels cover the same pixels, and the affine one is off
///   by more than 0.05 in uv somewhere (so the modes cannot be swapped or
///   made equal unnoticed);
/// - the diagonal shared by the two triangles leaves no hole where it
///   passes exactly through pixel centres (tilt 0, square panel);
/// - a quad reaching the near plane is refused, naming the clipping crate.
pub fn assert_comparison_facts(render: scenes::comparison::Render) {
    use scenes::Interpolation::{NoPerspective, Smooth};
    use scenes::Quad;
    let quad = |width, height, tilt_deg, fov_deg| Quad {
        width,
        height,
        tilt_deg,
        fov_deg,
        ..Quad::default()
    };
    for (w, h, fov) in [(512, 512, 60.0), (333, 217, 45.0), (64, 200, 100.0)] {
        let scene = quad(w, h, 0.0, fov).scene();
        let (a, c) = (
            render(&scene, NoPerspective).unwrap(),
            render(&scene, Smooth).unwrap(),
        );
        let differ = a
            .pixels()
            .iter()
            .zip(c.pixels())
            .filter(|(x, y)| x != y)
            .count();
        assert_eq!(
            differ, 0,
            "tilt 0, {w}x{h}, fov {fov}: {differ} pixels differ"
        );
    }

    let scene = quad(333, 217, 60.0, 60.0).scene();
    let (a, c) = (
        render(&scene, NoPerspective).unwrap(),
        render(&scene, Smooth).unwrap(),
    );
    let mut max_error = 0f32;
    for (x, y) in a.pixels().iter().zip(c.pixels()) {
        assert_eq!(x.is_some(), y.is_some(), "the modes cover different pixels");
        if let (Some(x), Some(y)) = (x, y) {
            max_error = max_error.max((*x - *y).abs().max_element());
        }
    }
    assert!(
        max_error > 0.05,
        "max uv error {max_error}: too small for a 60 degree tilt"
    );

    let uv = render(&quad(512, 512, 0.0, 60.0).scene(), Smooth).unwrap();
    for k in 110..402 {
        assert!(uv.get(k, k).is_some(), "hole on the diagonal at ({k}, {k})");
    }

    let near = Quad {
        distance: 0.5,
        ..Quad::default()
    };
    let err = render(&near.scene(), Smooth).unwrap_err();
    assert!(err.to_string().contains("clipping"), "{err}");
}

/// Asserts that `binary`, run with `args` plus `--width 333 --height 217`
/// (an odd size on purpose) and `--out`, writes exactly one PNG of that
/// size, 16-bit when `sixteen_bit`, 8-bit otherwise, and prints its path.
pub fn assert_writes_raw_panel(binary: &Path, args: &[&str], sixteen_bit: bool) {
    let dir = scratch(&format!(
        "raw-{}",
        binary.file_name().unwrap_or_default().to_string_lossy()
    ));
    let out = dir.join("panel.png");
    let out_arg = out.to_str().expect("utf-8 path");
    let mut all = vec!["--width", "333", "--height", "217", "--out", out_arg];
    all.extend_from_slice(args);
    let r = run(binary, &dir, &all);
    assert!(
        r.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert_eq!(
        String::from_utf8_lossy(&r.stdout).trim(),
        out_arg,
        "{all:?} must print the path it wrote"
    );
    let img =
        image::load_from_memory(&std::fs::read(&out).expect("the PNG written")).expect("a PNG");
    let colour = if sixteen_bit {
        image::ColorType::Rgb16
    } else {
        image::ColorType::Rgb8
    };
    assert_eq!(
        (img.width(), img.height(), img.color()),
        (333, 217, colour),
        "{all:?}"
    );
}

/// A PNG file whose header claims `width × height` 8-bit RGB pixels and
/// holds none: a loader must refuse it before allocating anything.
pub fn claimed_png(width: u32, height: u32) -> Vec<u8> {
    let crc32 = |bytes: &[u8]| {
        let mut crc = 0xffff_ffffu32;
        for &b in bytes {
            crc ^= b as u32;
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xedb8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    };
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend(width.to_be_bytes());
    ihdr.extend(height.to_be_bytes());
    ihdr.extend([8, 2, 0, 0, 0]); // 8-bit RGB
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(13u32.to_be_bytes());
    png.extend(&ihdr);
    png.extend(crc32(&ihdr).to_be_bytes());
    png
}

/// Asserts what `SCENES.md`'s `--inspect X,Y` asks of `binary` (with
/// `args`, on a 64 x 48 panel): at the centre pixel, text naming the
/// pixel and both panels, and with `--json` one line of JSON for both;
/// at the corner `(0, 0)` either the values or, where nothing covers it,
/// a panel that says so; a pixel outside the panel, and `--json` without
/// `--inspect`, one line and exit status 2; and never a file written.
pub fn assert_inspects(binary: &Path, args: &[&str]) {
    let dir = scratch(&format!(
        "inspect-{}",
        binary.file_name().unwrap_or_default().to_string_lossy()
    ));
    let with = |more: &[&str]| {
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["--width", "64", "--height", "48"]);
        all.extend(more);
        run(binary, &dir, &all)
    };
    let text = with(&["--inspect", "32,24"]);
    let out = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.status.success(),
        "{out}{}",
        String::from_utf8_lossy(&text.stderr)
    );
    assert!(
        out.starts_with("pixel (32, 24): its centre is (32.5, 24.5)"),
        "{out}"
    );
    assert!(
        out.contains("(wrong)") || out.contains("wrong panel") || out.contains("affine panel"),
        "{out}"
    );
    assert!(
        out.contains("(correct)") || out.contains("correct panel"),
        "{out}"
    );
    assert!(out.contains("colour"), "no colour line:\n{out}");
    let json = with(&["--inspect", "32,24", "--json"]);
    let line = String::from_utf8_lossy(&json.stdout);
    assert!(json.status.success() && line.lines().count() == 1, "{line}");
    assert!(
        line.starts_with("{\"pixel\":[32,24],\"noperspective\":"),
        "{line}"
    );
    assert!(line.contains(",\"smooth\":"), "{line}");
    assert_eq!(
        line.matches('{').count(),
        line.matches('}').count(),
        "{line}"
    );
    assert!(!line.contains("NaN") && !line.contains("inf"), "{line}");
    let corner = with(&["--inspect", "0,0"]);
    assert!(corner.status.success());
    let out = String::from_utf8_lossy(&corner.stdout);
    assert!(
        out.contains("no triangle covers this pixel") || out.contains("colour"),
        "{out}"
    );
    for bad in [
        &["--inspect", "64,0"][..],
        &["--inspect", "0,48"],
        &["--inspect", "1;2"],
        &["--json"],
    ] {
        let r = with(bad);
        assert_eq!(r.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(err.lines().count(), 1, "{bad:?}: {err}");
    }
    let written: Vec<_> = std::fs::read_dir(&dir).expect("scratch").collect();
    assert!(written.is_empty(), "--inspect wrote {written:?}");
}
