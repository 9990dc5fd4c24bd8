//! `cargo bench`: filling the `quad` scene at 1024x1024 with the
//! checkerboard, three ways, in one run:
//!
//! - `rational_smooth`: the rasterizer with `smooth` interpolation (correct);
//! - `rational_noperspective`: the same with `noperspective` (affine);
//! - `pipeline_quad_smooth`, `pipeline_quad_noperspective`: the quad
//!   through the whole pipeline as every program draws it (`pipeline::draw`:
//!   four pixels a step, the AVX2 build where the processor has it), and
//!   `pipeline_quad_scalar_smooth`, its reference a pixel at a time
//!   (`pipeline::draw_scalar`), the same bytes;
//! - `tiny_skia_pattern`: tiny-skia's affine pattern fill of the same
//!   triangles, the outside reference;
//!
//! and the `floor` scene at 1024x1024 through the whole pipeline (vertex
//! shader, clipping, divide, rasterizer, interpolation, fragment shader,
//! depth test): `pipeline_floor_smooth`, `pipeline_floor_noperspective`.
//!
//! Every scene of SCENES.md at 1024x1024 in both modes, through the
//! crates' own render functions (the pipeline underneath):
//! `scene_<scene>_<mode>`; and one frame of each scene at 1024x768 in the
//! correct mode, `frame_1024x768_<scene>` (an interactive window needs
//! 16 ms).
//!
//! Throughput is in covered pixels per second.

#[allow(dead_code)] // the bench uses the fills, not the finished panel
#[path = "../tests/reference/tiny_skia_fill.rs"]
mod tiny_skia_fill;

use canvas::{BACKGROUND, Raster, checker};
use clipping::ClipVertex;
use divan::counter::ItemsCount;
use divan::{Bencher, black_box};
use glam::Vec2;
use pipeline::{FragmentInput, Framebuffer, draw, draw_scalar};
use scenes::Interpolation;
use scenes::{Floor, Quad};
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
    let uv = rational::demo::render(&q.scene(), Interpolation::Smooth).unwrap();
    uv.pixels().iter().filter(|p| p.is_some()).count()
}

fn fill(bencher: Bencher, mode: Interpolation) {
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
    fill(bencher, Interpolation::Smooth);
}

#[divan::bench]
fn rational_noperspective(bencher: Bencher) {
    fill(bencher, Interpolation::NoPerspective);
}

/// The quad through [`draw`] (`scalar`: [`draw_scalar`]), the fragment
/// shader reading the checkerboard.
fn pipeline_quad(bencher: Bencher, mode: Interpolation, scalar: bool) {
    let q = quad();
    let scene = q.scene();
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<_> = scene.positions.iter().zip(&scene.tex_coords).collect();
    let vertex_shader = |(p, t): &(&glam::Vec3, &Vec2)| ClipVertex {
        clip: pm * p.as_dvec3().extend(1.0),
        varyings: t.as_dvec2().to_array(),
    };
    let fragment_shader =
        |uv: &FragmentInput<2>| Some(checker(Vec2::from_array(uv.value), q.checks));
    // A cleared frame buffer for each sample, made outside the timing: the
    // other fills draw into one they do not clear either.
    bencher
        .counter(ItemsCount::new(covered(&q)))
        .with_inputs(|| Framebuffer::new(scene.viewport, BACKGROUND))
        .bench_local_refs(|fb| {
            let (vertices, triangles) = (black_box(&vertices), &scene.triangles);
            let shaders = (vertex_shader, fragment_shader);
            if scalar {
                draw_scalar(fb, mode, vertices, triangles, shaders.0, shaders.1);
            } else {
                draw(fb, mode, vertices, triangles, shaders.0, shaders.1, None);
            }
        });
}

/// The quad as every program draws it: [`draw`], four pixels a step.
#[divan::bench]
fn pipeline_quad_smooth(bencher: Bencher) {
    pipeline_quad(bencher, Interpolation::Smooth, false);
}

/// [`pipeline_quad_smooth`] with `noperspective`.
#[divan::bench]
fn pipeline_quad_noperspective(bencher: Bencher) {
    pipeline_quad(bencher, Interpolation::NoPerspective, false);
}

/// [`pipeline_quad_smooth`] a pixel at a time ([`draw_scalar`]): the reference.
#[divan::bench]
fn pipeline_quad_scalar_smooth(bencher: Bencher) {
    pipeline_quad(bencher, Interpolation::Smooth, true);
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

fn floor(bencher: Bencher, mode: Interpolation) {
    let f = Floor {
        width: SIZE,
        height: SIZE,
        ..Floor::default()
    };
    let scene = f.scene();
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<_> = scene.positions.iter().zip(&scene.tex_coords).collect();
    let covered = clipping::demo::render(&scene, Interpolation::Smooth)
        .unwrap()
        .pixels()
        .iter()
        .filter(|p| p.is_some())
        .count();
    let interpolation = mode;
    let mut fb = Framebuffer::new(scene.viewport, BACKGROUND);
    bencher.counter(ItemsCount::new(covered)).bench_local(|| {
        fb.clear(BACKGROUND);
        draw(
            &mut fb,
            interpolation,
            black_box(&vertices),
            &scene.triangles,
            |(p, t)| ClipVertex {
                clip: pm * p.as_dvec3().extend(1.0),
                varyings: t.as_dvec2().to_array(),
            },
            |uv: &FragmentInput<2>| Some(checker(Vec2::from_array(uv.value), f.checks)),
            None,
        );
    });
}

#[divan::bench]
fn pipeline_floor_smooth(bencher: Bencher) {
    floor(bencher, Interpolation::Smooth);
}

#[divan::bench]
fn pipeline_floor_noperspective(bencher: Bencher) {
    floor(bencher, Interpolation::NoPerspective);
}

/// The pixels of `raster` that are not the background.
fn drawn(raster: &canvas::Raster<[u8; 3]>) -> usize {
    raster.pixels().iter().filter(|&&p| p != BACKGROUND).count()
}

fn scene_bench(bencher: Bencher, scene: &str, mode: Interpolation, width: u32, height: u32) {
    let quad = Quad {
        width,
        height,
        ..Quad::default()
    };
    let env = cubemap::CubeMap::procedural(256);
    let map = normals::bevelled_tiles(quad.checks, normals::demo::TILE_TEXELS);
    let sky = scenes::Skybox {
        width,
        height,
        ..scenes::Skybox::default()
    };
    let floor = Floor {
        width,
        height,
        ..Floor::default()
    };
    let draw = || -> usize {
        match scene {
            "quad" => rational::demo::render(&quad.scene(), mode)
                .unwrap()
                .pixels()
                .iter()
                .filter(|p| p.is_some())
                .count(),
            "floor" => pipeline::demo::render(&floor.scene(), mode)
                .unwrap()
                .pixels()
                .iter()
                .filter(|p| p.is_some())
                .count(),
            "skybox" => drawn(&cubemap::demo::render(&sky, &env, mode)),
            "mirror" => drawn(
                &reflection::demo::render(
                    &mirror(&quad, &env, scenes::Material::Mirror, 1.0),
                    mode,
                )
                .unwrap(),
            ),
            "glass" => drawn(
                &reflection::demo::render(
                    &mirror(&quad, &env, scenes::Material::Glass, GLASS),
                    mode,
                )
                .unwrap(),
            ),
            _ => {
                let n = normals::demo::render(
                    &quad,
                    &map,
                    scenes::Convention::Gl,
                    normals::demo::Decoding::Right,
                    mode,
                )
                .unwrap();
                n.pixels().iter().filter(|p| p.is_some()).count()
            }
        }
    };
    let covered = draw();
    bencher
        .counter(ItemsCount::new(covered))
        .bench_local(|| black_box(draw()));
}

const SCENES: [&str; 6] = ["quad", "floor", "skybox", "mirror", "glass", "bumps"];

#[divan::bench(args = SCENES)]
fn scene_smooth_1024x1024(bencher: Bencher, scene: &str) {
    scene_bench(bencher, scene, Interpolation::Smooth, SIZE, SIZE);
}

#[divan::bench(args = SCENES)]
fn scene_noperspective_1024x1024(bencher: Bencher, scene: &str) {
    scene_bench(bencher, scene, Interpolation::NoPerspective, SIZE, SIZE);
}

#[divan::bench(args = SCENES)]
fn frame_1024x768(bencher: Bencher, scene: &str) {
    scene_bench(bencher, scene, Interpolation::Smooth, 1024, 768);
}

fn main() {
    divan::main();
}

/// Glass's ratio of refractive indices, as the `mirror` scene takes it.
const GLASS: f64 = scenes::GLASS_ETA as f64;

/// The `mirror` scene of `quad` in `env`, made of `material`.
fn mirror<'a>(
    quad: &'a Quad,
    env: &'a cubemap::CubeMap,
    material: scenes::Material,
    eta: f64,
) -> reflection::demo::LiveMirror<'a> {
    reflection::demo::LiveMirror {
        quad,
        env,
        material,
        eta,
    }
}
