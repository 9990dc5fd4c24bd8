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
    let r = run("04");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let path = String::from_utf8(r.stdout).unwrap();
    assert!(path.trim().ends_with(".gif"), "{path}");
    assert!(dir.join(path.trim()).is_file());
    let r = run("28");
    assert_eq!(r.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("01 to 27"), "{stderr}");
    let _ = std::fs::remove_dir_all(dir);
}

/// `ch15` writes its set all or nothing: a run that fails half-way (here
/// on an unreadable `--texture`, at the second figure) leaves the last
/// set exactly as it was and nothing of its own; a file the student put
/// in `out/ch15/` is never removed, and figures that are no longer made
/// are (the manifest names what `ch15` wrote).
#[test]
fn the_figure_set_is_written_all_or_nothing() {
    let dir = std::env::temp_dir().join(format!("ch15-set-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let figures = dir.join("out/ch15");
    std::fs::create_dir_all(&figures).unwrap();
    std::fs::write(figures.join("07-mine.png"), "the student's").unwrap();
    let ch15 = |args: &[&str]| {
        Command::new(BIN)
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let listing = || {
        let mut all: Vec<(String, Vec<u8>)> = std::fs::read_dir(&figures)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect();
        all.sort();
        all
    };
    let first = ch15(&["figures"]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    // A figure an older ch15 wrote and this one does not make, and a
    // student's files the manifest names without their fingerprints (as a
    // planted manifest would).
    std::fs::write(figures.join("99-gone.png"), "old").unwrap();
    std::fs::write(figures.join("notes.txt"), "mine").unwrap();
    std::fs::write(figures.join("08-mine.png"), "mine").unwrap();
    let manifest = figures.join(".ch15-wrote");
    let mut names = std::fs::read_to_string(&manifest).unwrap();
    names.push_str(&format!("99-gone.png {:016x}\n", fnv(b"old")));
    names.push_str("notes.txt\n08-mine.png 0123456789abcdef\n");
    std::fs::write(&manifest, names).unwrap();
    let before = listing();

    // A folder where figure 05 goes: refused before anything is drawn or
    // moved, and nothing changes.
    let name05 = before
        .iter()
        .map(|(n, _)| n.clone())
        .find(|n| n.starts_with("05-"))
        .unwrap();
    std::fs::remove_file(figures.join(&name05)).unwrap();
    std::fs::create_dir(figures.join(&name05)).unwrap();
    let refused = ch15(&["figures"]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("not a regular file"));
    std::fs::remove_dir(figures.join(&name05)).unwrap();
    let kept = before.iter().find(|(n, _)| *n == name05).unwrap();
    std::fs::write(figures.join(&name05), &kept.1).unwrap();
    assert!(listing() == before, "a refused run changed the figure set");

    let failed = ch15(&["figures", "--texture", "missing.png"]);
    assert_eq!(failed.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&failed.stderr).lines().count(), 1);
    assert!(failed.stdout.is_empty(), "a failed run printed paths");
    assert!(listing() == before, "a failed run changed the figure set");

    let again = ch15(&["figures"]);
    assert!(again.status.success());
    let after: Vec<String> = listing().into_iter().map(|(n, _)| n).collect();
    for mine in ["07-mine.png", "08-mine.png", "notes.txt"] {
        assert!(
            after.contains(&mine.to_string()),
            "the student's {mine} went"
        );
    }
    assert!(
        !after.contains(&"99-gone.png".to_string()),
        "a stale figure stayed"
    );
    assert!(
        !after
            .iter()
            .any(|n| n.starts_with(".ch15-new") || n.starts_with(".ch15-gif")),
        "a temporary was left: {after:?}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// FNV-1a, 64 bits, as ch15's manifest fingerprints a file.
fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Refusals are one line, exit 2, and leave nothing, not even an empty
/// `out/ch15`: a `--texture` for a figure it would not change, one that
/// cannot be read (found before anything is drawn), a missing argument
/// (named).
#[test]
fn refusals_name_what_is_wrong_and_leave_nothing() {
    let dir = std::env::temp_dir().join(format!("ch15-refusals-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let photo = dir.join("photo.png");
    image::RgbImage::from_pixel(4, 4, image::Rgb([1, 2, 3]))
        .save(&photo)
        .unwrap();
    let ch15 = |args: &[&str]| {
        Command::new(BIN)
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let photo = photo.to_str().unwrap();
    for (args, says) in [
        (
            vec!["figure", "01", "--texture", photo],
            "would change nothing",
        ),
        (
            vec!["figures", "--texture", "/dev/zero"],
            "not a regular file",
        ),
        (vec!["compare"], "<CRATE>"),
        (vec!["reset"], "<CRATE>"),
    ] {
        let r = ch15(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!dir.join("out").exists(), "{args:?} left out/");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// Stopped by Ctrl-C half-way, `ch15` removes its unfinished set (the
/// folder it draws into) and exits with 130.
#[test]
fn ctrl_c_leaves_no_unfinished_set() {
    let dir = std::env::temp_dir().join(format!("ch15-sigint-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let figures = dir.join("out/ch15");
    std::fs::create_dir_all(&figures).unwrap();
    let mut child = Command::new(BIN)
        .arg("figures")
        .current_dir(&dir)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let ours = || -> Vec<String> {
        std::fs::read_dir(&figures)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| {
                n.starts_with(".ch15-new") || n.starts_with(".ch15-gif") || n.ends_with(".tmp")
            })
            .collect()
    };
    let start = std::time::Instant::now();
    while ours().is_empty() && start.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert!(!ours().is_empty(), "never saw the set being drawn");
    std::thread::sleep(std::time::Duration::from_millis(100)); // a figure or two in
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "{status:?}");
    assert!(ours().is_empty(), "left {:?}", ours());
    let _ = std::fs::remove_dir_all(dir);
}
