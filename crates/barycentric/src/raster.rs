//! The triangle rasterizer: which pixel centres a triangle covers, with
//! their window barycentric weights and depth.

use crate::{barycentric_functions, is_top_left};
use affine::AffineFunction2;
use glam::{DVec2, DVec3};
use scenes::Viewport;

/// Bits of sub-pixel precision: vertices are snapped to multiples of
/// `2⁻¹⁶` pixel before coverage is decided.
pub const SUBPIXEL_BITS: u32 = 16;
/// The guard band: a triangle with a window coordinate larger than this
/// (in pixels), or not finite, is not drawn.
pub const GUARD_BAND: f64 = (1u64 << 40) as f64;

const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// A pixel covered by a triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Column, from the left.
    pub i: u32,
    /// Row, from the bottom.
    pub j: u32,
    /// The window barycentric weights `λ_k(x_w, y_w)` of the pixel centre,
    /// for the vertices in the order given.
    pub weights: [f64; 3],
    /// `z_w = Σ λ_k z_k`: window depth is affine in window coordinates.
    pub z_w: f64,
}

/// Visits every pixel of `viewport` whose centre `(i + 0.5, j + 0.5)` the
/// triangle with window-coordinate vertices `window` covers, row by row
/// from the bottom, left to right.
///
/// Coverage: the centre is inside when each of the three edge functions is
/// positive, or zero on a top or left edge ([`is_top_left`]). The edge
/// functions are evaluated exactly, in integers, on vertices snapped to
/// `2⁻¹⁶` px. Along a row each is an affine function of the column, so
/// the covered columns form one span, whose ends are found exactly by
/// solving `E(i) >= 0` for each edge. Two triangles sharing an edge
/// therefore split the centres along it with no gap and no overlap.
///
/// The weights and `z_w` are affine functions of window coordinates
/// (`f64`, on the unsnapped vertices), plugged in at the start of the span
/// and then stepped: the `k`-th pixel along it gets `λ(x + k) = λ(x) + k a`
/// (slide 12's step `λ(x + 1) = λ(x) + a`, taken `k` at once). No pixel
/// waits for the one before it, so a row's pixels can be made four or
/// eight at a time, as a GPU does (`pipeline`'s lanes), with the very same
/// numbers.
/// A triangle that is degenerate, not finite or outside the guard band
/// visits nothing; no visit ever lies outside the viewport.
pub fn rasterize(window: [DVec3; 3], viewport: Viewport, visit: impl FnMut(Fragment)) {
    rasterize_scissored(window, viewport, Scissor::all(viewport), visit);
}

/// A rectangle of the viewport, as OpenGL's `glScissor(x, y, width,
/// height)`: columns `x .. x + width`, rows `y .. y + height` (from the
/// bottom).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scissor {
    /// The first column.
    pub x: u32,
    /// The first row, from the bottom.
    pub y: u32,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
}

impl Scissor {
    /// The whole viewport: the scissor test passes everywhere.
    pub fn all(viewport: Viewport) -> Self {
        Scissor {
            x: 0,
            y: 0,
            width: viewport.width,
            height: viewport.height,
        }
    }
}

/// [`rasterize`] with OpenGL's scissor test: only the pixels inside
/// `scissor` are visited, each with the very weights and depth
/// [`rasterize`] gives it (a span cut by the scissor is still plugged in
/// at its own start, each pixel stepped from there), so pictures drawn in
/// pieces are bit for bit the picture drawn whole.
pub fn rasterize_scissored(
    window: [DVec3; 3],
    viewport: Viewport,
    scissor: Scissor,
    mut visit: impl FnMut(Fragment),
) {
    let Some(affine) = Stepping::new(window) else {
        return;
    };
    spans(window, viewport, scissor, |span| {
        let row = affine.row(span);
        for i in span.cut..span.end {
            let (weights, z_w) = row.at(i);
            visit(Fragment {
                i,
                j: span.j,
                weights,
                z_w,
            });
        }
    });
}

/// A triangle's window weights and depth as the rasterizer steps them:
/// `λ1`, `λ2` and `z_w` affine in window coordinates (`λ0 = 1 - λ1 - λ2`),
/// with their steps `a` one pixel across.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stepping {
    lambda: [AffineFunction2; 3],
    z: [f64; 3],
    step: [f64; 2],
    z_step: f64,
}

/// [`Stepping`] plugged in at the first pixel of one span.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Row {
    pub(crate) first: u32,
    pub(crate) l: [f64; 2],
    pub(crate) z_w: f64,
    pub(crate) step: [f64; 2],
    pub(crate) z_step: f64,
}

impl Stepping {
    /// `None` for a triangle degenerate in the window.
    pub(crate) fn new(window: [DVec3; 3]) -> Option<Self> {
        let lambda = barycentric_functions(window.map(|p| p.truncate()))?;
        let z = [0, 1, 2].map(|k| window[k].z);
        Some(Stepping {
            lambda,
            z,
            step: [lambda[1].a, lambda[2].a],
            z_step: lambda[1].a * (z[1] - z[0]) + lambda[2].a * (z[2] - z[0]),
        })
    }

    /// The weights and depth plugged in at the centre of `span`'s first pixel.
    pub(crate) fn row(&self, span: Span) -> Row {
        let (lambda, z) = (self.lambda, self.z);
        let start = DVec2::new(span.first as f64 + 0.5, span.j as f64 + 0.5);
        let l = [lambda[1].eval(start), lambda[2].eval(start)];
        Row {
            first: span.first,
            l,
            z_w: z[0] + l[0] * (z[1] - z[0]) + l[1] * (z[2] - z[0]),
            step: self.step,
            z_step: self.z_step,
        }
    }
}

impl Row {
    /// The weights and `z_w` at column `i`, `k = i - first` pixels along
    /// the span: `λ + k a` (slide 12's step, taken `k` at once).
    #[inline(always)]
    pub(crate) fn at(&self, i: u32) -> ([f64; 3], f64) {
        let k = (i - self.first) as f64;
        let l = [self.l[0] + k * self.step[0], self.l[1] + k * self.step[1]];
        ([1.0 - l[0] - l[1], l[0], l[1]], self.z_w + k * self.z_step)
    }
}

/// One row of pixel centres a triangle covers: row `j`, the covered
/// columns `first..end`, of which the scissor keeps `cut..end`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    /// The row, from the bottom.
    pub j: u32,
    /// The first covered column (where the row's values are plugged in).
    pub first: u32,
    /// The first column the scissor keeps, `>= first`.
    pub cut: u32,
    /// One past the last covered column kept.
    pub end: u32,
}

/// The coverage of [`rasterize_scissored`], a row at a time, bottom to
/// top: `visit` gets each row's [`Span`] with at least one pixel the
/// scissor keeps. The same triangles visit nothing here as there.
#[inline(always)] // into the pipeline's loop, which may be compiled for wider registers
pub fn spans(
    window: [DVec3; 3],
    viewport: Viewport,
    scissor: Scissor,
    mut visit: impl FnMut(Span),
) {
    let Some(snapped) = snap(window) else { return };
    if barycentric_functions(window.map(|p| p.truncate())).is_none() {
        return;
    }
    let Some(edges) = Edges::new(snapped) else {
        return;
    };
    let Some((i0, i1, j0, j1)) = pixel_box(snapped, viewport) else {
        return;
    };
    let (x0, x1) = (scissor.x, scissor.x.saturating_add(scissor.width));
    let (y0, y1) = (scissor.y, scissor.y.saturating_add(scissor.height));
    for j in j0.max(y0)..j1.min(y1) {
        let y = j as i64 * ONE + HALF;
        let Some((first, end)) = edges.span(y, i0, i1) else {
            continue;
        };
        let (cut, end) = (first.max(x0), end.min(x1));
        if cut < end {
            visit(Span { j, first, cut, end });
        }
    }
}

/// The three edge functions of the counter-clockwise snapped triangle, in
/// units of `2⁻³²` px², each lowered by one where its edge is not top-left,
/// so that "inside" is all three `>= 0`.
struct Edges {
    a: [i128; 3],
    b: [i128; 3],
    c: [i128; 3],
}

impl Edges {
    fn new(p: [[i64; 2]; 3]) -> Option<Self> {
        let cross = |o: [i64; 2], a: [i64; 2], b: [i64; 2]| {
            (a[0] - o[0]) as i128 * (b[1] - o[1]) as i128
                - (a[1] - o[1]) as i128 * (b[0] - o[0]) as i128
        };
        let area2 = cross(p[0], p[1], p[2]);
        let ccw = match area2.signum() {
            0 => return None,
            1 => p,
            _ => [p[0], p[2], p[1]],
        };
        let (mut a, mut b, mut c) = ([0; 3], [0; 3], [0; 3]);
        for k in 0..3 {
            let (s, t) = (ccw[(k + 1) % 3], ccw[(k + 2) % 3]);
            let (s64, t64) = (s.map(|x| x as i128), t.map(|x| x as i128));
            // E(x, y) = (s_y - t_y) x + (t_x - s_x) y + (s_x t_y - s_y t_x)
            a[k] = s64[1] - t64[1];
            b[k] = t64[0] - s64[0];
            c[k] = s64[0] * t64[1] - s64[1] * t64[0];
            let to_px = |q: [i64; 2]| DVec2::new(q[0] as f64, q[1] as f64);
            if !is_top_left(to_px(s), to_px(t)) {
                c[k] -= 1;
            }
        }
        Some(Edges { a, b, c })
    }

    /// The covered columns `first..end` of the row of centres at fixed-point
    /// height `y`, within `i0..i1`: along the row each edge function is
    /// `E(i) = α i + β` (an affine function of the column, stepping by `α`),
    /// and `E(i) >= 0` holds on one side of the column where it crosses
    /// zero, found exactly by integer division.
    fn span(&self, y: i64, i0: u32, i1: u32) -> Option<(u32, u32)> {
        let (mut first, mut end) = (i0 as i128, i1 as i128);
        for k in 0..3 {
            let alpha = self.a[k] * ONE as i128;
            let beta = self.a[k] * HALF as i128 + self.b[k] * y as i128 + self.c[k];
            match alpha.signum() {
                1 => first = first.max(ceil_div(-beta, alpha)),
                -1 => end = end.min(floor_div(beta, -alpha) + 1),
                _ if beta < 0 => return None,
                _ => {}
            }
        }
        (first < end).then_some((first as u32, end as u32))
    }
}

/// The vertices in fixed point, `round(x · 2¹⁶)`; `None` outside the guard band.
fn snap(window: [DVec3; 3]) -> Option<[[i64; 2]; 3]> {
    let fix =
        |x: f64| (x.is_finite() && x.abs() <= GUARD_BAND).then(|| (x * ONE as f64).round() as i64);
    let mut out = [[0; 2]; 3];
    for (slot, p) in out.iter_mut().zip(window) {
        *slot = [fix(p.x)?, fix(p.y)?];
        if !p.z.is_finite() {
            return None;
        }
    }
    Some(out)
}

/// `⌈a / b⌉` for `b > 0`, exactly (`i128::div_ceil` is not stable).
fn ceil_div(a: i128, b: i128) -> i128 {
    -floor_div(-a, b)
}

/// `⌊a / b⌋` for `b > 0`, exactly: in 64 bits when both fit (a 128-bit
/// division is a call into the runtime, several times slower, and this
/// runs three times a row of every triangle).
fn floor_div(a: i128, b: i128) -> i128 {
    match (i64::try_from(a), i64::try_from(b)) {
        (Ok(a), Ok(b)) => i128::from(a.div_euclid(b)),
        _ => a.div_euclid(b),
    }
}

/// The columns `i0..i1` and rows `j0..j1` whose centres lie in the
/// triangle's bounding box, clamped to the viewport.
fn pixel_box(p: [[i64; 2]; 3], viewport: Viewport) -> Option<(u32, u32, u32, u32)> {
    let range = |axis: usize, n: u32| {
        let lo = p.iter().map(|q| q[axis]).min().expect("three vertices");
        let hi = p.iter().map(|q| q[axis]).max().expect("three vertices");
        // centre k * ONE + HALF lies in [lo, hi] for ceil((lo - HALF) / ONE) <= k <= floor((hi - HALF) / ONE)
        let first = ceil_div(i128::from(lo - HALF), i128::from(ONE)) as i64;
        let last = (hi - HALF).div_euclid(ONE);
        let clamp = |k: i64| k.clamp(0, n as i64) as u32;
        (clamp(first), clamp(last + 1))
    };
    let (i0, i1) = range(0, viewport.width);
    let (j0, j1) = range(1, viewport.height);
    (i0 < i1 && j0 < j1).then_some((i0, i1, j0, j1))
}
