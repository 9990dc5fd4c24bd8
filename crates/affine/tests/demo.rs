//! The comparison binary's pictures: what they show, not their hashes.

use affine::demo::{Mode, render};
use scenes::Quad;

fn quad(width: u32, height: u32, tilt_deg: f32, fov_deg: f32) -> Quad {
    Quad {
        width,
        height,
        tilt_deg,
        fov_deg,
        ..Quad::default()
    }
}

/// `SCENES.md`: at tilt 0 every vertex has the same `w`, and the two panels
/// are the same picture, bit for bit.
#[test]
fn at_tilt_zero_the_panels_are_identical() {
    for (w, h, fov) in [(512, 512, 60.0), (333, 217, 45.0), (64, 200, 100.0)] {
        let scene = quad(w, h, 0.0, fov).scene();
        let wrong = render(&scene, Mode::Affine).unwrap();
        let right = render(&scene, Mode::Correct).unwrap();
        let differ = wrong
            .pixels()
            .iter()
            .zip(right.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(differ, 0, "{w}x{h} fov {fov}: {differ} pixels differ");
    }
}

/// The two modes cover the same pixels (coverage is by window-space edge
/// functions in both), and for a tilted quad the affine one is wrong by a
/// lot: a test would catch the modes swapped or made equal.
#[test]
fn a_tilted_quad_shows_the_affine_error() {
    let scene = quad(333, 217, 60.0, 60.0).scene();
    let wrong = render(&scene, Mode::Affine).unwrap();
    let right = render(&scene, Mode::Correct).unwrap();
    let mut max_error = 0f32;
    for (a, b) in wrong.pixels().iter().zip(right.pixels()) {
        assert_eq!(a.is_some(), b.is_some(), "coverage differs");
        if let (Some(a), Some(b)) = (a, b) {
            max_error = max_error.max((*a - *b).abs().max_element());
        }
    }
    assert!(
        max_error > 0.05,
        "max uv error {max_error} is too small for a 60 degree tilt"
    );
    let covered = right.pixels().iter().filter(|p| p.is_some()).count();
    assert!(covered > 5000, "only {covered} pixels covered");
}

/// Both triangles together cover the quad's projection with no hole along
/// the shared diagonal: at tilt 0 on a square panel the diagonal passes
/// exactly through pixel centres, where only the top-left rule decides.
#[test]
fn the_diagonal_leaves_no_hole() {
    let scene = quad(512, 512, 0.0, 60.0).scene();
    let uv = render(&scene, Mode::Correct).unwrap();
    let (lo, hi) = (110u32, 402u32); // well inside the quad's image
    for k in lo..hi {
        assert!(uv.get(k, k).is_some(), "hole on the diagonal at ({k}, {k})");
    }
}

#[test]
fn a_quad_through_the_near_plane_is_refused() {
    let scene = Quad {
        distance: 0.5,
        ..Quad::default()
    }
    .scene();
    let err = render(&scene, Mode::Correct).unwrap_err();
    assert!(err.to_string().contains("clipping"), "{err}");
}
