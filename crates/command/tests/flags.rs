//! The shared command line, read against an offer: defaults, values,
//! refusals, help.

use command::{CliError, Panel, parse};
use scenes::{Memory, Offer, Quad, SceneName, SceneRequest, Shade};
use std::path::PathBuf;

/// What the quad binaries measure.
const MEMORY: Memory = Memory {
    panel: 21,
    figure: 26,
};

/// A binary of two scenes.
const QUAD_AND_FLOOR: Offer = Offer {
    binary: "two",
    about: "",
    scenes: &[SceneName::Quad, SceneName::Floor],
    memory: MEMORY,
    inspects: false,
};

const QUAD_ONLY: Offer = Offer {
    binary: "demo",
    about: "test",
    scenes: &[SceneName::Quad],
    memory: MEMORY,
    inspects: false,
};

fn invalid(args: &[&str]) -> String {
    match parse(&QUAD_ONLY, args) {
        Err(CliError::Invalid(line)) => line,
        other => panic!("{args:?} gave {other:?}"),
    }
}

#[test]
fn defaults_are_those_of_scenes_md() {
    let r = parse(&QUAD_ONLY, Vec::<&str>::new()).unwrap();
    assert_eq!(r.view.scene, SceneRequest::Quad(Quad::default()));
    assert_eq!((r.panel, r.view.shade), (Panel::Both, Shade::Checker));
    assert_eq!(r.out, PathBuf::from("out/demo.png"));
    assert!(r.default_out);
}

#[test]
fn values_are_read() {
    let args = [
        "--width", "333", "--height", "217", "--tilt", "-30", "--fov", "90", "--panel", "affine",
        "--shade", "uv", "--out", "x.png",
    ];
    let r = parse(&QUAD_ONLY, args).unwrap();
    let SceneRequest::Quad(q) = r.view.scene else {
        panic!()
    };
    assert_eq!(
        (q.width, q.height, q.tilt_deg, q.fov_deg),
        (333, 217, -30.0, 90.0)
    );
    assert_eq!(
        (r.panel, r.view.shade, r.default_out),
        (Panel::Affine, Shade::Uv, false)
    );
}

#[test]
fn every_bad_input_is_one_line() {
    let cases: &[&[&str]] = &[
        &["--bogus"],
        &["--width"],
        &["--width", "abc"],
        &["--width", "-5"],
        &["--width", "0"],
        &["--width", "100000"],
        &["--checks", "0"],
        &["--tilt", "90"],
        &["--tilt", "-95"],
        &["--tilt", "NaN"],
        &["--fov", "0"],
        &["--fov", "180"],
        &["--distance", "0"],
        &["--distance", "inf"],
        &["--panel", "sideways"],
        &["--shade", "lit"],
        &["--pitch", "10"],
        &["--scene", "floor"],
        &["--cubemap", "sky"],
    ];
    for args in cases {
        let line = invalid(args);
        assert!(
            line.starts_with("demo: ") && !line.contains('\n'),
            "{args:?}: {line:?}"
        );
    }
}

#[test]
fn help_lists_only_what_the_binary_offers() {
    let CliError::Help(text) = parse(&QUAD_ONLY, ["--help"]).unwrap_err() else {
        panic!()
    };
    assert!(text.contains("--tilt") && text.contains("--shade"));
    assert!(!text.contains("--pitch") && !text.contains("--cubemap") && !text.contains("--scene"));
}

#[test]
fn a_binary_of_several_scenes_takes_their_flags() {
    let offer = QUAD_AND_FLOOR;
    let r = parse(
        &offer,
        ["--scene", "floor", "--pitch", "-10", "--shade", "uv"],
    )
    .unwrap();
    let SceneRequest::Floor(f) = r.view.scene else {
        panic!()
    };
    assert_eq!((f.pitch_deg, f.checks), (-10.0, 100));
    assert_eq!(r.out, PathBuf::from("out/two-floor-uv.png"));
    assert!(parse(&offer, ["--scene", "floor", "--tilt", "3"]).is_err());
}

/// A number a 32-bit float cannot hold is refused as typed, naming the
/// flag; a negative size names its flag; a field of view that underflows
/// is refused.
#[test]
fn values_are_refused_as_typed_naming_the_flag() {
    let huge = invalid(&["--tilt", "1e308"]);
    assert!(
        huge.contains("'1e308'") && huge.contains("--tilt") && huge.contains("too large"),
        "{huge}"
    );
    let tiny = invalid(&["--distance", "1e-300"]);
    assert!(
        tiny.contains("'1e-300'") && tiny.contains("too close to 0"),
        "{tiny}"
    );
    for v in ["-1", "-inf"] {
        let width = invalid(&["--width", v]);
        assert!(
            width.contains("--width") && width.contains(&format!("'{v}'")),
            "{width}"
        );
    }
    let tilt = invalid(&["--tilt", "90.0000001"]);
    assert!(
        tilt.contains("--tilt 90.0000001:"),
        "as typed, not as parsed: {tilt}"
    );
    let fov = invalid(&["--fov", "1e-45"]);
    assert!(
        fov.contains("--fov") && fov.contains("[0.01, 180)"),
        "{fov}"
    );
}

/// The help of a flag names only the scenes this binary draws.
#[test]
fn help_names_only_the_offered_scenes() {
    let CliError::Help(text) = parse(&QUAD_AND_FLOOR, ["--help"]).unwrap_err() else {
        panic!()
    };
    assert!(
        !text.contains("mirror") && !text.contains("bumps") && !text.contains("skybox"),
        "{text}"
    );
    assert!(
        text.contains("quad: degrees the top edge tips away"),
        "{text}"
    );
}

#[test]
fn negative_numbers_in_any_spelling_are_values() {
    for (flag, value, expected) in [
        ("--tilt", "-.5", -0.5),
        ("--tilt", "-1e-3", -1e-3),
        ("--tilt", "-0", 0.0),
    ] {
        let r = parse(&QUAD_ONLY, [flag, value]).unwrap_or_else(|e| panic!("{value}: {e}"));
        let SceneRequest::Quad(q) = r.view.scene else {
            panic!()
        };
        assert_eq!(q.tilt_deg, expected, "{value}");
    }
    let floor = Offer {
        binary: "f",
        about: "",
        scenes: &[SceneName::Floor],
        memory: MEMORY,
        inspects: false,
    };
    let r = parse(&floor, ["--pitch", "-1e1"]).unwrap();
    let SceneRequest::Floor(f) = r.view.scene else {
        panic!()
    };
    assert_eq!(f.pitch_deg, -10.0);
}

#[test]
fn scene_lists_and_takes_only_the_offered_scenes() {
    let offer = QUAD_AND_FLOOR;
    let CliError::Help(help) = parse(&offer, ["--help"]).unwrap_err() else {
        panic!()
    };
    assert!(help.contains("[possible values: quad, floor]"), "{help}");
    let CliError::Invalid(line) = parse(&offer, ["--scene", "skybox"]).unwrap_err() else {
        panic!()
    };
    assert!(
        line.contains("skybox") && line.contains("quad, floor") && !line.contains('\n'),
        "{line}"
    );
}

#[test]
fn help_states_the_defaults_the_scenes_have() {
    let CliError::Help(help) = parse(&QUAD_ONLY, ["--help"]).unwrap_err() else {
        panic!()
    };
    let q = Quad::default();
    for (flag, default) in [
        ("--tilt", q.tilt_deg.to_string()),
        ("--distance", q.distance.to_string()),
        ("--width", q.width.to_string()),
    ] {
        let at = help.find(flag).expect(flag);
        let text = &help[at..];
        let end = text[2..].find("--").map_or(text.len(), |k| k + 2);
        assert!(
            text[..end].contains(&format!("[default: {default}")),
            "{flag}: {}",
            &text[..end]
        );
    }
}

/// The names the lecture's vocabulary gives itself (in messages, default
/// file names) are the names the command line takes.
#[test]
fn names_on_the_command_line_are_the_vocabulary_s() {
    use clap::ValueEnum;
    for scene in SceneName::value_variants() {
        let value = scene.to_possible_value().expect("a value");
        assert_eq!(value.get_name(), scene.name());
    }
    for shade in Shade::value_variants() {
        let value = shade.to_possible_value().expect("a value");
        assert_eq!(value.get_name(), shade.name());
    }
}

/// The same for the materials and the normal-map conventions.
#[test]
fn material_and_convention_names_are_the_command_line_s() {
    use clap::ValueEnum;
    use scenes::{Convention, Material};
    for m in Material::value_variants() {
        assert_eq!(m.to_possible_value().expect("a value").get_name(), m.name());
    }
    for c in Convention::value_variants() {
        assert_eq!(c.to_possible_value().expect("a value").get_name(), c.name());
    }
}

/// A request past the memory rule is one line naming the flags to lower
/// and a size that fits, before anything is drawn; that size is accepted.
#[test]
fn a_request_too_large_for_memory_is_refused_first() {
    let CliError::Invalid(line) =
        parse(&QUAD_ONLY, ["--width", "8192", "--height", "8192"]).unwrap_err()
    else {
        panic!()
    };
    assert!(!line.contains('\n'), "{line}");
    assert!(line.contains("--width") && line.contains("GB"), "{line}");
    let side: u32 = line
        .rsplit("about ")
        .next()
        .and_then(|t| t.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no size in {line}"));
    let fits = side.to_string();
    assert!(parse(&QUAD_ONLY, ["--width", &fits, "--height", &fits]).is_ok());
    let over = (side + 64).to_string();
    assert!(parse(&QUAD_ONLY, ["--width", &over, "--height", &over]).is_err());
    // One raw panel takes less, and fits at that size.
    assert!(
        parse(
            &QUAD_ONLY,
            ["--width", &over, "--height", &over, "--panel", "correct"]
        )
        .is_ok()
    );
}

/// The binaries print the path they wrote, one a line: an `--out` with a
/// line break in it is refused, in one line.
#[test]
fn an_out_path_with_a_line_break_is_refused() {
    for out in ["a\nb.png", "x\r.png"] {
        let CliError::Invalid(line) = parse(&QUAD_ONLY, ["--out", out]).unwrap_err() else {
            panic!()
        };
        assert!(
            !line.contains('\n') && line.contains("line break"),
            "{line}"
        );
    }
}
