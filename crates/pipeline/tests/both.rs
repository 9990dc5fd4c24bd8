//! [`pipeline::both::draw_both`], one rasterization for both modes,
//! against the reference it stands for: [`pipeline::draw`] once in each
//! mode. The same colour and depth buffers, bit for bit, on the scenes, on
//! triangles that need clipping or are hostile (NaN, infinities, `w <= 0`),
//! with a fragment shader that discards in one mode where it draws in the
//! other (so the two z-buffers part), in bands of rows, and for frame
//! buffers that do not cover the same pixels (drawn one after the other).

use clipping::ClipVertex;
use glam::DVec4;
use pipeline::both::{MODES, draw_both};
use pipeline::{FragmentInput, Framebuffer, Scissor, draw};
use proptest::prelude::*;
use rational::Interpolation;
use scenes::{Floor, Quad, Scene, Viewport};

/// A fragment shader that keeps the first varying, and discards where its
/// second falls in a band that depends on the mode.
fn shader(mode: Interpolation, v: [f32; 2]) -> Option<(u32, u32)> {
    let band = match mode {
        Interpolation::Smooth => 0.30..0.45,
        Interpolation::NoPerspective => 0.40..0.60,
    };
    (!band.contains(&v[1])).then_some((v[0].to_bits(), v[1].to_bits()))
}

type Buffers = [Framebuffer<Option<(u32, u32)>>; 2];

/// Both modes by `draw`, then by `draw_both`, into copies of `fbs`.
fn both_ways(
    fbs: &Buffers,
    vertices: &[ClipVertex<2>],
    triangles: &[[usize; 3]],
) -> (Buffers, Buffers) {
    let mut reference = fbs.clone();
    for (fb, mode) in reference.iter_mut().zip(MODES) {
        draw(
            fb,
            mode,
            vertices,
            triangles,
            |v| *v,
            |f: &FragmentInput<2>| shader(mode, f.value).map(Some),
            None,
        );
    }
    let mut once = fbs.clone();
    let [a, c] = &mut once;
    draw_both(
        [a, c],
        vertices,
        triangles,
        |v| *v,
        |mode, v| shader(mode, v).map(Some),
    );
    (reference, once)
}

/// A scene's vertices after its vertex shader, `gl_Position = P M p`, the
/// texture coordinates as varyings.
fn shaded(scene: &Scene) -> Vec<ClipVertex<2>> {
    let pm = scene.clip_from_object().as_dmat4();
    let uv = scene.tex_coords.iter();
    let vertex = |(p, t): (&glam::Vec3, &glam::Vec2)| ClipVertex {
        clip: pm * p.as_dvec3().extend(1.0),
        varyings: t.as_dvec2().to_array(),
    };
    scene.positions.iter().zip(uv).map(vertex).collect()
}

#[test]
fn on_the_scenes_and_in_bands_it_is_two_draws() {
    let scenes = [
        Quad::default().scene(),
        Quad {
            tilt_deg: 80.0,
            fov_deg: 110.0,
            distance: 1.2,
            ..Quad::default()
        }
        .scene(),
        Floor::default().scene(),
        Floor {
            pitch_deg: 35.0,
            ..Floor::default()
        }
        .scene(),
    ];
    for scene in scenes {
        let vertices = shaded(&scene);
        let vp = scene.viewport;
        for rows in [0..vp.height, 0..1, 17..90, vp.height / 2..vp.height] {
            let fbs = [0, 1].map(|_| Framebuffer::band(vp, rows.clone(), None));
            let (reference, once) = both_ways(&fbs, &vertices, &scene.triangles);
            assert!(reference == once, "{rows:?}");
            let drawn = once[1]
                .color
                .pixels()
                .iter()
                .filter(|p| p.is_some())
                .count();
            assert!(
                rows.start > 0 || rows.len() < 2 || drawn > 0,
                "{rows:?}: nothing drawn"
            );
        }
    }
}

#[test]
fn the_shader_s_discards_part_the_two_z_buffers() {
    // The test above would prove little if both modes always kept or
    // discarded the same fragments: on the tilted quad they do not.
    let scene = Quad::default().scene();
    let fbs = [0, 1].map(|_| Framebuffer::new(scene.viewport, None));
    let (_, once) = both_ways(&fbs, &shaded(&scene), &scene.triangles);
    let kept = |fb: &Framebuffer<Option<(u32, u32)>>| {
        fb.color.pixels().iter().filter(|p| p.is_some()).count()
    };
    let (a, c) = (kept(&once[0]), kept(&once[1]));
    assert!(a > 1000 && c > 1000 && a.abs_diff(c) > 1000, "{a} {c}");
}

#[test]
fn each_mode_keeps_its_own_z_buffer() {
    // Two triangles over the same pixels: the near one's second varying,
    // 0.5, is discarded by the `noperspective` shader only; the far one's,
    // 0.9, by neither. Drawn in either order, `noperspective` shows the far
    // triangle and `smooth` the near one, each by its own depth test.
    let triangle = |z: f64, s: f64, t: f64| {
        [(-0.9, -0.9), (0.9, -0.9), (0.0, 0.9)].map(|(x, y)| ClipVertex {
            clip: DVec4::new(x, y, z, 1.0),
            varyings: [s, t],
        })
    };
    let (near, far) = (triangle(-0.5, 0.25, 0.5), triangle(0.5, 0.75, 0.9));
    let vp = Viewport {
        width: 24,
        height: 16,
    };
    for vertices in [[near, far].concat(), [far, near].concat()] {
        let fbs = [0, 1].map(|_| Framebuffer::new(vp, None));
        let (reference, once) = both_ways(&fbs, &vertices, &[[0, 1, 2], [3, 4, 5]]);
        assert!(reference == once);
        let centre = |fb: &Framebuffer<Option<(u32, u32)>>| {
            fb.color.get(12, 8).map(|(s, _)| f32::from_bits(s))
        };
        assert_eq!(
            centre(&once[0]),
            Some(0.75),
            "noperspective: the far triangle"
        );
        assert_eq!(centre(&once[1]), Some(0.25), "smooth: the near triangle");
    }
}

#[test]
fn frame_buffers_of_different_pixels_are_drawn_one_after_the_other() {
    let scene = Floor::default().scene();
    let vp = scene.viewport;
    let mut fbs = [0, 1].map(|_| Framebuffer::new(vp, None));
    fbs[1].scissor = Scissor {
        x: 10,
        y: 20,
        width: vp.width / 2,
        height: vp.height / 3,
    };
    let (reference, once) = both_ways(&fbs, &shaded(&scene), &scene.triangles);
    assert!(reference == once);
    let narrow = [
        Framebuffer::new(vp, None),
        Framebuffer::band(vp, 5..50, None),
    ];
    let (reference, once) = both_ways(&narrow, &shaded(&scene), &scene.triangles);
    assert!(reference == once);
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(0.0),
        Just(1e30),
        -3.0..3.0f64,
        -3.0..3.0f64,
        -1e4..1e4f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// Random triangles, many of them crossing the near plane or behind
    /// the eye, some hostile: still two draws, bit for bit.
    #[test]
    fn on_random_and_hostile_triangles_it_is_two_draws(
        raw in prop::collection::vec((coordinate(), coordinate(), coordinate(), coordinate(), 0.0..1.0f64, 0.0..1.0f64), 3..12),
        size in (1u32..40, 1u32..30),
    ) {
        let vertices: Vec<ClipVertex<2>> = raw
            .iter()
            .map(|&(x, y, z, w, s, t)| ClipVertex { clip: DVec4::new(x, y, z, w), varyings: [s, t] })
            .collect();
        let triangles: Vec<[usize; 3]> = (0..vertices.len() / 3).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
        let vp = Viewport { width: size.0, height: size.1 };
        let fbs = [0, 1].map(|_| Framebuffer::new(vp, None));
        let (reference, once) = both_ways(&fbs, &vertices, &triangles);
        prop_assert!(reference == once);
    }
}

/// A fragment shader in the lanes, the same in both modes: it keeps the
/// first varying and discards where the second is in `[0.30, 0.45)`.
struct Banded;

impl pipeline::LaneShader<2> for Banded {
    type Output = Option<(u32, u32)>;

    fn one(&self, v: [f32; 2]) -> Option<Option<(u32, u32)>> {
        (!(0.30..0.45).contains(&v[1])).then_some(Some((v[0].to_bits(), v[1].to_bits())))
    }

    #[inline(always)]
    fn lanes<S: fearless_simd::Simd>(
        &self,
        v: &[barycentric::Lane<S>; 2],
    ) -> [Option<Option<(u32, u32)>>; 4] {
        use fearless_simd::prelude::*;
        let splat = |c: f32| barycentric::Lane::splat(v[1].simd, f64::from(c));
        let inside = v[1].simd_ge(splat(0.30)) & v[1].simd_lt(splat(0.45));
        let inside = inside.to_bitmask();
        let [a, b] = [*v[0], *v[1]];
        let kept = |n: usize| {
            let bits = ((a[n] as f32).to_bits(), (b[n] as f32).to_bits());
            (inside & (1 << n) == 0).then_some(Some(bits))
        };
        [kept(0), kept(1), kept(2), kept(3)]
    }
}

/// [`pipeline::both::draw_both_lanes`] against [`pipeline::draw`] of
/// the shader a fragment at a time in each mode, into copies of `fbs`.
fn both_ways_in_lanes(
    fbs: &Buffers,
    vertices: &[ClipVertex<2>],
    triangles: &[[usize; 3]],
) -> (Buffers, Buffers) {
    use pipeline::LaneShader;
    let mut reference = fbs.clone();
    for (fb, mode) in reference.iter_mut().zip(MODES) {
        let shader = |f: &FragmentInput<2>| Banded.one(f.value);
        draw(fb, mode, vertices, triangles, |v| *v, shader, None);
    }
    let mut once = fbs.clone();
    let [a, c] = &mut once;
    pipeline::both::draw_both_lanes([a, c], vertices, triangles, |v| *v, &Banded);
    (reference, once)
}

/// The same with the fragment shader in the lanes: on the scenes, in a
/// band of rows, for frame buffers of different pixels, and on random and
/// hostile triangles.
#[test]
fn in_lanes_it_is_two_draws_of_the_shader() {
    let scenes = [
        Quad::default().scene(),
        Floor::default().scene(),
        Floor {
            pitch_deg: 60.0,
            ..Floor::default()
        }
        .scene(),
    ];
    for scene in &scenes {
        let vertices = shaded(scene);
        let vp = scene.viewport;
        let whole = [0, 1].map(|_| Framebuffer::new(vp, None));
        let band = [0, 1].map(|_| Framebuffer::band(vp, 100..237, None));
        let mut apart = [0, 1].map(|_| Framebuffer::new(vp, None));
        apart[1].scissor = Scissor {
            x: 10,
            y: 20,
            width: 300,
            height: 200,
        };
        for fbs in [whole, band, apart] {
            let (reference, once) = both_ways_in_lanes(&fbs, &vertices, &scene.triangles);
            assert!(reference == once);
            assert!(once[1].color.pixels().iter().any(Option::is_some), "drawn");
        }
    }
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let specials = [f64::NAN, f64::INFINITY, 0.0, 1e30];
    for k in 0..300 {
        let mut vertices = Vec::new();
        for _ in 0..9 {
            let mut clip = [0.0; 4];
            for c in &mut clip {
                let r = next();
                *c = match k % 5 {
                    0 => specials[(r * 4.0) as usize % 4],
                    _ => r * 6.0 - 3.0,
                };
            }
            let varyings = [next(), next()];
            let clip = DVec4::from_array(clip);
            vertices.push(ClipVertex { clip, varyings });
        }
        let triangles = [[0, 1, 2], [3, 4, 5], [6, 7, 8]];
        let vp = Viewport {
            width: 37,
            height: 23,
        };
        let fbs = [0, 1].map(|_| Framebuffer::new(vp, None));
        let (reference, once) = both_ways_in_lanes(&fbs, &vertices, &triangles);
        assert!(reference == once, "{vertices:?}");
    }
}
