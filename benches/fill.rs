//! `cargo bench`: filling the `quad` scene at 1024x1024 with the
//! checkerboard, three ways, in one run:
//!
//! - `rational_smooth`: the rasterizer with `smooth` interpolation (correct);
//! - `rational_noperspective`: the same with `noperspective` (affine);
//! - `tiny_skia_pattern`: tiny-skia's affine pattern fill of the same
//!   triangles, the outside reference.
//!
//! Throughput is in covered pixels per second.

#[allow(dead_code)] // the bench uses the fills, not the finished panel
#[path = "../tests/reference/tiny_skia_fill.rs"]
mod tiny_skia_fill;

use canvas::{BACKGROUND, Raster, checker};
use divan::counter::ItemsCount;
use divan::{Bencher, black_box};
use scenes::Quad;
use scenes::comparison::Mode;
use tiny_skia::{FillRule, Pixmap, Transform};

const SIZE: u32 = 1024;

fn quad() -> Quad {
    Quad {
        width: SIZE,
        height: SIZE,
        ..Quad::default()
    }
}

fn covered(q: &Quad) -> usize {
    let uv = rational::demo::render(&q.scene(), Mode::Correct).unwrap();
    uv.pixels().iter().filter(|p| p.is_some()).count()
}

fn fill(bencher: Bencher, mode: Mode) {
    let q = quad();
    let scene = q.scene();
    let mut target = Raster::new(SIZE, SIZE, BACKGROUND);
    bencher
        .counter(ItemsCount::new(covered(&q)))
        .bench_local(|| {
            rational::demo::fill(black_box(&scene), mode, |i, j, uv| {
                target.set(i, j, checker(uv, q.checks))
            })
            .unwrap();
        });
}

#[divan::bench]
fn rational_smooth(bencher: Bencher) {
    fill(bencher, Mode::Correct);
}

#[divan::bench]
fn rational_noperspective(bencher: Bencher) {
    fill(bencher, Mode::Affine);
}

#[divan::bench]
fn tiny_skia_pattern(bencher: Bencher) {
    let q = quad();
    let texture = tiny_skia_fill::checker_texture(q.checks);
    let fills = tiny_skia_fill::quad_fills(&q, &texture);
    let mut target = Pixmap::new(SIZE, SIZE).unwrap();
    bencher
        .counter(ItemsCount::new(covered(&q)))
        .bench_local(|| {
            for (path, paint) in &fills {
                target.fill_path(path, paint, FillRule::Winding, Transform::identity(), None);
            }
        });
}

fn main() {
    divan::main();
}
