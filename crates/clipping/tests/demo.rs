//! The floor runs behind the eye: only clipping draws it right.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use clipping::demo::{divided_before_clipping, render};
use scenes::Floor;
use scenes::Interpolation;

/// At any pitch from -10° to 80° and any field of view from 20° to 150°,
/// the clipped floor covers every pixel below the horizon and the affine
/// and correct panels cover the same pixels; dividing before clipping
/// loses most of it.
#[test]
fn the_floor_reaches_the_horizon_at_any_pitch_and_fov() {
    for (pitch_deg, fov_deg) in [
        (-10.0, 60.0),
        (0.0, 20.0),
        (20.0, 60.0),
        (45.0, 150.0),
        (80.0, 90.0),
        (60.0, 120.0),
    ] {
        let floor = Floor {
            width: 160,
            height: 120,
            pitch_deg,
            fov_deg,
            ..Floor::default()
        };
        let scene = floor.scene();
        let correct = render(&scene, Interpolation::Smooth).unwrap();
        let affine = render(&scene, Interpolation::NoPerspective).unwrap();
        let covered = |b: &canvas::UvBuffer| b.pixels().iter().filter(|p| p.is_some()).count();
        assert_eq!(
            covered(&correct),
            covered(&affine),
            "pitch {pitch_deg}, fov {fov_deg}"
        );
        // The bottom row always looks at the floor, at any pitch down to -10°
        // with these fields of view.
        for i in 0..floor.width {
            assert!(
                correct.get(i, 0).is_some(),
                "pitch {pitch_deg}, fov {fov_deg}: hole at ({i}, 0)"
            );
        }
        if pitch_deg < 50.0 {
            let naive = covered(&divided_before_clipping(&scene));
            assert!(
                naive < covered(&correct) / 2,
                "pitch {pitch_deg}: dividing first should lose the floor"
            );
        }
    }
}

/// The left panel's thin strip, as the figure's caption explains it: the
/// default floor's near corners (`w_c = -46.6`) divide to the mirrored
/// side at `y_w = 428`, next to the far corners at `y_w = 407`, so
/// everything divided first lies within those rows.
#[test]
fn divided_first_the_floor_is_a_strip_of_rows() {
    let scene = Floor::default().scene();
    let naive = divided_before_clipping(&scene);
    let rows: Vec<u32> = (0..naive.height())
        .filter(|&j| (0..naive.width()).any(|i| naive.get(i, j).is_some()))
        .collect();
    let (first, last) = (rows[0], rows[rows.len() - 1]);
    assert!(
        (405..=409).contains(&first) && (426..=430).contains(&last),
        "rows {first}..={last}"
    );
}
