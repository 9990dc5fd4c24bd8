//! The pipeline fed arbitrary triangles: NaN, infinities, 1e30, `w = 0`,
//! `w < 0`, zero area. It must not panic, must not write outside the
//! frame buffer (`Raster::set` would panic), and every depth it writes
//! must lie in `[0, 1]`.
#![no_main]

use clipping::ClipVertex;
use glam::DVec4;
use libfuzzer_sys::fuzz_target;
use pipeline::{FragmentInput, Framebuffer, draw};
use rational::Interpolation;
use scenes::Viewport;

/// One coordinate from two bytes: a special value, or a number in a range
/// wide enough to reach far outside the view volume.
fn coordinate(selector: u8, value: u8) -> f64 {
    match selector % 12 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e30,
        4 => -1e30,
        5 => 0.0,
        6 => 1e-300,
        _ => (value as f64 - 128.0) / 16.0 * 10f64.powi((selector % 5) as i32 - 2),
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else { return };
    let vertices: Vec<ClipVertex<1>> = rest
        .chunks_exact(9)
        .take(24)
        .map(|c| ClipVertex {
            clip: DVec4::new(
                coordinate(c[0], c[1]),
                coordinate(c[2], c[3]),
                coordinate(c[4], c[5]),
                coordinate(c[6], c[7]),
            ),
            varyings: [c[8] as f64],
        })
        .collect();
    let triangles: Vec<[usize; 3]> = (0..vertices.len() / 3).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
    let viewport = Viewport { width: 1 + (flags as u32 % 40), height: 1 + (flags as u32 / 40 % 30) };
    let interpolation = if flags & 0x80 == 0 { Interpolation::Smooth } else { Interpolation::NoPerspective };
    let mut fb = Framebuffer::new(viewport, 0u8);
    let shader = |f: &FragmentInput<1>| Some(f.value[0].clamp(0.0, 255.0) as u8 | 1);
    draw(&mut fb, interpolation, &vertices, &triangles, |v| *v, shader, None);
    for d in fb.depth.pixels() {
        assert!((0.0..=1.0).contains(d), "depth {d} outside [0, 1]");
    }
});
