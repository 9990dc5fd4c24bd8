//! Steps 5 to 7 of [`crate::draw`] several pixels at a time, as real
//! hardware runs them: the rasterizer hands over [`LANES`] neighbouring
//! pixels of a row ([`rasterize_lanes`]), and their depth test and their
//! varyings are worked out across the lanes, each operation once for all
//! of them, and so are `dFdx`, `dFdy` for a shader that takes them
//! ([`crate::draw_with_derivatives`]). The fragment shader runs a pixel
//! at a time, unless it is written for lanes too ([`LaneShader`],
//! [`crate::draw_lanes`]).
//!
//! Every lane does exactly the arithmetic of the scalar reference
//! ([`crate::draw_scalar`]) for its pixel, in the same order, so the two
//! write the same bits (`tests/lanes.rs` holds them to it on every scene
//! and on random triangles).

use crate::stages::{FragmentInput, Framebuffer, Piece, Steps, pieces};
use barycentric::Scissor;
use barycentric::{Fragment, LANES, Lane, Lanes, rasterize_lanes};
use canvas::Raster;
use clipping::ClipVertex;
use fearless_simd::Simd;
use fearless_simd::prelude::*;
use rational::Interpolation;
use scenes::Viewport;

/// [`crate::draw`]'s stages without an observer, [`LANES`] pixels a step;
/// with `D`, the derivatives worked out in the lanes too.
pub(crate) fn stages<V, P: Copy, const N: usize, const D: bool>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    (vertex_shader, mut fragment_shader): (impl Fn(&V) -> ClipVertex<N>, impl Shading<N, P>),
) {
    if !framebuffer.same_size() {
        return;
    }
    let (viewport, scissor, row0) = (
        framebuffer.viewport,
        framebuffer.writable(),
        framebuffer.first_row,
    );
    let width = framebuffer.color.width() as usize;
    let (color, depth) = (&mut framebuffer.color, &mut framebuffer.depth);
    let shade = &mut fragment_shader;
    pieces(
        viewport,
        interpolation,
        vertices,
        triangles,
        vertex_shader,
        |p| {
            let target = Target {
                color: &mut *color,
                depth: &mut *depth,
                viewport,
                scissor,
                row0,
                width,
            };
            fill::<P, N, D>(p, interpolation, target, &mut *shade);
        },
    );
}

/// Where a piece's fragments go: the frame buffer's two buffers, what
/// may be written of them, and where its rows start.
struct Target<'a, P> {
    color: &'a mut Raster<P>,
    depth: &'a mut Raster<f64>,
    viewport: Viewport,
    scissor: Scissor,
    row0: u32,
    width: usize,
}

pub use canvas::widest::baseline;

/// One piece's fragments: [`fill_lanes`], compiled for each width of
/// register and run in the widest this thread may use
/// (`canvas::widest::level`).
fn fill<P: Copy, const N: usize, const D: bool>(
    piece: &Piece<N>,
    interpolation: Interpolation,
    target: Target<P>,
    shade: &mut impl Shading<N, P>,
) {
    fearless_simd::dispatch!(canvas::widest::level(), simd => fill_lanes::<_, P, N, D>(
        simd,
        piece,
        interpolation,
        target,
        shade
    ));
}

/// Steps 5 to 7 for one piece, [`LANES`] pixels a step in `simd`'s
/// registers. All it calls on a lane is inlined into it, and no closure
/// here works on a lane but one that is inlined too: a function compiled
/// apart is compiled for the baseline, where each lane operation would be
/// a call.
#[inline(always)]
fn fill_lanes<S: Simd, P: Copy, const N: usize, const D: bool>(
    simd: S,
    p: &Piece<N>,
    interpolation: Interpolation,
    target: Target<P>,
    shade: &mut impl Shading<N, P>,
) {
    let Target {
        color,
        depth,
        viewport,
        scissor,
        row0,
        width,
    } = target;
    rasterize_lanes(
        simd,
        p.window,
        viewport,
        scissor,
        #[inline(always)]
        |q: &Lanes<S>| {
            // The lanes' place in both buffers (the scissor keeps them inside).
            let at = (q.j - row0) as usize * width + q.i as usize;
            let (passed, z_w) = depth_test(q.z_w, depth.pixels(), at, q.count);
            if passed == 0 {
                return;
            }
            let count = q.count.min(LANES);
            let colors = &mut color.pixels_mut()[at..at + count];
            let depths = &mut depth.pixels_mut()[at..at + count];
            let out = Out {
                passed,
                z_w: &z_w,
                colors,
                depths,
            };
            shade.lanes::<S, D>(p, interpolation, q, out);
        },
    );
}

/// Where the fragment stage writes a step's lanes: the lanes of `passed`
/// (a bit a lane) that the shader keeps get their colour in `colors` and
/// their depth from `z_w` in `depths`.
pub(crate) struct Out<'a, P> {
    pub(crate) passed: u32,
    pub(crate) z_w: &'a [f64; LANES],
    pub(crate) colors: &'a mut [P],
    pub(crate) depths: &'a mut [f64],
}

impl<P: Copy> Out<'_, P> {
    /// `shaded[n]` written to each lane `n` that passed and is not
    /// discarded, with its depth.
    #[inline(always)]
    pub(crate) fn write(self, shaded: [Option<P>; LANES]) {
        let lanes = self.colors.iter_mut().zip(self.depths.iter_mut());
        for (n, ((colour, depth), shaded)) in lanes.zip(shaded).enumerate() {
            if let Some(shaded) = shaded
                && self.passed & (1 << n) != 0
            {
                *colour = shaded;
                *depth = self.z_w[n];
            }
        }
    }
}

/// The fragment stage of [`fill_lanes`]: the lanes `q` of piece `p`
/// interpolated as `interpolation` says and shaded, their colours (or
/// discards) written to `out`.
pub(crate) trait Shading<const N: usize, P> {
    /// The lanes shaded, `D`: with their derivatives.
    fn lanes<S: Simd, const D: bool>(
        &mut self,
        p: &Piece<N>,
        interpolation: Interpolation,
        q: &Lanes<S>,
        out: Out<P>,
    );
}

/// A fragment shader a fragment at a time ([`crate::draw`]'s closure),
/// called on the lanes that passed, in order.
pub(crate) struct EachFragment<F>(pub(crate) F);

impl<const N: usize, P: Copy, F: FnMut(&FragmentInput<N>) -> Option<P>> Shading<N, P>
    for EachFragment<F>
{
    #[inline(always)]
    fn lanes<S: Simd, const D: bool>(
        &mut self,
        p: &Piece<N>,
        interpolation: Interpolation,
        q: &Lanes<S>,
        out: Out<P>,
    ) {
        let values = &p.varyings.at_lanes(interpolation, &q.weights);
        let derivatives = match D {
            true => Some(derivatives(&p.steps, &q.weights, values, (q.i, q.j))),
            false => None,
        };
        let weights = [*q.weights[0], *q.weights[1], *q.weights[2]];
        for n in 0..out.colors.len() {
            if out.passed & (1 << n) == 0 {
                continue;
            }
            let fragment = Fragment {
                i: q.i + n as u32,
                j: q.j,
                weights: [weights[0][n], weights[1][n], weights[2][n]],
                z_w: q.z_w[n],
            };
            let d = derivatives.map(|d| d[n]);
            let input = FragmentInput::with_derivatives(values[n], fragment, &p.steps, d);
            if let Some(colour) = (self.0)(&input) {
                out.colors[n] = colour;
                out.depths[n] = out.z_w[n];
            }
        }
    }
}

/// A fragment shader of the varyings alone that shades the lanes in a
/// vector's lanes ([`crate::draw_lanes`]).
pub(crate) struct InLanes<'a, F>(pub(crate) &'a F);

impl<const N: usize, F: LaneShader<N>> Shading<N, F::Output> for InLanes<'_, F> {
    #[inline(always)]
    fn lanes<S: Simd, const D: bool>(
        &mut self,
        p: &Piece<N>,
        interpolation: Interpolation,
        q: &Lanes<S>,
        out: Out<F::Output>,
    ) {
        let varyings = p.varyings.at_lanes_widened(interpolation, &q.weights);
        out.write(self.0.lanes(&varyings));
    }
}

/// A fragment shader that needs nothing but the fragment's varyings,
/// written twice: for one fragment, the lecture's ([`LaneShader::one`]),
/// and for [`LANES`] fragments at once, each step one vector operation
/// for all of them ([`LaneShader::lanes`]), as a GPU runs a shader. The
/// two must give the same colours, bit for bit ([`crate::draw_lanes`]
/// draws with the second, the reference with the first).
pub trait LaneShader<const N: usize> {
    /// What it writes to a pixel.
    type Output: Copy;

    /// The colour of a fragment whose varyings are `varyings`, or `None`:
    /// discarded.
    fn one(&self, varyings: [f32; N]) -> Option<Self::Output>;

    /// [`LaneShader::one`] of [`LANES`] fragments, `varyings[j]` varying
    /// `j` of each, lane `n` of fragment `n` (each an `f32` value, held
    /// as an `f64`), in the registers of their build `S`. Called on every
    /// lane of a step, also those that hold no fragment (their colours are
    /// thrown away): it must give an answer, and not panic, whatever a
    /// lane holds. To be compiled in that build, it must be
    /// `#[inline(always)]`, and so must all it calls on lanes.
    fn lanes<S: Simd>(&self, varyings: &[Lane<S>; N]) -> [Option<Self::Output>; LANES];
}

/// `[dFdx, dFdy]` at each of the lanes whose window weights are
/// `weights` and varyings `values`, the first lane at pixel `(i, j)`:
/// [`FragmentInput::dfdx`]'s closed form with each operation done across
/// the lanes, so the same bits. For each axis, the step to the quad's
/// other pixel (after this one at an even column or row, before it at an
/// odd one), then the difference of the two values rounded to `f32`.
#[inline(always)]
fn derivatives<S: Simd, const N: usize>(
    s: &Steps<N>,
    weights: &[Lane<S>; 3],
    values: &[[f32; N]; LANES],
    (i, j): (u32, u32),
) -> [[[f32; N]; 2]; LANES] {
    let [la, lb, lc] = *weights;
    // Every step written out or in a loop, no closure but inlined ones:
    // each must be compiled in the caller's build, whose registers it picks.
    let simd = la.simd;
    let q = la * Lane::splat(simd, s.inv_w[0])
        + lb * Lane::splat(simd, s.inv_w[1])
        + lc * Lane::splat(simd, s.inv_w[2]);
    let mut v = [Lane::splat(simd, 0.0); N];
    for (m, v) in v.iter_mut().enumerate() {
        let lanes = [values[0][m], values[1][m], values[2][m], values[3][m]].map(f64::from);
        *v = Lane::simd_from(la.simd, lanes);
    }
    let mut out = [[[0.0; N]; 2]; LANES];
    for (axis, (&d_inv_w, d)) in s.d_inv_w.iter().zip(&s.d).enumerate() {
        let after: [bool; LANES] = match axis {
            0 => std::array::from_fn(|n| (i + n as u32).is_multiple_of(2)),
            _ => [j.is_multiple_of(2); LANES],
        };
        let after_lanes = [after[0], after[1], after[2], after[3]].map(f64::from);
        let even = Lane::simd_from(la.simd, after_lanes).simd_gt(Lane::splat(simd, 0.5));
        let dq = Lane::splat(simd, d_inv_w);
        let r = match s.interpolation {
            Interpolation::NoPerspective => Lane::splat(simd, 0.0), // not used
            Interpolation::Smooth => Lane::splat(simd, 1.0) / even.select(q + dq, q - dq),
        };
        for (m, &d) in d.iter().enumerate() {
            let d = Lane::splat(simd, d);
            let step = match s.interpolation {
                Interpolation::NoPerspective => d,
                Interpolation::Smooth => (d - v[m] * dq) * r,
            };
            let other = *even.select(v[m] + step, v[m] - step);
            for n in 0..LANES {
                let (value, other) = (values[n][m], other[n] as f32);
                out[n][axis][m] = if after[n] {
                    other - value
                } else {
                    value - other
                };
            }
        }
    }
    out
}

/// The depth test "less" in each of the first `count` lanes, as a bit
/// per lane, and the lanes' depths clamped to `[0, 1]` (as `f64::clamp`:
/// NaN stays NaN and passes, -0 stays -0), against the z-buffer's
/// `depth[at + n]`.
#[inline(always)]
pub(crate) fn depth_test<S: Simd>(
    z_w: Lane<S>,
    depth: &[f64],
    at: usize,
    count: usize,
) -> (u32, [f64; LANES]) {
    let stored: [f64; LANES] = match depth.get(at..at + LANES) {
        Some(whole) => whole.try_into().expect("LANES values"),
        // The row's (and the buffer's) last pixels: the lanes past them hold none.
        None => std::array::from_fn(|n| depth.get(at + n).copied().unwrap_or(0.0)),
    };
    let (zero, one) = (Lane::splat(z_w.simd, 0.0), Lane::splat(z_w.simd, 1.0));
    let z = z_w.simd_lt(zero).select(zero, z_w);
    let z = z.simd_gt(one).select(one, z);
    let fails = z.simd_ge(Lane::simd_from(z_w.simd, stored)).to_bitmask() as u32;
    (!fails & ((1 << count) - 1), *z)
}
