//! The binary as a student runs it, with cube maps that are missing,
//! mismatched or broken.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::{assert_refuses, assert_writes_raw_panel, claimed_png, scratch};
use std::path::Path;

const BIN: &str = env!("CARGO_BIN_EXE_cubemap");

fn write_faces(dir: &Path, size: impl Fn(usize) -> (u32, u32)) {
    std::fs::create_dir_all(dir).unwrap();
    for (k, name) in ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"]
        .iter()
        .enumerate()
    {
        let (w, h) = size(k);
        image::RgbImage::from_pixel(w, h, image::Rgb([40 * k as u8, 100, 200]))
            .save(dir.join(name))
            .unwrap();
    }
}

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let dir = scratch("cubemap-bad");
    let (uneven, oblong, partial) = (dir.join("uneven"), dir.join("oblong"), dir.join("partial"));
    write_faces(&uneven, |k| if k == 3 { (8, 8) } else { (16, 16) });
    write_faces(&oblong, |k| if k == 0 { (16, 12) } else { (16, 16) });
    write_faces(&partial, |_| (16, 16));
    std::fs::remove_file(partial.join("nz.png")).unwrap();
    let huge = dir.join("huge");
    write_faces(&huge, |_| (16, 16));
    std::fs::write(huge.join("pz.png"), claimed_png(100_000, 100_000)).unwrap();
    // Faces over MAX_FACE: six 12288 x 12288 faces were once read (5.3 GB).
    let big = dir.join("big");
    write_faces(&big, |_| (16, 16));
    for f in ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"] {
        std::fs::write(big.join(f), claimed_png(12288, 12288)).unwrap();
    }
    let corrupt = dir.join("corrupt");
    write_faces(&corrupt, |_| (16, 16));
    std::fs::write(corrupt.join("py.png"), b"\x89PNG\r\n\x1a\nnot really").unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (a, b, c, d, missing) = (
        s(&uneven),
        s(&oblong),
        s(&partial),
        s(&corrupt),
        s(&dir.join("nothing")),
    );
    let e = s(&huge);
    let g = s(&big);
    // Refused by its header, before any decoding.
    let r = command::check::run(Path::new(BIN), &dir, &["--cubemap", &g, "--out", "x.png"]);
    assert!(
        String::from_utf8_lossy(&r.stderr).contains("exceeds limit"),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let cases: Vec<Vec<&str>> = vec![
        vec!["--cubemap", &a],
        vec!["--cubemap", &b],
        vec!["--cubemap", &c],
        vec!["--cubemap", &d],
        vec!["--cubemap", &e],
        vec!["--cubemap", &g],
        vec!["--cubemap", &missing],
        vec!["--fov", "180"],
        vec!["--pitch", "91"],
        vec!["--yaw", "nan"],
        vec!["--tilt", "10"],
        vec!["--shade", "uv"],
        vec!["--width", "0"],
    ];
    let cases: Vec<&[&str]> = cases.iter().map(|c| c.as_slice()).collect();
    assert_refuses(Path::new(BIN), &cases);
}

/// A `--cubemap` that is a FIFO, a device or a link loop is said to be
/// what it is (not "does not exist"), in one line, without waiting on it.
#[cfg(unix)]
#[test]
fn a_cube_map_that_is_no_file_says_what_it_is() {
    let dir = scratch("cubemap-special");
    let made = std::process::Command::new("mkfifo")
        .arg(dir.join("fifo"))
        .status();
    std::os::unix::fs::symlink("loop", dir.join("loop")).unwrap();
    let say = |arg: &str| {
        let r = command::check::run(Path::new(BIN), &dir, &["--cubemap", arg, "--out", "x.png"]);
        assert_eq!(r.status.code(), Some(2));
        String::from_utf8_lossy(&r.stderr).into_owned()
    };
    if made.is_ok_and(|s| s.success()) {
        assert!(say("fifo").contains("neither a folder of faces nor a regular file"));
    }
    assert!(say("/dev/zero").contains("neither a folder of faces nor a regular file"));
    assert!(say("loop").contains("cannot read cube map"));
    assert!(!dir.join("x.png").exists());
}

#[test]
fn raw_panels_and_users_cube_maps() {
    let dir = scratch("cubemap-user");
    write_faces(&dir.join("faces"), |_| (16, 16));
    let cross = dir.join("cross.png");
    cubemap::CubeMap::procedural(16)
        .to_cross([0, 0, 0])
        .save(&cross)
        .unwrap();
    assert_writes_raw_panel(Path::new(BIN), &["--panel", "correct"], false);
    assert_writes_raw_panel(
        Path::new(BIN),
        &[
            "--panel",
            "affine",
            "--cubemap",
            dir.join("faces").to_str().unwrap(),
        ],
        false,
    );
    assert_writes_raw_panel(
        Path::new(BIN),
        &[
            "--panel",
            "correct",
            "--cubemap",
            cross.to_str().unwrap(),
            "--yaw",
            "-30",
        ],
        false,
    );
}

/// HDR environments (`--exposure`): a Radiance `.hdr` cross whose linear
/// light tone-maps (`canvas::tone_map`) to the procedural map's colours
/// draws the skybox the PNG cross draws, to the precision of Radiance's
/// shared-exponent pixels; one stop of exposure brightens it; an exposure
/// on an 8-bit map is one line and exit 2.
#[test]
fn an_hdr_cross_draws_as_its_tone_mapped_colours() {
    let dir = scratch("hdr");
    let cross = cubemap::CubeMap::procedural(64).to_cross([0, 0, 0]);
    let png = dir.join("cross.png");
    cross.save(&png).unwrap();
    let linear: Vec<image::Rgb<f32>> = cross
        .pixels()
        .map(|p| image::Rgb(p.0.map(|c| canvas::untone(c).unwrap_or(1e4))))
        .collect();
    let hdr = dir.join("cross.hdr");
    let file = std::io::BufWriter::new(std::fs::File::create(&hdr).unwrap());
    image::codecs::hdr::HdrEncoder::new(file)
        .encode(&linear, cross.width() as usize, cross.height() as usize)
        .unwrap();
    let panel = |map: &Path, extra: &[&str], name: &str| {
        let out = dir.join(name);
        let mut args = vec![
            "--panel",
            "correct",
            "--cubemap",
            map.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let r = command::check::run(Path::new(BIN), &dir, &args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        image::open(out).unwrap().into_rgb8()
    };
    let from_png = panel(&png, &[], "png.png");
    let from_hdr = panel(&hdr, &[], "hdr.png");
    let worst = from_png
        .pixels()
        .zip(from_hdr.pixels())
        .map(|(a, b)| {
            a.0.iter()
                .zip(b.0)
                .map(|(x, y)| x.abs_diff(y))
                .max()
                .unwrap()
        })
        .max()
        .unwrap();
    eprintln!("HDR cross against the PNG cross: worst channel difference {worst}");
    // Measured 4: a channel far dimmer than its pixel's brightest keeps few bits
    // of the shared-exponent mantissa.
    assert!(worst <= 5, "{worst}");
    let mean = |img: &image::RgbImage| {
        img.pixels()
            .map(|p| p.0.iter().map(|&c| c as f64).sum::<f64>())
            .sum::<f64>()
    };
    let brighter = panel(&hdr, &["--exposure", "1"], "brighter.png");
    assert!(mean(&brighter) > 1.05 * mean(&from_hdr));
    let truncated = dir.join("truncated.hdr");
    let bytes = std::fs::read(&hdr).unwrap();
    std::fs::write(&truncated, &bytes[..bytes.len() / 3]).unwrap();
    assert_refuses(
        Path::new(BIN),
        &[
            &["--cubemap", truncated.to_str().unwrap()],
            &["--cubemap", png.to_str().unwrap(), "--exposure", "1"],
            &["--exposure", "1"],
            &["--cubemap", hdr.to_str().unwrap(), "--exposure", "40"],
        ],
    );
}

/// `--inspect X,Y` (and `--json`): the lecture's variables at one pixel.
#[test]
fn inspects_a_pixel() {
    command::check::assert_inspects(std::path::Path::new(env!("CARGO_BIN_EXE_cubemap")), &[]);
}
