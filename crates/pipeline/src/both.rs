//! Both modes from one rasterization: what the heat map draws.
//!
//! The heat map ([`crate::live::banded_heat_map`]) compares the two
//! panels pixel by pixel, so it needs the picture in `noperspective` and
//! in `smooth`. Drawn by [`draw`](crate::draw) twice, everything the two
//! passes share is done twice: the vertex shader, clipping's positions,
//! the divide, the set-up of the window weights, and at every pixel the
//! weights themselves, `z_w` and the frame buffer's index. The modes
//! differ only in the varyings of the vertices clipping makes, in the
//! interpolation at each pixel, and so in what the fragment shader makes
//! of them (it may discard in one mode and not in the other, so each mode
//! keeps its own z-buffer). [`draw_both`] does the shared work once and
//! the rest per mode: the same pixels, bit for bit, as two calls of
//! [`draw`](crate::draw) (`tests/both.rs`). [`draw_both_lanes`] does the
//! same for a fragment shader written for lanes ([`LaneShader`]), as two
//! calls of [`crate::draw_lanes`].

use crate::lanes::{Out, depth_test};
use crate::{Framebuffer, LaneShader, divide};
use barycentric::{LANES, Lanes, rasterize_lanes};
use clipping::{ClipVertex, Polygon, clip_triangle_for};
use fearless_simd::Simd;
use rational::{Interpolation, TriangleVaryings};

/// The two modes, in the order [`draw_both`] takes its frame buffers.
pub const MODES: [Interpolation; 2] = [Interpolation::NoPerspective, Interpolation::Smooth];

/// What `draw(framebuffers[m], MODES[m], ..)` draws for `m` = 0 and 1,
/// with `fragment_shader(MODES[m], varyings)` as that call's fragment
/// shader, rasterizing each piece once for both. Two frame buffers that
/// do not share their window, rows, size and scissor rectangle are drawn
/// one after the other, as two calls of [`draw`](crate::draw).
pub fn draw_both<V, P: Copy, const N: usize>(
    framebuffers: [&mut Framebuffer<P>; 2],
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: impl FnMut(Interpolation, [f32; N]) -> Option<P>,
) {
    let shader = EachFragment(fragment_shader);
    both(framebuffers, vertices, triangles, vertex_shader, shader);
}

/// [`draw_both`] with a fragment shader that runs in the lanes
/// ([`LaneShader`], the same in both modes): what [`crate::draw_lanes`]
/// draws in each mode.
pub fn draw_both_lanes<V, const N: usize, F: LaneShader<N>>(
    framebuffers: [&mut Framebuffer<F::Output>; 2],
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: &F,
) {
    let shader = InLanes(fragment_shader);
    both(framebuffers, vertices, triangles, vertex_shader, shader);
}

/// The fragment stage of [`draw_both`]: a step's lanes in one mode, or a
/// whole drawing where the two modes cannot share the rasterization.
trait Both<const N: usize, P> {
    /// The lanes `q` of a piece with `varyings`, in `mode`, written to `out`.
    fn lanes<S: Simd>(
        &mut self,
        mode: Interpolation,
        varyings: &TriangleVaryings<N>,
        q: &Lanes<S>,
        out: Out<P>,
    );

    /// [`crate::draw`] of the triangles into `fb`, in `mode`.
    fn draw<V>(
        &mut self,
        fb: &mut Framebuffer<P>,
        mode: Interpolation,
        vertices: &[V],
        triangles: &[[usize; 3]],
        vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    );
}

/// A fragment shader of the mode and the varyings, a fragment at a time.
struct EachFragment<F>(F);

impl<const N: usize, P: Copy, F: FnMut(Interpolation, [f32; N]) -> Option<P>> Both<N, P>
    for EachFragment<F>
{
    #[inline(always)]
    fn lanes<S: Simd>(
        &mut self,
        mode: Interpolation,
        varyings: &TriangleVaryings<N>,
        q: &Lanes<S>,
        out: Out<P>,
    ) {
        let values = varyings.at_lanes(mode, &q.weights);
        let lanes = out.colors.iter_mut().zip(out.depths.iter_mut());
        for (n, ((colour, depth), values)) in lanes.zip(values).enumerate() {
            if out.passed & (1 << n) == 0 {
                continue;
            }
            if let Some(shaded) = (self.0)(mode, values) {
                *colour = shaded;
                *depth = out.z_w[n];
            }
        }
    }

    fn draw<V>(
        &mut self,
        fb: &mut Framebuffer<P>,
        mode: Interpolation,
        vertices: &[V],
        triangles: &[[usize; 3]],
        vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    ) {
        let shader = |f: &crate::FragmentInput<N>| (self.0)(mode, f.value);
        crate::draw(fb, mode, vertices, triangles, vertex_shader, shader, None);
    }
}

/// A fragment shader in the lanes, the same in both modes.
struct InLanes<'a, F>(&'a F);

impl<const N: usize, F: LaneShader<N>> Both<N, F::Output> for InLanes<'_, F> {
    #[inline(always)]
    fn lanes<S: Simd>(
        &mut self,
        mode: Interpolation,
        varyings: &TriangleVaryings<N>,
        q: &Lanes<S>,
        out: Out<F::Output>,
    ) {
        out.write(self.0.lanes(&varyings.at_lanes_widened(mode, &q.weights)));
    }

    fn draw<V>(
        &mut self,
        fb: &mut Framebuffer<F::Output>,
        mode: Interpolation,
        vertices: &[V],
        triangles: &[[usize; 3]],
        vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    ) {
        crate::draw_lanes(fb, mode, vertices, triangles, vertex_shader, self.0);
    }
}

/// [`draw_both`] with the fragment stage `shader`.
fn both<V, P: Copy, const N: usize>(
    framebuffers: [&mut Framebuffer<P>; 2],
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    mut shader: impl Both<N, P>,
) {
    let [a, c] = framebuffers;
    if !alike(a, c) {
        for (fb, mode) in [a, c].into_iter().zip(MODES) {
            shader.draw(fb, mode, vertices, triangles, &vertex_shader);
        }
        return;
    }
    let mut fbs = [a, c];
    let shaded: Vec<ClipVertex<N>> = vertices.iter().map(vertex_shader).collect();
    for tri in triangles {
        let (Some(&p), Some(&q), Some(&r)) =
            (shaded.get(tri[0]), shaded.get(tri[1]), shaded.get(tri[2]))
        else {
            continue; // an index past the end names no vertex
        };
        let polygons = MODES.map(|mode| clip_triangle_for([p, q, r], mode));
        if same_positions(&polygons) {
            let fans = polygons.each_ref().map(|polygon| polygon.fan());
            let [fan_a, fan_c] = fans;
            for pieces in fan_a.zip(fan_c) {
                draw_piece(&mut fbs, [pieces.0, pieces.1], &mut shader);
            }
        } else {
            // Never seen: clipping places its vertices by clip coordinates
            // alone. Should it not, each mode is drawn as `draw` draws it.
            for (fb, mode) in fbs.iter_mut().zip(MODES) {
                shader.draw(fb, mode, &[p, q, r], &[[0, 1, 2]], |v| *v);
            }
        }
    }
}

/// Whether the two frame buffers cover the same pixels of the same window
/// (then one rasterization serves both).
fn alike<P: Copy>(a: &Framebuffer<P>, c: &Framebuffer<P>) -> bool {
    let size = |fb: &Framebuffer<P>| {
        let (color, depth) = (&fb.color, &fb.depth);
        [color.width(), color.height(), depth.width(), depth.height()]
    };
    a.viewport == c.viewport
        && a.first_row == c.first_row
        && a.writable() == c.writable()
        && size(a) == size(c)
        && size(a)[..2] == size(a)[2..]
}

/// Whether the two modes' clipped polygons have the same vertices in clip
/// space (their varyings may differ).
fn same_positions<const N: usize>(polygons: &[Polygon<N>; 2]) -> bool {
    let [a, c] = polygons.each_ref().map(|p| p.vertices());
    a.len() == c.len() && a.iter().zip(c).all(|(a, c)| a.clip == c.clip)
}

/// One piece of the fan, at the same place in both modes: the divide and
/// the rasterization once; per mode the depth test, the varyings and the
/// fragment shader, as [`draw`](crate::draw) does them.
fn draw_piece<P: Copy, const N: usize>(
    fbs: &mut [&mut Framebuffer<P>; 2],
    pieces: [[ClipVertex<N>; 3]; 2],
    shader: &mut impl Both<N, P>,
) {
    let piece = pieces[0];
    let (Some(n0), Some(n1), Some(n2)) = (
        divide(piece[0].clip),
        divide(piece[1].clip),
        divide(piece[2].clip),
    ) else {
        return;
    };
    let varyings = pieces
        .map(|piece| TriangleVaryings::new(piece.map(|v| v.varyings), piece.map(|v| v.clip.w)));
    if varyings.iter().all(Option::is_none) {
        return;
    }
    let (viewport, scissor, row0) = (fbs[0].viewport, fbs[0].writable(), fbs[0].first_row);
    let width = fbs[0].color.width() as usize;
    let window = [n0, n1, n2].map(|n| viewport.window(n));
    // Four pixels a step, as `draw` draws without an observer (`crate::lanes`).
    fearless_simd::dispatch!(canvas::widest::level(), simd => {
        rasterize_lanes(
            simd,
            window,
            viewport,
            scissor,
            #[inline(always)]
            |q: &Lanes<_>| {
                let at = (q.j - row0) as usize * width + q.i as usize;
                for ((fb, varyings), mode) in fbs.iter_mut().zip(&varyings).zip(MODES) {
                    let Some(varyings) = varyings else {
                        continue;
                    };
                    let (passed, z_w) = depth_test(q.z_w, fb.depth.pixels(), at, q.count);
                    if passed == 0 {
                        continue; // the depth test "less" fails at all four
                    }
                    let count = q.count.min(LANES);
                    let out = Out {
                        passed,
                        z_w: &z_w,
                        colors: &mut fb.color.pixels_mut()[at..at + count],
                        depths: &mut fb.depth.pixels_mut()[at..at + count],
                    };
                    shader.lanes(mode, varyings, q, out);
                }
            },
        );
    });
}
