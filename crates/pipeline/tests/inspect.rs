//! The pixel inspector shows the pipeline's own values: at pixels all over
//! `quad` and `floor`, in both modes, the inspected `(u, v)` is the raw
//! panel's pixel, its texel the checker colour drawn there, the weights
//! sum to 1, and the corrected weights give back `(u, v)` (slides 24-29).

use pipeline::inspect::{seen, texel};
use scenes::{Floor, Interpolation, Quad, Scene};

fn scenes() -> Vec<Scene> {
    let small = Quad {
        width: 97,
        height: 71,
        ..Quad::default()
    };
    vec![
        small.scene(),
        Quad {
            tilt_deg: -35.0,
            fov_deg: 80.0,
            ..small
        }
        .scene(),
        Floor {
            width: 97,
            height: 71,
            ..Floor::default()
        }
        .scene(),
    ]
}

#[test]
fn the_inspected_values_are_the_picture_s() {
    let mut covered = 0;
    for scene in scenes() {
        let vp = scene.viewport;
        for mode in Interpolation::BOTH {
            let panel = pipeline::demo::render(&scene, mode).unwrap();
            let colours = canvas::shade_checker(&panel, scene.checks);
            for k in 0..400u32 {
                let (i, j) = ((k * 7919) % vp.width, (k * 104_729 / 7) % vp.height);
                let inspected = seen(&scene, mode, (i, j));
                let drawn = panel.get(i, j);
                assert_eq!(
                    inspected.map(|s| s.value),
                    drawn.map(|uv| uv.to_array()),
                    "{mode:?} ({i}, {j})"
                );
                let Some(s) = inspected else { continue };
                covered += 1;
                let l = s.fragment.weights;
                assert!((l[0] + l[1] + l[2] - 1.0).abs() < 1e-12, "{l:?}");
                assert!(
                    s.piece < s.pieces && s.pieces >= 1,
                    "piece {} of {}",
                    s.piece,
                    s.pieces
                );
                assert_eq!((s.fragment.i, s.fragment.j), (i, j));
                let (a, b) = texel(s.value, (scene.checks, scene.checks));
                let light = (a + b) % 2 == 0;
                let expected = if light { canvas::LIGHT } else { canvas::DARK };
                assert_eq!(
                    colours.get(i, j),
                    expected,
                    "texel ({a}, {b}) at ({i}, {j})"
                );
                if mode == Interpolation::Smooth {
                    let n = s.varyings.internal();
                    let inv_w: f64 = (0..3).map(|k| l[k] * n[k].inv_w).sum();
                    let v = s.varyings.vertices();
                    for (c, value) in s.value.iter().enumerate() {
                        let corrected: f64 =
                            (0..3).map(|k| l[k] * n[k].inv_w / inv_w * v[k][c]).sum();
                        assert!((corrected - f64::from(*value)).abs() < 1e-6);
                    }
                }
            }
        }
    }
    assert!(covered > 300, "only {covered} covered pixels inspected");
}

/// `pipeline --inspect X,Y` prints both panels' values (`--json`: one
/// line); a pixel outside the panel, and another binary, are one line and
/// exit 2.
#[test]
fn the_binary_inspects_a_pixel() {
    let run = |bin: &str, args: &[&str]| {
        std::process::Command::new(bin)
            .args(args)
            .output()
            .expect("runs")
    };
    let bin = env!("CARGO_BIN_EXE_pipeline");
    let text = run(bin, &["--inspect", "256,256"]);
    assert!(text.status.success());
    let out = String::from_utf8_lossy(&text.stdout);
    for needed in [
        "noperspective",
        "smooth",
        "window weights",
        "1/w",
        "(u/w, v/w) / (1/w)",
        "texel",
    ] {
        assert!(out.contains(needed), "no {needed:?} in\n{out}");
    }
    let json = run(bin, &["--inspect", "256,256", "--json"]);
    let out = String::from_utf8_lossy(&json.stdout);
    assert!(json.status.success() && out.lines().count() == 1, "{out}");
    assert!(
        out.starts_with("{\"pixel\":[256,256],\"noperspective\":{"),
        "{out}"
    );
    assert_eq!(out.matches('{').count(), out.matches('}').count());
    for bad in [
        &["--inspect", "512,0"][..],
        &["--inspect", "x"],
        &["--json"],
    ] {
        let r = run(bin, bad);
        assert_eq!(r.status.code(), Some(2), "{bad:?}");
        assert_eq!(
            String::from_utf8_lossy(&r.stderr).lines().count(),
            1,
            "{bad:?}"
        );
    }
}
