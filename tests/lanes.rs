//! The fast path against the reference: `pipeline::draw` without an
//! observer runs four pixels a step (`pipeline`'s lanes), with one a pixel
//! at a time (`pipeline::draw_scalar`, the lecture's loop), and
//! `pipeline::draw_lanes` runs the fragment shader in the lanes too. They must
//! write the same bits, call the fragment shader for the same pixels in
//! the same order, and do so in every scene, on random triangles, in
//! bands and on any number of threads.

use barycentric::Lane;
use barycentric::Scissor;
use clipping::ClipVertex;
use cubemap::CubeMap;
use glam::{DVec4, Vec2};
use pipeline::live::{Pass, banded, pixelwise};
use pipeline::{
    FragmentInput, Framebuffer, LaneShader, Seen, draw, draw_lanes, draw_scalar,
    draw_with_derivatives,
};
use proptest::prelude::*;
use scenes::{Convention, Floor, Interpolation, Material, Quad, Skybox, Viewport};

const MODES: [Interpolation; 2] = [Interpolation::NoPerspective, Interpolation::Smooth];

/// What a fragment shader saw: the pixel, the bits of its window weights
/// and depth, of its varyings and of their derivatives.
type Call = ((u32, u32), [u64; 4], [u32; 3], [u32; 3], [u32; 3]);

/// Random triangles in clip space (some behind the eye), drawn four
/// ways into a frame buffer with a random scissor: [`draw`] (the lanes),
/// [`draw_with_derivatives`] (the derivatives in the lanes too),
/// [`draw_scalar`], and [`draw_lanes`] (the shader in the lanes too:
/// [`Discarding`], which sees no calls); the shader discards some
/// fragments and reads the derivatives.
fn both_ways(
    viewport: Viewport,
    scissor: Scissor,
    clip: &[([f64; 4], [f64; 3])],
    mode: Interpolation,
) -> [(Framebuffer<[f32; 3]>, Vec<Call>); 4] {
    let triangles: Vec<[usize; 3]> = (0..clip.len() / 3)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    let vertex = |v: &([f64; 4], [f64; 3])| ClipVertex {
        clip: DVec4::from_array(v.0),
        varyings: v.1,
    };
    let run = |way: usize| {
        let mut fb = Framebuffer::new(viewport, [0.0; 3]);
        fb.scissor = scissor;
        let mut calls = Vec::new();
        let shader = |f: &FragmentInput<3>| {
            let bits = |v: [f32; 3]| v.map(f32::to_bits);
            let (w, z) = (f.fragment.weights, f.fragment.z_w);
            let window = [w[0], w[1], w[2], z].map(f64::to_bits);
            let at = (f.fragment.i, f.fragment.j);
            calls.push((at, window, bits(f.value), bits(f.dfdx()), bits(f.dfdy())));
            (f.value[2] < 0.8).then_some(f.value)
        };
        match way {
            0 => draw(&mut fb, mode, clip, &triangles, vertex, shader, None),
            1 => draw_with_derivatives(&mut fb, mode, clip, &triangles, vertex, shader),
            3 => draw_lanes(&mut fb, mode, clip, &triangles, vertex, &Discarding),
            _ => draw_scalar(&mut fb, mode, clip, &triangles, vertex, shader),
        }
        (fb, calls)
    };
    [run(0), run(1), run(2), run(3)]
}

/// The shader of [`both_ways`] as a [`LaneShader`]: its varyings, where
/// the third is below 0.8 (the comparison made in the lanes).
struct Discarding;

impl LaneShader<3> for Discarding {
    type Output = [f32; 3];

    fn one(&self, v: [f32; 3]) -> Option<[f32; 3]> {
        (v[2] < 0.8).then_some(v)
    }

    #[inline(always)]
    fn lanes<S: fearless_simd::Simd>(&self, v: &[Lane<S>; 3]) -> [Option<[f32; 3]>; 4] {
        use fearless_simd::prelude::*;
        let kept = v[2].simd_lt(Lane::splat(v[2].simd, 0.8)).to_bitmask();
        let [x, y, z] = [*v[0], *v[1], *v[2]];
        let at = |n: usize| (kept & (1 << n) != 0).then_some([x[n], y[n], z[n]].map(|c| c as f32));
        [at(0), at(1), at(2), at(3)]
    }
}

fn vertex() -> impl Strategy<Value = ([f64; 4], [f64; 3])> {
    (
        [-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64, -0.5..3.0f64],
        [0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64],
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn lanes_write_the_scalar_pixels_on_random_triangles(
        (width, height) in (1u32..70, 1u32..50),
        (x, y, w, h) in (0u32..70, 0u32..50, 0u32..80, 0u32..60),
        clip in prop::collection::vec(vertex(), 3..=18),
        smooth in any::<bool>(),
        baseline in any::<bool>(),
    ) {
        let viewport = Viewport { width, height };
        let scissor = Scissor { x, y, width: w, height: h };
        let mode = MODES[smooth as usize];
        let both = |baseline: bool| match baseline {
            true => pipeline::lanes::baseline(|| both_ways(viewport, scissor, &clip, mode)),
            false => both_ways(viewport, scissor, &clip, mode),
        };
        let [lanes, derived, (scalar, scalar_calls), (in_lanes, _)] = both(baseline);
        let no_calls = (in_lanes, scalar_calls.clone());
        for (fb, calls) in [lanes, derived, no_calls] {
            prop_assert_eq!(&calls, &scalar_calls);
            prop_assert_eq!(fb.depth.pixels().iter().map(|d| d.to_bits()).collect::<Vec<_>>(),
                scalar.depth.pixels().iter().map(|d| d.to_bits()).collect::<Vec<_>>());
            let colour_bits = |fb: &Framebuffer<[f32; 3]>| fb.color.pixels().iter().map(|c| c.map(f32::to_bits)).collect::<Vec<_>>();
            prop_assert_eq!(colour_bits(&fb), colour_bits(&scalar));
        }
    }
}

/// A triangle that covers a whole small window, drawn both ways: the
/// test above is not empty where it matters.
#[test]
fn a_covering_triangle_calls_the_shader_at_every_pixel_both_ways() {
    let viewport = Viewport {
        width: 13,
        height: 9,
    };
    let clip = [
        ([-1.0, -1.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
        ([3.0, -1.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([-2.0, 6.0, 1.0, 2.0], [0.0, 1.0, 0.5]),
    ];
    for mode in MODES {
        let [(_, lanes), (_, derived), (_, scalar), _] =
            both_ways(viewport, Scissor::all(viewport), &clip, mode);
        assert_eq!(lanes.len(), 13 * 9);
        assert_eq!(lanes, scalar);
        assert_eq!(derived, scalar);
    }
}

/// `draw` of a scene with no observer (the lanes) and with one that
/// does nothing (a pixel at a time): the same frame buffer, bit for bit.
fn same_both_ways<P: Copy + PartialEq + std::fmt::Debug, const N: usize>(
    viewport: Viewport,
    clear: P,
    draw: impl Fn(&mut Framebuffer<P>, Option<&mut dyn FnMut(&Seen<N>)>),
) {
    let mut lanes = Framebuffer::new(viewport, clear);
    draw(&mut lanes, None);
    let mut scalar = Framebuffer::new(viewport, clear);
    draw(&mut scalar, Some(&mut |_: &Seen<N>| {}));
    assert!(
        lanes.color.pixels().iter().any(|p| *p != clear),
        "nothing drawn"
    );
    assert_eq!(lanes.color, scalar.color);
    let bits = |fb: &Framebuffer<P>| {
        fb.depth
            .pixels()
            .iter()
            .map(|d| d.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&lanes), bits(&scalar));
}

/// Odd sizes, so that spans end inside a step of four.
const SIZES: [(u32, u32); 2] = [(203, 157), (512, 512)];

#[test]
fn every_scene_is_the_same_in_lanes_as_a_pixel_at_a_time() {
    every_scene();
}

/// The same in the lanes' build for the baseline processor (where the
/// test above ran the AVX2 build).
#[test]
fn every_scene_is_the_same_in_the_baseline_lanes() {
    pipeline::lanes::baseline(every_scene);
}

fn every_scene() {
    let map = CubeMap::procedural(64);
    for (width, height) in SIZES {
        let viewport = Viewport { width, height };
        for mode in MODES {
            for tilt_deg in [0.0, 60.0, 85.0] {
                let quad = Quad {
                    width,
                    height,
                    tilt_deg,
                    ..Quad::default()
                };
                let scene = quad.scene();
                same_both_ways(viewport, None, |fb, seen| match seen {
                    None => pipeline::demo::draw_uv(fb, &scene, mode),
                    Some(seen) => pipeline::demo::draw_uv_observed(fb, &scene, mode, seen),
                });
                let bumps = normals::demo::map_for(&quad, None).expect("procedural");
                same_both_ways(viewport, None, |fb, seen| {
                    let decoding = normals::demo::Decoding::Right;
                    normals::demo::draw_normals(
                        fb,
                        &quad,
                        &bumps,
                        Convention::Gl,
                        decoding,
                        mode,
                        seen,
                    )
                    .expect("in front of the eye");
                });
                for material in [Material::Mirror, Material::Glass] {
                    let mirror = reflection::demo::LiveMirror {
                        quad: &quad,
                        env: &map,
                        material,
                        eta: 1.0 / 1.5,
                    };
                    same_both_ways(viewport, None, |fb, seen| {
                        reflection::demo::draw_with(
                            fb,
                            &mirror,
                            mode,
                            |m, d| Some(m.sample_nearest(d)),
                            seen,
                        )
                        .expect("in front of the eye");
                    });
                    // The heat map's pass in lanes, both modes at once,
                    // against the scalar shader in each mode.
                    let mut both = [0, 1].map(|_| Framebuffer::new(viewport, None));
                    let [a, c] = &mut both;
                    reflection::demo::draw_both_looked([a, c], &mirror).expect("in front");
                    for (fb, mode) in both.iter().zip(MODES) {
                        let mut scalar = Framebuffer::new(viewport, None);
                        let looked = cubemap::demo::direction;
                        let seen: &mut dyn FnMut(&Seen<3>) = &mut |_| {};
                        reflection::demo::draw_with(&mut scalar, &mirror, mode, looked, Some(seen))
                            .expect("in front");
                        assert!(fb.color == scalar.color, "{mode:?} {material:?}");
                        assert!(fb.color.pixels().iter().any(Option::is_some));
                    }
                    // The viewer's pass, its shader in lanes
                    // (`reflection::lanes`), against the scalar shader,
                    // with either filter.
                    for bilinear in [false, true] {
                        let sample = match bilinear {
                            true => CubeMap::sample_bilinear,
                            false => CubeMap::sample_nearest,
                        };
                        same_both_ways(viewport, [1, 2, 3], |fb, seen| {
                            match seen {
                                None => reflection::demo::draw_bounced(fb, &mirror, mode, bilinear),
                                Some(seen) => reflection::demo::draw_with(
                                    fb,
                                    &mirror,
                                    mode,
                                    sample,
                                    Some(seen),
                                ),
                            }
                            .expect("in front of the eye")
                        });
                    }
                }
            }
            for pitch_deg in [5.0, 20.0, 60.0] {
                let scene = Floor {
                    width,
                    height,
                    pitch_deg,
                    ..Floor::default()
                }
                .scene();
                same_both_ways(viewport, None, |fb, seen| match seen {
                    None => pipeline::demo::draw_uv(fb, &scene, mode),
                    Some(seen) => pipeline::demo::draw_uv_observed(fb, &scene, mode, seen),
                });
            }
            for (yaw_deg, pitch_deg) in [(0.0, 0.0), (37.0, -20.0), (130.0, 70.0)] {
                let sky = Skybox {
                    width,
                    height,
                    yaw_deg,
                    pitch_deg,
                    ..Skybox::default()
                };
                same_both_ways(viewport, None, |fb, seen| {
                    cubemap::demo::draw_with(
                        fb,
                        &sky,
                        &map,
                        mode,
                        cubemap::demo::kept_varying,
                        seen,
                    );
                });
                // The heat map's pass, its shader in lanes, both modes at
                // once, against the scalar shader in this mode.
                let mut both = [0, 1].map(|_| Framebuffer::new(viewport, None));
                let [a, c] = &mut both;
                cubemap::demo::draw_both_directions([a, c], &sky);
                let mut scalar = Framebuffer::new(viewport, None);
                let seen: &mut dyn FnMut(&Seen<3>) = &mut |_| {};
                let direction = cubemap::demo::direction;
                cubemap::demo::draw_with(&mut scalar, &sky, &map, mode, direction, Some(seen));
                let drawn = &both[MODES.iter().position(|&m| m == mode).expect("a mode")];
                assert!(drawn.color == scalar.color, "{mode:?}");
            }
        }
    }
}

/// The floor in bands on 1, 2 and 7 threads, each band in lanes (as the
/// viewer draws it), against the whole frame a pixel at a time.
#[test]
fn bands_in_lanes_on_any_threads_are_the_whole_scalar_frame() {
    let (width, height) = (301, 203);
    let viewport = Viewport { width, height };
    let scene = Floor {
        width,
        height,
        ..Floor::default()
    }
    .scene();
    let mode = Interpolation::Smooth;
    let mut whole = Framebuffer::new(viewport, None);
    pipeline::demo::draw_uv_observed(&mut whole, &scene, mode, &mut |_| {});
    let passes = Pass::split(viewport);
    let mut split = Framebuffer::new(viewport, None);
    for pass in passes {
        split.scissor = pass.scissor;
        pipeline::demo::draw_uv_observed(&mut split, &scene, pass.interpolation, &mut |_| {});
    }
    for threads in [1, 2, 7] {
        canvas::parallel::with_threads(threads, || {
            for (passes, reference) in [
                (&[Pass::whole(viewport, mode)][..], &whole),
                (&passes[..], &split),
            ] {
                let draw = |fb: &mut Framebuffer<Option<Vec2>>, mode| {
                    pipeline::demo::draw_uv(fb, &scene, mode);
                    Ok::<_, ()>(())
                };
                let banded = banded(viewport, None, passes, draw, pixelwise(|p| p)).expect("drawn");
                assert_eq!(banded, reference.color, "{threads} threads");
            }
        });
    }
    assert!(whole.color.pixels().iter().any(Option::is_some));
}
