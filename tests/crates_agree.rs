//! Three crates, three roads to the same picture: `affine` (affine
//! functions solved and evaluated), `barycentric` (the rasterizer and 3D
//! barycentric coordinates) and `rational` (`v/w` and `1/w`, as OpenGL).
//! Their panels must agree, pixel for pixel, over a sweep of flags.

use canvas::{UvBuffer, uv_rgb16};
use scenes::Interpolation;
use scenes::comparison::Render;

#[path = "reference/sweep.rs"]
mod sweep;

const CRATES: [(&str, Render); 3] = [
    ("affine", affine::demo::render),
    ("barycentric", barycentric::demo::render),
    ("rational", rational::demo::render),
];

/// The largest difference in units of 1/65535 of the 16-bit uv encoding,
/// and the number of pixels covered by one buffer and not the other.
fn compare(a: &UvBuffer, b: &UvBuffer) -> (i32, usize) {
    let (mut units, mut coverage) = (0, 0);
    for (x, y) in a.pixels().iter().zip(b.pixels()) {
        match (x, y) {
            (Some(x), Some(y)) => {
                let (x, y) = (uv_rgb16(*x), uv_rgb16(*y));
                units = units.max(
                    (x[0] as i32 - y[0] as i32)
                        .abs()
                        .max((x[1] as i32 - y[1] as i32).abs()),
                );
            }
            (None, None) => {}
            _ => coverage += 1,
        }
    }
    (units, coverage)
}

#[test]
fn the_three_crates_draw_the_same_panels() {
    let sweep = sweep::quads();
    for q in sweep {
        let scene = q.scene();
        for mode in [Interpolation::NoPerspective, Interpolation::Smooth] {
            let panels: Vec<_> = CRATES
                .iter()
                .map(|(name, render)| (name, render(&scene, mode).unwrap()))
                .collect();
            for (name, panel) in &panels[1..] {
                let (units, coverage) = compare(&panels[0].1, panel);
                // Coverage: affine decides in f64 on the exact vertices,
                // barycentric and rational in integers on vertices snapped to
                // 2^-16 px; they can differ only on a centre within 2^-16 px of
                // an edge, which this sweep never meets.
                assert_eq!(
                    coverage, 0,
                    "{q:?} {mode:?}: affine and {name} cover different pixels"
                );
                assert!(
                    units <= 1,
                    "{q:?} {mode:?}: affine and {name} differ by {units}/65535 (bound 1)"
                );
            }
        }
    }
}
