//! The viewer's binary: bad flags and a missing display end it with one
//! line and status 2, before any window or file.

use std::process::{Command, Output};

fn viewer(args: &[&str], display: Option<&str>) -> Output {
    let dir = tempfile::Builder::new()
        .prefix("viewer-cli-")
        .tempdir()
        .expect("a scratch folder");
    let dir = dir.path();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_viewer"));
    cmd.args(args)
        .current_dir(dir)
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .env_remove("DISPLAY");
    if let Some(d) = display {
        cmd.env("DISPLAY", d);
    }
    let out = cmd.output().expect("the viewer runs");
    assert!(
        !dir.join("out").exists(),
        "{args:?}: nothing may be written"
    );
    out
}

fn assert_one_line_status_2(out: &Output, says: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.starts_with("viewer: "), "{err}");
    assert!(err.contains(says), "{err} should say {says}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn without_a_display_it_says_so_in_one_line() {
    let out = viewer(&[], None);
    assert_one_line_status_2(&out, "no display");
}

#[test]
fn an_unreachable_display_is_one_line_too() {
    let out = viewer(&["--scene", "skybox"], Some(":4093"));
    assert_one_line_status_2(&out, "no display");
}

#[test]
fn bad_flags_are_refused_before_the_window() {
    for (args, says) in [
        (&["--panel", "sideways"][..], "--panel sideways"),
        (&["--panel"][..], "needs a value"),
        (&["--filter", "anisotropic"][..], "--filter anisotropic"),
        (
            &["--scene", "skybox", "--filter", "mipmapped"][..],
            "offers nearest, bilinear",
        ),
        (
            &["--scene", "quad", "--shade", "uv", "--filter=bilinear"][..],
            "offers nearest",
        ),
        (&["--tilt", "95"][..], "--tilt"),
        (&["--scene", "floor", "--tilt", "10"][..], "does not apply"),
        (&["--width", "0"][..], "--width"),
        (&["--out", "a.png"][..], "saves with the S key"),
        (
            &["--scene", "mirror", "--cubemap", "/no/such/folder"][..],
            "/no/such/folder",
        ),
        (
            &["--scene", "bumps", "--normal-map", "/no/such.png"][..],
            "/no/such.png",
        ),
        (&["--frobnicate"][..], "--frobnicate"),
    ] {
        let out = viewer(args, Some(":4093"));
        assert_one_line_status_2(&out, says);
    }
}

#[test]
fn help_lists_the_viewers_flags_and_the_scenes_flags() {
    let out = viewer(&["--help"], None);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    for flag in [
        "--panel",
        "--filter",
        "--scene",
        "--tilt",
        "--cubemap",
        "H shows the keys",
    ] {
        assert!(text.contains(flag), "--help names {flag}:\n{text}");
    }
}
