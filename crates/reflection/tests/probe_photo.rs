//! `reflection probe`, end to end as a student with a phone and a mirror
//! ball would use it: a photograph of the ball (synthesised here from a
//! known environment, placed off-centre in a larger frame, written as PNG
//! and as JPEG) becomes a cube map folder, which must match the known
//! environment, within the bounds stated below, except near `-z`, which
//! the ball holds only in its rim.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use command::check::scratch;
use cubemap::{CubeMap, Face, direction};
use glam::{DMat3, DVec3};
use image::RgbImage;
use reflection::probe::photograph;
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_reflection");

/// A smooth environment: each direction's colour is the direction itself,
/// `(d + 1) / 2` per channel, so an error in colour is an error in direction.
fn known() -> CubeMap {
    CubeMap::from_directions(64, |d| {
        let d = d.normalize();
        [d.x, d.y, d.z].map(|c| ((c + 1.0) / 2.0 * 255.0).round() as u8)
    })
}

/// The ball photographed (radius 300 px) and placed at `(450, 350)` in a
/// 900 x 700 frame of plain grey.
fn framed(camera: DMat3, camera_deg: f64) -> RgbImage {
    let ball = photograph(&known(), camera, 600, camera_deg);
    let mut frame = RgbImage::from_pixel(900, 700, image::Rgb([60, 60, 60]));
    for (x, y, p) in ball.enumerate_pixels() {
        let (u, v) = (x as f64 + 0.5 - 300.0, y as f64 + 0.5 - 300.0);
        if u * u + v * v <= 300.0 * 300.0 {
            frame.put_pixel(x + 150, y + 50, *p);
        }
    }
    frame
}

fn probe(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(BIN)
        .arg("probe")
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// The largest channel error of the recovered map against the known one,
/// over the texels whose direction is more than `clear_deg` from `-z`.
fn worst(map: &CubeMap, clear_deg: f64) -> u8 {
    let env = known();
    let n = map.size();
    let mut worst = 0;
    for f in Face::ALL {
        for j in 0..n {
            for i in 0..n {
                let d = direction(f, (i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64)
                    .normalize();
                if d.dot(-DVec3::Z).clamp(-1.0, 1.0).acos().to_degrees() < clear_deg {
                    continue;
                }
                let (got, want) = (
                    map.texel(f, i as i64, j as i64),
                    env.sample_nearest(d).unwrap(),
                );
                worst = worst.max(
                    got.iter()
                        .zip(want)
                        .map(|(a, b)| a.abs_diff(b))
                        .max()
                        .unwrap(),
                );
            }
        }
    }
    worst
}

#[test]
fn a_photographed_ball_becomes_the_cube_map_it_shows() {
    let dir = scratch("probe-one");
    let photo = framed(DMat3::IDENTITY, 0.0);
    photo.save(dir.join("ball.png")).unwrap();
    photo.save(dir.join("ball.jpg")).unwrap();
    for (file, circle, bound) in [
        ("ball.png", Some("450,350,300"), 6),
        ("ball.png", None, 6),
        ("ball.jpg", Some("450,350,300"), 12),
    ] {
        let out = dir.join(format!("cube-{file}-{}", circle.is_some()));
        let mut args = vec![file, "--out", out.to_str().unwrap(), "--size", "32"];
        if let Some(c) = circle {
            args.extend(["--circle", c]);
        }
        let r = probe(&dir, &args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        assert_eq!(
            String::from_utf8_lossy(&r.stdout).lines().count(),
            7,
            "six faces and the cross"
        );
        let map = CubeMap::read_folder(&out).unwrap();
        // Away from -z the ball has pixels to spare: measured 4 (PNG) and 6
        // (JPEG) of 255 beyond 45 degrees of -z; 4 and 22 within 20 degrees,
        // where one pixel of a 300-px ball spans 2 / (r cos(θ/2)) radians:
        // 1.5 degrees at 30 degrees from -z, 4.4 at 10, 8.8 at 5.
        let w = worst(&map, 45.0);
        eprintln!(
            "{file} circle {circle:?}: worst channel error {w} beyond 45 deg of -z, {} within 20 deg",
            worst(&map, 20.0)
        );
        assert!(w <= bound, "{file} {circle:?}: {w} > {bound}");
    }
}

#[test]
fn two_photographs_90_degrees_apart_cover_the_rim_and_the_camera() {
    let dir = scratch("probe-two");
    framed(DMat3::IDENTITY, 10.0)
        .save(dir.join("front.png"))
        .unwrap();
    framed(DMat3::from_rotation_y(std::f64::consts::FRAC_PI_2), 10.0)
        .save(dir.join("side.png"))
        .unwrap();
    let one = dir.join("one");
    let two = dir.join("two");
    let r = probe(
        &dir,
        &["front.png", "--out", one.to_str().unwrap(), "--size", "32"],
    );
    assert!(r.status.success());
    let r = probe(
        &dir,
        &[
            "front.png",
            "--second",
            "side.png",
            "--out",
            two.to_str().unwrap(),
            "--size",
            "32",
        ],
    );
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let (one, two) = (
        CubeMap::read_folder(&one).unwrap(),
        CubeMap::read_folder(&two).unwrap(),
    );
    // One photograph: the camera (black) shows on +z, and -z is the rim's.
    assert_eq!(one.sample_nearest(DVec3::Z), Some([0, 0, 0]));
    // Two: every direction, -z and +z included, within a few steps.
    let w = worst(&two, 0.0);
    eprintln!("two photographs: worst channel error {w} over every direction");
    assert!(w <= 8, "{w}");
}

#[test]
fn bad_photographs_are_one_line_and_write_nothing() {
    let dir = scratch("probe-bad");
    framed(DMat3::IDENTITY, 0.0)
        .save(dir.join("ball.png"))
        .unwrap();
    std::fs::write(dir.join("notes.jpg"), b"not a photograph").unwrap();
    let plain = RgbImage::from_pixel(64, 64, image::Rgb([60, 60, 60]));
    plain.save(dir.join("plain.png")).unwrap();
    for args in [
        vec!["ball.png", "--out", "o1", "--circle", "800,350,300"],
        vec!["ball.png", "--out", "o2", "--circle", "1,2"],
        vec!["notes.jpg", "--out", "o3"],
        vec!["plain.png", "--out", "o4"],
        vec!["missing.png", "--out", "o5"],
        vec!["ball.png", "--out", "o6", "--size", "0"],
        vec!["ball.png", "--out", "o7", "--second-circle", "1,2,3"],
    ] {
        let r = probe(&dir, &args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(!dir.join(args[2]).exists(), "{args:?} wrote {}", args[2]);
    }
}

/// The six faces and the cross are written all or nothing: with
/// `cross.png` a folder (or `ny.png` a FIFO) the probe says so in one
/// line, exit 2, and writes no face; a radius under 4 pixels is named as
/// such; a huge one is not printed in 301 digits.
#[test]
fn the_faces_and_the_cross_are_written_all_or_nothing() {
    let dir = scratch("probe-all");
    framed(DMat3::IDENTITY, 0.0)
        .save(dir.join("ball.png"))
        .unwrap();
    std::fs::create_dir_all(dir.join("cube/cross.png")).unwrap();
    let r = probe(&dir, &["ball.png", "--out", "cube", "--size", "16"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("not a regular file"), "{err}");
    let left: Vec<_> = std::fs::read_dir(dir.join("cube"))
        .unwrap()
        .flatten()
        .collect();
    assert_eq!(left.len(), 1, "faces were written: {left:?}");
    #[cfg(unix)]
    {
        std::fs::remove_dir(dir.join("cube/cross.png")).unwrap();
        let fifo = std::process::Command::new("mkfifo")
            .arg(dir.join("cube/ny.png"))
            .status();
        if fifo.is_ok_and(|s| s.success()) {
            let r = probe(&dir, &["ball.png", "--out", "cube", "--size", "16"]);
            assert_eq!(r.status.code(), Some(2));
            assert_eq!(std::fs::read_dir(dir.join("cube")).unwrap().count(), 1);
        }
    }
    // A folder name that is not UTF-8 is written as named.
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let name = std::ffi::OsStr::from_bytes(b"cube\xff");
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_reflection"))
            .arg("probe")
            .arg("ball.png")
            .arg("--out")
            .arg(name)
            .args(["--size", "8"])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        assert!(dir.join(name).join("cross.png").is_file());
    }
    let small = probe(&dir, &["ball.png", "--out", "o", "--circle", "30,30,2"]);
    assert!(String::from_utf8_lossy(&small.stderr).contains("under 4 pixels"));
    let huge = probe(
        &dir,
        &["ball.png", "--out", "o", "--circle", "256,256,1e300"],
    );
    let err = String::from_utf8_lossy(&huge.stderr);
    assert!(err.contains("1.000000e300") && err.len() < 200, "{err}");
    assert!(!dir.join("o").exists());
}

/// A Radiance `.hdr` photograph reads as linear light, tone-mapped as
/// stated (`canvas::tone_map`): its cube map is the one of the 8-bit
/// photograph that tone map makes of the file's own values, exactly; +1 EV
/// is brighter; `--exposure` on an 8-bit photograph is one line, exit 2.
#[test]
fn an_hdr_photograph_reads_as_linear_light() {
    let dir = scratch("probe-hdr");
    let photo = framed(DMat3::IDENTITY, 0.0);
    photo.save(dir.join("ball.png")).unwrap();
    let linear: Vec<image::Rgb<f32>> = photo
        .pixels()
        .map(|p| image::Rgb(p.0.map(|c| canvas::untone(c.min(250)).unwrap())))
        .collect();
    let file = std::io::BufWriter::new(std::fs::File::create(dir.join("ball.hdr")).unwrap());
    image::codecs::hdr::HdrEncoder::new(file)
        .encode(&linear, 900, 700)
        .unwrap();
    // What the file holds, tone-mapped here, as an 8-bit photograph.
    let stored = image::open(dir.join("ball.hdr")).unwrap().into_rgb32f();
    image::RgbImage::from_fn(900, 700, |x, y| {
        image::Rgb(canvas::tone_map(stored.get_pixel(x, y).0, 0.0))
    })
    .save(dir.join("expected.png"))
    .unwrap();
    let run = |args: &[&str]| {
        let r = probe(&dir, args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    };
    run(&["expected.png", "--out", "expected", "--size", "32"]);
    run(&["ball.hdr", "--out", "from-hdr", "--size", "32"]);
    run(&[
        "ball.hdr",
        "--out",
        "brighter",
        "--size",
        "32",
        "--exposure",
        "1",
    ]);
    let read = |name: &str| CubeMap::read_folder(&dir.join(name)).unwrap();
    let (expected, hdr, brighter) = (read("expected"), read("from-hdr"), read("brighter"));
    let sum = |m: &CubeMap| {
        Face::ALL
            .iter()
            .flat_map(|&f| m.face_image(f).pixels().flat_map(|p| p.0))
            .map(u64::from)
            .sum::<u64>()
    };
    for f in Face::ALL {
        assert_eq!(expected.face_image(f), hdr.face_image(f), "{f:?}");
    }
    assert!(sum(&brighter) > sum(&hdr), "+1 EV is not brighter");
    let r = probe(&dir, &["ball.png", "--out", "o", "--exposure", "1"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(!dir.join("o").exists());
}
