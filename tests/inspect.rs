//! Every inspector reports its panel's own values (issue 18): for 80 pixels
//! all over every scene of every comparison binary, in both panels, the
//! inspected colour is the raw panel's pixel, a pixel nothing covers is
//! the background, the window weights sum to 1; with `--shade uv` the
//! inspected `(u, v)` gives the uv panel's pixel, and under the checker
//! the inspected texel's parity gives its colour.

use scenes::Comparison;
use scenes::inspection::{Inspection, Value};

/// Each binary, a scene's flags at a time, with the extra flags that
/// change what its inspector shows.
fn cases() -> Vec<(&'static dyn Comparison, Vec<&'static str>)> {
    let all: [(&'static dyn Comparison, &[&[&str]]); 8] = [
        (&affine::demo::COMPARISON, &[&[], &["--shade", "uv"]]),
        (&barycentric::demo::COMPARISON, &[&[], &["--shade", "uv"]]),
        (&rational::demo::COMPARISON, &[&[], &["--shade", "uv"]]),
        (
            &clipping::demo::COMPARISON,
            &[&[], &["--shade", "uv"], &["--pitch", "35"]],
        ),
        (
            &pipeline::demo::COMPARISON,
            &[
                &[],
                &["--scene", "floor"],
                &["--scene", "floor", "--shade", "uv"],
            ],
        ),
        (&normals::demo::COMPARISON, &[&[], &["--shade", "normal"]]),
        (&cubemap::demo::COMPARISON, &[&[], &["--pitch", "60"]]),
        (
            &reflection::demo::COMPARISON,
            &[&[], &["--material", "glass"]],
        ),
    ];
    all.into_iter()
        .flat_map(|(c, flags)| flags.iter().map(move |f| (c, f.to_vec())))
        .collect()
}

fn numbers(v: Option<&Value>) -> Option<Vec<f64>> {
    match v? {
        Value::Numbers(x) => Some(x.clone()),
        _ => None,
    }
}

fn address(v: Option<&Value>) -> Option<Vec<u64>> {
    match v? {
        Value::Address(x) => Some(x.clone()),
        _ => None,
    }
}

#[test]
fn every_inspector_reports_what_its_panel_shows() {
    let (width, height) = (89u32, 67u32);
    for (comparison, flags) in cases() {
        let offer = comparison.offer();
        assert!(offer.inspects, "{} has no inspector", offer.binary);
        let args = flags
            .iter()
            .copied()
            .chain(["--width", "89", "--height", "67"]);
        let request = command::parse(&offer, args).unwrap();
        let name = format!("{} {}", offer.binary, flags.join(" "));
        let panels = [
            ("noperspective", scenes::Interpolation::NoPerspective),
            ("smooth", scenes::Interpolation::Smooth),
        ]
        .map(|(key, mode)| (key, comparison.panel(&request.view, mode).unwrap()));
        let mut covered = 0;
        for k in 0..80u32 {
            let at = ((k * 7919 + 3) % width, (k * 104_729 / 7 + k) % height);
            let inspection: Inspection = comparison.inspect(&request.view, at).unwrap().unwrap();
            assert_eq!(inspection.at, at);
            for (key, panel) in &panels {
                let drawn = panel.channels(at.0, at.1).unwrap();
                let section = inspection
                    .section(key)
                    .unwrap_or_else(|| panic!("{name}: {key}"));
                let Some(_) = &section.lines else {
                    let background = canvas::BACKGROUND.map(u16::from);
                    assert!(
                        drawn == background || drawn == canvas::UV_BACKGROUND,
                        "{name} {key} {at:?}: not covered, yet drawn {drawn:?}"
                    );
                    continue;
                };
                covered += 1;
                let colour = address(inspection.value(key, "colour"))
                    .unwrap_or_else(|| panic!("{name} {key}: no colour line"));
                let colour: Vec<u16> = colour.iter().map(|&c| c as u16).collect();
                assert_eq!(
                    colour,
                    drawn.to_vec(),
                    "{name} {key} {at:?}\n{}",
                    inspection.text()
                );
                if let Some(l) = numbers(inspection.value(key, "weights")) {
                    assert!((l.iter().sum::<f64>() - 1.0).abs() < 1e-9, "{name}: {l:?}");
                }
                let checker = flags.is_empty()
                    && offer.binary != "cubemap"
                    && offer.binary != "reflection"
                    && offer.binary != "normals";
                if checker {
                    let t = address(inspection.value(key, "texel")).unwrap();
                    let light = (t[0] + t[1]).is_multiple_of(2);
                    let expected = if light { canvas::LIGHT } else { canvas::DARK };
                    assert_eq!(drawn, expected.map(u16::from), "{name} {key} {at:?}");
                }
            }
        }
        assert!(
            covered > 20,
            "{name}: only {covered} covered pixels inspected"
        );
    }
}

/// A quad the binary refuses to draw (it reaches behind the near plane,
/// and this binary does not clip) is refused by its inspector too: never
/// a panel of "no triangle covers this pixel" for a picture not drawn.
#[test]
fn an_inspector_refuses_what_its_binary_refuses() {
    let refusing: [&dyn Comparison; 3] = [
        &affine::demo::COMPARISON,
        &barycentric::demo::COMPARISON,
        &rational::demo::COMPARISON,
    ];
    for comparison in refusing {
        let offer = comparison.offer();
        let args = [
            "--distance",
            "0.5",
            "--tilt",
            "85",
            "--width",
            "64",
            "--height",
            "48",
        ];
        let request = command::parse(&offer, args).unwrap();
        assert!(
            command::draw(comparison, &request).is_err(),
            "{}",
            offer.binary
        );
        let inspected = comparison.inspect(&request.view, (10, 10)).unwrap();
        assert!(
            inspected.is_err(),
            "{}: inspected what it refuses to draw",
            offer.binary
        );
    }
}
