//! The assembled pipeline against the hand-assembled steps, and its depth
//! test.

use canvas::Raster;
use clipping::ClipVertex;
use glam::{DVec4, Vec2};
use pipeline::{FragmentInput, Framebuffer, draw};
use rational::Interpolation;
use scenes::{Floor, Quad, Viewport};

/// How many pixels two uv buffers disagree on (bit for bit).
fn differ(a: &canvas::UvBuffer, b: &canvas::UvBuffer) -> usize {
    a.pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(x, y)| x != y)
        .count()
}

/// On screen, nothing is clipped, and the pipeline is `rational`'s
/// hand-assembled renderer step for step: the same picture, bit for bit.
#[test]
fn the_quad_through_the_pipeline_is_rationals_quad_bit_for_bit() {
    for q in [
        Quad::default(),
        Quad {
            width: 333,
            height: 217,
            tilt_deg: -35.0,
            fov_deg: 75.0,
            ..Quad::default()
        },
        Quad {
            width: 300,
            height: 128,
            tilt_deg: 80.0,
            fov_deg: 110.0,
            distance: 2.5,
            checks: 3,
        },
    ] {
        for mode in [Interpolation::NoPerspective, Interpolation::Smooth] {
            let scene = q.scene();
            let n = differ(
                &pipeline::demo::render(&scene, mode).unwrap(),
                &rational::demo::render(&scene, mode).unwrap(),
            );
            assert_eq!(n, 0, "{q:?} {mode:?}: {n} pixels differ");
        }
    }
}

/// A quad that leaves the screen is clipped at its sides: neither panel
/// notices. The correct one because smooth interpolation is exact in clip
/// space (slide 24); the affine one because a new vertex gets its
/// `noperspective` varyings linearly in *window* space, as OpenGL does,
/// so the wrong panel is the unclipped one's to rounding (at most 1/65535
/// of the uv encoding). The pipeline agrees bit for bit with `clipping`'s
/// hand-assembled renderer.
#[test]
fn a_quad_leaving_the_screen_is_clipped_like_the_floor() {
    let q = Quad {
        width: 128,
        height: 300,
        tilt_deg: 80.0,
        fov_deg: 110.0,
        distance: 2.0,
        checks: 3,
    };
    let scene = q.scene();
    let correct = pipeline::demo::render(&scene, Interpolation::Smooth).unwrap();
    assert_eq!(
        differ(
            &correct,
            &rational::demo::render(&scene, Interpolation::Smooth).unwrap()
        ),
        0
    );
    for mode in [Interpolation::NoPerspective, Interpolation::Smooth] {
        let n = differ(
            &pipeline::demo::render(&scene, mode).unwrap(),
            &clipping::demo::render(&scene, mode).unwrap(),
        );
        assert_eq!(n, 0, "{mode:?}: {n} pixels differ from clipping's");
    }
    let piped = pipeline::demo::render(&scene, Interpolation::NoPerspective).unwrap();
    let unclipped = rational::demo::render(&scene, Interpolation::NoPerspective).unwrap();
    let mut covered = 0;
    for (a, b) in piped.pixels().iter().zip(unclipped.pixels()) {
        let (Some(a), Some(b)) = (a, b) else {
            assert_eq!(a, b, "side clipping changed which pixels are covered");
            continue;
        };
        covered += 1;
        let (a, b) = (canvas::uv_rgb16(*a), canvas::uv_rgb16(*b));
        assert!(
            (0..2).all(|k| a[k].abs_diff(b[k]) <= 1),
            "side clipping moved the noperspective uv: {a:?} unclipped {b:?}"
        );
    }
    assert!(covered > 1000);
}

#[test]
fn the_floor_through_the_pipeline_is_clippings_floor_bit_for_bit() {
    for f in [
        Floor::default(),
        Floor {
            width: 333,
            height: 217,
            pitch_deg: -10.0,
            fov_deg: 150.0,
            ..Floor::default()
        },
        Floor {
            width: 300,
            height: 120,
            pitch_deg: 80.0,
            fov_deg: 20.0,
            extent: 300.0,
            checks: 600,
        },
    ] {
        for mode in [Interpolation::NoPerspective, Interpolation::Smooth] {
            let scene = f.scene();
            let n = differ(
                &pipeline::demo::render(&scene, mode).unwrap(),
                &clipping::demo::render(&scene, mode).unwrap(),
            );
            assert_eq!(n, 0, "{f:?} {mode:?}: {n} pixels differ");
        }
    }
}

/// Two overlapping squares at different depths, each a flat colour: the
/// nearer one wins wherever they overlap, whichever is drawn first.
#[test]
fn depth_decides_not_draw_order() {
    let viewport = Viewport {
        width: 64,
        height: 48,
    };
    // Clip coordinates directly (the vertex shader is the identity): a
    // square at z_n = z with its colour index as the varying.
    let square = |x0: f64, y0: f64, z: f64, colour: f64| {
        [
            (x0, y0),
            (x0 + 1.0, y0),
            (x0 + 1.0, y0 + 1.0),
            (x0, y0 + 1.0),
        ]
        .map(|(x, y)| ClipVertex {
            clip: DVec4::new(x, y, z, 1.0),
            varyings: [colour],
        })
    };
    let near = square(-0.8, -0.8, -0.2, 1.0);
    let far = square(-0.3, -0.3, 0.4, 2.0);
    let picture = |first: &[ClipVertex<1>; 4], second: &[ClipVertex<1>; 4]| {
        let mut fb = Framebuffer::new(viewport, 0u8);
        let quads = [[0, 1, 2], [0, 2, 3]];
        for q in [first, second] {
            draw(
                &mut fb,
                Interpolation::Smooth,
                q,
                &quads,
                |v| *v,
                |f: &FragmentInput<1>| Some(f.value[0] as u8),
                None,
            );
        }
        fb
    };
    let (a, b) = (picture(&near, &far), picture(&far, &near));
    assert_eq!(a, b, "the draw order changed the picture");
    let count = |c: u8| a.color.pixels().iter().filter(|&&p| p == c).count();
    assert!(
        count(1) > 300 && count(2) > 300,
        "both squares show: {} and {}",
        count(1),
        count(2)
    );
    // Where the near square covers, the depth buffer holds its z_w = (z_n + 1) / 2 = 0.4.
    let (i, j) = (20, 15);
    assert_eq!(a.color.get(i, j), 1);
    assert!((a.depth.get(i, j) - 0.4).abs() < 1e-12);
    assert!(a.depth.pixels().iter().all(|d| (0.0..=1.0).contains(d)));
}

/// A fragment shader that discards leaves colour and depth untouched.
#[test]
fn discarded_fragments_write_nothing() {
    let q = Quad {
        width: 64,
        height: 64,
        ..Quad::default()
    }
    .scene();
    let pm = q.clip_from_object().as_dmat4();
    let mut fb = Framebuffer::new(q.viewport, [7u8; 3]);
    let vertices: Vec<_> = q.positions.iter().zip(&q.tex_coords).collect();
    draw(
        &mut fb,
        Interpolation::Smooth,
        &vertices,
        &q.triangles,
        |(p, t)| ClipVertex {
            clip: pm * p.as_dvec3().extend(1.0),
            varyings: t.as_dvec2().to_array(),
        },
        |uv: &FragmentInput<2>| (Vec2::from_array(uv.value).x < 0.5).then_some([255, 0, 0]),
        None,
    );
    let drawn = fb
        .color
        .pixels()
        .iter()
        .filter(|&&p| p == [255, 0, 0])
        .count();
    let untouched_depth = fb.depth.pixels().iter().filter(|&&d| d == 1.0).count();
    assert!(drawn > 100);
    assert_eq!(
        untouched_depth,
        fb.color.pixels().iter().filter(|&&p| p == [7; 3]).count()
    );
    let _: &Raster<[u8; 3]> = &fb.color;
}

/// A triangle with an index past the end of the vertices is skipped.
#[test]
fn bad_indices_draw_nothing() {
    let mut fb = Framebuffer::new(
        Viewport {
            width: 8,
            height: 8,
        },
        0u8,
    );
    let v = [ClipVertex {
        clip: DVec4::new(0.0, 0.0, 0.0, 1.0),
        varyings: [1.0f64],
    }; 3];
    draw(
        &mut fb,
        Interpolation::Smooth,
        &v,
        &[[0, 1, 7]],
        |v| *v,
        |_: &FragmentInput<1>| Some(1u8),
        None,
    );
    assert!(fb.color.pixels().iter().all(|&p| p == 0));
}

/// The divide refuses `w <= 0`: after clipping only the eye itself has
/// `w = 0`, and nothing there is drawn.
#[test]
fn the_divide_needs_positive_w() {
    assert_eq!(
        pipeline::divide(DVec4::new(1.0, 2.0, 3.0, 2.0)),
        Some(glam::DVec3::new(0.5, 1.0, 1.5))
    );
    assert_eq!(pipeline::divide(DVec4::new(1.0, 2.0, 3.0, 0.0)), None);
    assert_eq!(pipeline::divide(DVec4::new(1.0, 2.0, 3.0, -2.0)), None);
    assert_eq!(pipeline::divide(DVec4::new(1.0, 2.0, 3.0, f64::NAN)), None);
}

/// A frame buffer holding a band of rows gets those rows of the whole
/// frame, bit for bit, for any cut of the rows (the viewer draws bands on
/// every core), under the split view's two scissored passes; a band
/// past the window's top holds nothing and draws nothing.
#[test]
fn bands_are_the_whole_frames_rows() {
    use pipeline::live::{Pass, banded, pixelwise};
    for scene in [Quad::default().scene(), Floor::default().scene()] {
        let passes = Pass::split(scene.viewport);
        let draw = |fb: &mut Framebuffer<Option<Vec2>>, i| {
            pipeline::demo::draw_uv(fb, &scene, i);
        };
        let mut whole = Framebuffer::new(scene.viewport, None);
        for pass in &passes {
            whole.scissor = pass.scissor;
            draw(&mut whole, pass.interpolation);
        }
        let height = scene.viewport.height;
        for cut in [1, 7, 37, 100, height] {
            for start in (0..height).step_by(cut as usize) {
                let mut band = Framebuffer::band(scene.viewport, start..start + cut, None);
                for pass in &passes {
                    band.scissor = pass.scissor;
                    draw(&mut band, pass.interpolation);
                }
                for (k, j) in (start..(start + cut).min(height)).enumerate() {
                    assert!(
                        band.color.row(k as u32) == whole.color.row(j),
                        "cut {cut}, row {j}"
                    );
                    assert!(
                        band.depth.row(k as u32) == whole.depth.row(j),
                        "cut {cut}, row {j}"
                    );
                }
            }
        }
        let mut above = Framebuffer::band(scene.viewport, height + 5..height + 9, None);
        draw(&mut above, Interpolation::Smooth);
        assert_eq!((above.color.height(), above.writable().height), (0, 0));
        for threads in [1, 2, 3, 7] {
            let bands = canvas::parallel::with_threads(threads, || {
                let draw = |fb: &mut Framebuffer<_>, i| {
                    draw(fb, i);
                    Ok::<_, ()>(())
                };
                banded(scene.viewport, None, &passes, draw, pixelwise(|t| t))
            });
            assert!(bands == Ok(whole.color.clone()), "{threads} threads");
        }
    }
}
