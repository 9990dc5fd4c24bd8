//! The affine panel held against a renderer nobody here wrote: tiny-skia
//! filling the same window-space triangles with a pattern of the
//! checkerboard under the affine map that takes each triangle's texture
//! coordinates to its window positions. That is exactly "texture
//! coordinates affine in window coordinates", done by a 2D library.

use canvas::{BACKGROUND, shade_checker};
use scenes::Interpolation;

#[path = "reference/sweep.rs"]
mod sweep;

#[path = "reference/tiny_skia_fill.rs"]
mod tiny_skia_fill;
use tiny_skia_fill::tiny_skia_panel;

#[test]
fn the_affine_panel_is_tiny_skias_affine_pattern_fill() {
    let sweep = sweep::quads();
    for q in sweep {
        let ours = shade_checker(
            &rational::demo::render(&q.scene(), Interpolation::NoPerspective).unwrap(),
            q.checks,
        );
        let theirs = tiny_skia_panel(&q);
        let (mut both, mut colour_mismatch, mut coverage_mismatch, mut edge_pixels) = (0, 0, 0, 0);
        for j in 0..q.height {
            for i in 0..q.width {
                let p = theirs.pixel(i, q.height - 1 - j).unwrap().demultiply();
                let t = [p.red(), p.green(), p.blue()];
                let o = ours.get(i, j);
                match (o != BACKGROUND, t != BACKGROUND) {
                    (true, true) => {
                        both += 1;
                        if o != t {
                            colour_mismatch += 1;
                        }
                    }
                    (false, false) => {}
                    _ => coverage_mismatch += 1,
                }
                if o != BACKGROUND {
                    // Covered pixels with an uncovered 4-neighbour: the outline.
                    let out = |di: i64, dj: i64| {
                        let (a, b) = (i as i64 + di, j as i64 + dj);
                        a < 0
                            || b < 0
                            || a >= q.width as i64
                            || b >= q.height as i64
                            || ours.get(a as u32, b as u32) == BACKGROUND
                    };
                    if out(1, 0) || out(-1, 0) || out(0, 1) || out(0, -1) {
                        edge_pixels += 1;
                    }
                }
            }
        }
        eprintln!(
            "{q:?}: {both} pixels both cover, {colour_mismatch} colours differ, {coverage_mismatch} coverage differences, {edge_pixels} outline pixels"
        );
        assert!(both > 500, "{q:?}: only {both} pixels in common");
        assert_eq!(
            colour_mismatch, 0,
            "{q:?}: {colour_mismatch} of {both} common pixels differ in colour"
        );
        // tiny-skia snaps vertices to 1/64 px and walks edges in fixed point,
        // so its outline may differ from ours by a pixel here and there:
        // at most 2% of the outline (0.9% is the most this sweep shows).
        assert!(
            coverage_mismatch * 50 <= edge_pixels,
            "{q:?}: {coverage_mismatch} coverage differences against {edge_pixels} outline pixels"
        );
    }
}
