//! The stages of slides 24-30, in the order OpenGL runs them.

use barycentric::{Fragment, Scissor, barycentric_functions, rasterize_scissored};
use canvas::Raster;
use clipping::{ClipVertex, clip_triangle_for};
use glam::{DVec3, DVec4};
use rational::{Interpolation, TriangleVaryings};
use scenes::Viewport;
use scenes::inspection::Observer;

pub use crate::lanes::LaneShader;

/// The frame buffer: a colour per pixel and a depth per pixel, of the
/// whole window or of a band of its rows ([`Framebuffer::band`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Framebuffer<P> {
    /// The colour buffer: its row `j` is the window's row `first_row + j`.
    pub color: Raster<P>,
    /// The z-buffer of window depths `z_w`, cleared to 1 (the far plane).
    pub depth: Raster<f64>,
    /// `glScissor`: [`draw`] writes only the pixels inside it (at first
    /// every pixel the buffers hold).
    pub scissor: Scissor,
    /// The window the buffers' pixels belong to (`glViewport`'s size):
    /// the window coordinates [`draw`] places triangles at.
    pub viewport: Viewport,
    /// The window row that is the buffers' row 0 (0 but for a band).
    pub first_row: u32,
}

impl<P: Copy> Framebuffer<P> {
    /// A frame buffer cleared to `clear` and depth 1.
    pub fn new(viewport: Viewport, clear: P) -> Self {
        Self::band(viewport, 0..viewport.height, clear)
    }

    /// A frame buffer holding only the window's rows `rows` (bottom row
    /// first; cut to the window), cleared: drawn into, it gets the very
    /// pixels those rows get in a whole frame buffer, so bands drawn on
    /// several cores make the same frame ([`crate::live::banded`]).
    pub fn band(viewport: Viewport, rows: std::ops::Range<u32>, clear: P) -> Self {
        let end = rows.end.min(viewport.height);
        let first_row = rows.start.min(end);
        Framebuffer {
            color: Raster::new(viewport.width, end - first_row, clear),
            depth: Raster::new(viewport.width, end - first_row, 1.0),
            scissor: Scissor {
                x: 0,
                y: first_row,
                width: viewport.width,
                height: end - first_row,
            },
            viewport,
            first_row,
        }
    }

    /// [`Framebuffer::band`], made in the memory of `self` (a band of an
    /// earlier frame: [`crate::live::banded`] keeps them).
    pub fn into_band(mut self, viewport: Viewport, rows: std::ops::Range<u32>, clear: P) -> Self {
        let end = rows.end.min(viewport.height);
        let first_row = rows.start.min(end);
        self.color.refill(viewport.width, end - first_row, clear);
        self.depth.refill(viewport.width, end - first_row, 1.0);
        self.scissor = Scissor {
            x: 0,
            y: first_row,
            width: viewport.width,
            height: end - first_row,
        };
        self.viewport = viewport;
        self.first_row = first_row;
        self
    }

    /// A whole frame buffer, cleared, whose scissor rectangle is the one
    /// pixel `(i, j)`: that pixel drawn as a whole frame draws it (the
    /// pixel inspector's).
    pub fn one_pixel(viewport: Viewport, clear: P, (i, j): (u32, u32)) -> Self {
        let mut fb = Self::new(viewport, clear);
        fb.scissor = Scissor {
            x: i,
            y: j,
            width: 1,
            height: 1,
        };
        fb
    }

    /// The scissor rectangle cut to the rows the buffers hold: the pixels
    /// [`draw`] may write.
    pub fn writable(&self) -> Scissor {
        let (x0, y0) = (self.scissor.x, self.scissor.y.max(self.first_row));
        let width = self.color.width().min(self.depth.width());
        let height = self.color.height().min(self.depth.height());
        let x1 = (self.scissor.x.saturating_add(self.scissor.width)).min(width);
        let y1 = (self.scissor.y.saturating_add(self.scissor.height))
            .min(self.first_row.saturating_add(height));
        Scissor {
            x: x0.min(x1),
            y: y0.min(y1),
            width: x1.saturating_sub(x0),
            height: y1.saturating_sub(y0),
        }
    }

    /// Whether the colour and depth buffers are of one size (else [`draw`]
    /// draws nothing: no pixel is in both).
    pub(crate) fn same_size(&self) -> bool {
        (self.depth.width(), self.depth.height()) == (self.color.width(), self.color.height())
    }

    /// `glClear`: every colour to `clear`, every depth to 1.
    pub fn clear(&mut self, clear: P) {
        self.color.fill(clear);
        self.depth.fill(1.0);
    }
}

/// The divide (slide 26): `(x_n, y_n, z_n) = (x_c, y_c, z_c) / w_c`.
/// `None` unless `w_c > 0`: after clipping that holds everywhere but at
/// the eye itself.
pub fn divide(clip: DVec4) -> Option<DVec3> {
    (clip.w > 0.0).then(|| clip.truncate() / clip.w)
}

/// Draws triangles through the pipeline into `framebuffer`:
///
/// 1. `vertex_shader` gives each vertex its clip coordinates and `N`
///    varyings (once per vertex, shared by the triangles that use it);
/// 2. each triangle is clipped in clip space ([`clip_triangle_for`]); a
///    new vertex gets `smooth` varyings by linear interpolation there, and
///    `noperspective` ones linear in window coordinates, as OpenGL does;
/// 3. each piece (the fan of the clipped polygon) gets its internal
///    variables `v/w` and `1/w` ([`TriangleVaryings`]);
/// 4. the divide ([`divide`]) and the viewport give window coordinates;
/// 5. the rasterizer visits each covered pixel inside the frame buffer's
///    scissor rectangle with its window weights and `z_w`
///    ([`rasterize_scissored`]);
/// 6. the depth test: the pixel is drawn only if `z_w` (clamped to the
///    depth range `[0, 1]`) is less than the z-buffer's value;
/// 7. the varyings are interpolated (`smooth` or `noperspective`) and the
///    fragment shader makes the colour from them ([`FragmentInput`]: the
///    varyings, and on request their derivatives across the pixel's 2 x 2
///    quad), or discards the fragment (`None`); a colour is written with
///    its depth, and `observe`, if given, is handed what the pipeline
///    holds there ([`Seen`]: the pixel inspector's source).
///
/// Without an observer, steps 5 to 7 run [`barycentric::LANES`] pixels of
/// a row at a time (`pipeline`'s lanes), as hardware does; with one, a pixel at a time
/// ([`draw_scalar`]). Both write the same pixels with the same bits, and
/// the fragment shader is called for the same pixels in the same order.
///
/// Nothing is allocated per pixel. A frame buffer whose colour and depth
/// buffers differ in size (its fields are public) draws nothing.
pub fn draw<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: impl FnMut(&FragmentInput<N>) -> Option<P>,
    observe: Option<Observer<'_, Seen<N>>>,
) {
    let shaders = (vertex_shader, crate::lanes::EachFragment(fragment_shader));
    let (fb, mode) = (framebuffer, interpolation);
    match observe {
        None => crate::lanes::stages::<_, _, N, false>(fb, mode, vertices, triangles, shaders),
        Some(observe) => {
            let shaders = (shaders.0, shaders.1.0);
            stages(fb, mode, vertices, triangles, shaders, observe)
        }
    }
}

/// [`draw`] with a fragment shader of the varyings alone that runs
/// [`barycentric::LANES`] fragments at once in a vector's lanes, as a
/// GPU runs its shaders ([`LaneShader`]); what [`draw`] draws with
/// [`LaneShader::one`], bit for bit.
pub fn draw_lanes<V, const N: usize, F: LaneShader<N>>(
    framebuffer: &mut Framebuffer<F::Output>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: &F,
) {
    let shaders = (vertex_shader, crate::lanes::InLanes(fragment_shader));
    crate::lanes::stages::<_, _, N, false>(
        framebuffer,
        interpolation,
        vertices,
        triangles,
        shaders,
    );
}

/// [`draw`] without an observer, for a fragment shader that takes
/// `dFdx` and `dFdy` ([`FragmentInput::dfdx`], [`FragmentInput::dfdy`])
/// at every fragment, as the mipmap's level of detail does: they are
/// worked out [`barycentric::LANES`] pixels at a time before the shader
/// runs, with the same bits as the closed form a pixel at a time.
pub fn draw_with_derivatives<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: impl FnMut(&FragmentInput<N>) -> Option<P>,
) {
    let shaders = (vertex_shader, crate::lanes::EachFragment(fragment_shader));
    crate::lanes::stages::<_, _, N, true>(framebuffer, interpolation, vertices, triangles, shaders);
}

/// [`draw`] a pixel at a time, observing nothing: the lecture's
/// reference, which the lanes are held to.
pub fn draw_scalar<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: impl FnMut(&FragmentInput<N>) -> Option<P>,
) {
    let shaders = (vertex_shader, fragment_shader);
    stages(
        framebuffer,
        interpolation,
        vertices,
        triangles,
        shaders,
        |_| {},
    );
}

/// One piece of a clipped triangle, set up for the rasterizer: steps 1
/// to 4 of [`draw`] done.
pub(crate) struct Piece<const N: usize> {
    /// Which triangle of the list.
    pub(crate) triangle: usize,
    /// Which piece of its fan, and how many there are.
    pub(crate) piece: (usize, usize),
    /// Its clip-space vertices.
    pub(crate) clip: [ClipVertex<N>; 3],
    /// Their normalized device coordinates.
    pub(crate) ndc: [DVec3; 3],
    /// Their window coordinates.
    pub(crate) window: [DVec3; 3],
    /// The varyings with their `v/w` and `1/w`.
    pub(crate) varyings: TriangleVaryings<N>,
    /// The interpolants' steps, for the derivatives.
    pub(crate) steps: Steps<N>,
}

/// Steps 1 to 4 of [`draw`] in `viewport`: each piece of each triangle
/// that can be rasterized, in order.
pub(crate) fn pieces<V, const N: usize>(
    viewport: Viewport,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    mut visit: impl FnMut(&Piece<N>),
) {
    let shaded: Vec<ClipVertex<N>> = vertices.iter().map(vertex_shader).collect();
    for (t, tri) in triangles.iter().enumerate() {
        let (Some(&a), Some(&b), Some(&c)) =
            (shaded.get(tri[0]), shaded.get(tri[1]), shaded.get(tri[2]))
        else {
            continue; // an index past the end names no vertex
        };
        let polygon = clip_triangle_for([a, b, c], interpolation);
        let pieces = polygon.fan().count();
        for (k, piece) in polygon.fan().enumerate() {
            let (Some(n0), Some(n1), Some(n2)) = (
                divide(piece[0].clip),
                divide(piece[1].clip),
                divide(piece[2].clip),
            ) else {
                continue;
            };
            let Some(varyings) =
                TriangleVaryings::new(piece.map(|v| v.varyings), piece.map(|v| v.clip.w))
            else {
                continue;
            };
            let window = [n0, n1, n2].map(|n| viewport.window(n));
            let Some(lambda) = barycentric_functions(window.map(|p| p.truncate())) else {
                continue; // degenerate in the window: the rasterizer draws nothing
            };
            let steps = Steps::new(
                &varyings,
                interpolation,
                [lambda.map(|l| l.a), lambda.map(|l| l.b)],
            );
            visit(&Piece {
                triangle: t,
                piece: (k, pieces),
                clip: piece,
                ndc: [n0, n1, n2],
                window,
                varyings,
                steps,
            });
        }
    }
}

/// [`draw`]'s stages a pixel at a time, `observe` handed each fragment
/// written.
fn stages<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    (vertex_shader, mut fragment_shader): (
        impl Fn(&V) -> ClipVertex<N>,
        impl FnMut(&FragmentInput<N>) -> Option<P>,
    ),
    mut observe: impl FnMut(&Seen<N>),
) {
    let (viewport, scissor, row0) = (
        framebuffer.viewport,
        framebuffer.writable(),
        framebuffer.first_row,
    );
    if !framebuffer.same_size() {
        return; // a colour and a depth buffer of two sizes: no pixel is both
    }
    let width = framebuffer.color.width() as usize;
    let (color, depth) = (&mut framebuffer.color, &mut framebuffer.depth);
    pieces(
        viewport,
        interpolation,
        vertices,
        triangles,
        vertex_shader,
        |p| {
            let varyings = p.varyings;
            rasterize_scissored(p.window, viewport, scissor, |f: Fragment| {
                // Window depth is clamped to the depth range [0, 1], as in OpenGL.
                let z_w = f.z_w.clamp(0.0, 1.0);
                // The pixel's place in both buffers (the scissor keeps it inside them).
                let at = (f.j - row0) as usize * width + f.i as usize;
                if z_w >= depth.pixels()[at] {
                    return; // the depth test "less" fails
                }
                let input = FragmentInput::new(varyings.at(interpolation, f.weights), f, &p.steps);
                if let Some(colour) = fragment_shader(&input) {
                    color.pixels_mut()[at] = colour;
                    depth.pixels_mut()[at] = z_w;
                    observe(&Seen {
                        triangle: p.triangle,
                        piece: p.piece.0,
                        pieces: p.piece.1,
                        clip: p.clip,
                        ndc: p.ndc,
                        window: p.window,
                        fragment: f,
                        varyings,
                        value: input.value,
                    });
                }
            });
        },
    );
}

/// What the pipeline holds at a fragment it writes: every stage's values,
/// as [`draw`] computes them (the pixel inspector shows them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seen<const N: usize> {
    /// Which triangle of the list.
    pub triangle: usize,
    /// Which piece of its clipped polygon's fan, from 0.
    pub piece: usize,
    /// How many pieces clipping made of it.
    pub pieces: usize,
    /// The piece's vertices after clipping: clip coordinates and varyings.
    pub clip: [ClipVertex<N>; 3],
    /// Their normalized device coordinates, `clip.xyz / clip.w`.
    pub ndc: [DVec3; 3],
    /// Their window coordinates.
    pub window: [DVec3; 3],
    /// The pixel, its window weights and `z_w`.
    pub fragment: Fragment,
    /// The piece's varyings with their `v/w` and `1/w`.
    pub varyings: TriangleVaryings<N>,
    /// The varyings interpolated at the pixel, as the fragment shader got them.
    pub value: [f32; N],
}

/// What a fragment shader is given: the interpolated varyings, and, on
/// request, their derivatives across the pixel's 2 x 2 quad, as a GPU
/// takes them.
///
/// A GPU shades pixels in 2 x 2 quads whose lower left pixel has even
/// `i` and `j`, and a derivative is a difference within the quad: `∂v/∂x
/// ≈ v(i | 1, j) - v(i & !1, j)`, the same for both pixels of a quad's
/// row, and `∂v/∂y` the same up a quad's column. Where the quad's other
/// pixel is not covered, the GPU shades it anyway as a *helper pixel*:
/// the same triangle's interpolants, evaluated at a centre outside it.
///
/// Here that difference is taken in closed form from this triangle's
/// interpolants. `noperspective`: `v` is affine in window coordinates, so
/// the difference is its constant step `∂v/∂x`. `smooth`: `v = P/Q` with
/// `P = v/w` and `Q = 1/w` both affine (slide 29), each stepping by `dP`
/// and `dQ` per pixel, so the step from here to the next pixel is
/// `(P + dP)/(Q + dQ) - P/Q = (dP - v dQ) / (Q + dQ)`, and from the pixel
/// before, `(dP - v dQ) / (Q - dQ)`: one divide for all the varyings.
/// In both modes the other pixel's value `v ± step` is then rounded to
/// `f32`, as a helper pixel holds it, and the derivative is the
/// difference of the two `f32` values: never smaller than a unit in `v`'s
/// last place unless zero (a raw step as small as `1e-20` squares to an
/// `f32` subnormal in the level of detail, which made the mipmapped
/// floor 1.6 times slower).
#[derive(Clone, Copy, Debug)]
pub struct FragmentInput<'a, const N: usize> {
    /// The varyings interpolated at the pixel centre.
    pub value: [f32; N],
    /// The pixel `(i, j)`, its window weights and `z_w`.
    pub fragment: Fragment,
    steps: &'a Steps<N>,
    /// `[dFdx, dFdy]`, where the lanes worked them out already.
    derivatives: Option<[[f32; N]; 2]>,
}

/// A piece's interpolants, stepped one pixel across (`[0]`) and up
/// (`[1]`): `noperspective`, `dv`; `smooth`, `dQ = d(1/w)` and `dP =
/// d(v/w)`, with the three vertices' `1/w` to make `Q` at a pixel.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Steps<const N: usize> {
    pub(crate) interpolation: Interpolation,
    pub(crate) inv_w: [f64; 3],
    pub(crate) d_inv_w: [f64; 2],
    pub(crate) d: [[f64; N]; 2],
}

impl<const N: usize> Steps<N> {
    /// The steps of `varyings` for window weights whose gradients are
    /// `gradient` (`∂λ_k/∂x`, `∂λ_k/∂y`).
    fn new(
        varyings: &TriangleVaryings<N>,
        interpolation: Interpolation,
        gradient: [[f64; 3]; 2],
    ) -> Self {
        let internal = varyings.internal();
        let inv_w = internal.map(|v| v.inv_w);
        let step = |g: [f64; 3], value: &dyn Fn(usize) -> f64| {
            (0..3).map(|k| g[k] * value(k)).sum::<f64>()
        };
        let d = gradient.map(|g| {
            std::array::from_fn(|n| match interpolation {
                Interpolation::NoPerspective => step(g, &|k| varyings.vertices()[k][n]),
                Interpolation::Smooth => step(g, &|k| internal[k].v_over_w[n]),
            })
        });
        Steps {
            interpolation,
            inv_w,
            d_inv_w: gradient.map(|g| step(g, &|k| inv_w[k])),
            d,
        }
    }
}

impl<'a, const N: usize> FragmentInput<'a, N> {
    /// The input of a fragment whose varyings are `value`.
    #[inline(always)]
    pub(crate) fn new(value: [f32; N], fragment: Fragment, steps: &'a Steps<N>) -> Self {
        FragmentInput {
            value,
            fragment,
            steps,
            derivatives: None,
        }
    }

    /// [`FragmentInput::new`], with the derivatives `[dFdx, dFdy]`
    /// already worked out (by the lanes).
    #[inline(always)]
    pub(crate) fn with_derivatives(
        value: [f32; N],
        fragment: Fragment,
        steps: &'a Steps<N>,
        derivatives: Option<[[f32; N]; 2]>,
    ) -> Self {
        FragmentInput {
            value,
            fragment,
            steps,
            derivatives,
        }
    }

    /// `∂v/∂x` across the quad (`dFdxFine`): `v(i + 1) - v(i)` at an even
    /// column `i`, `v(i) - v(i - 1)` at an odd one, each varying `v`.
    pub fn dfdx(&self) -> [f32; N] {
        match self.derivatives {
            Some([dx, _]) => dx,
            None => self.across(0, self.fragment.i),
        }
    }

    /// `∂v/∂y` up the quad (`dFdyFine`): `v(j + 1) - v(j)` at an even
    /// row `j`, `v(j) - v(j - 1)` at an odd one.
    pub fn dfdy(&self) -> [f32; N] {
        match self.derivatives {
            Some([_, dy]) => dy,
            None => self.across(1, self.fragment.j),
        }
    }

    /// The difference to the quad's other pixel along axis `axis` (0: x,
    /// 1: y), `k` this pixel's column or row.
    #[inline]
    fn across(&self, axis: usize, k: u32) -> [f32; N] {
        let d = self.steps.d[axis];
        // The quad's other pixel: after this one at an even k, before it at an odd one.
        let after = k.is_multiple_of(2);
        let step: [f64; N] = match self.steps.interpolation {
            Interpolation::NoPerspective => d,
            Interpolation::Smooth => {
                let (w, inv_w) = (self.fragment.weights, self.steps.inv_w);
                let q = w[0] * inv_w[0] + w[1] * inv_w[1] + w[2] * inv_w[2];
                let dq = self.steps.d_inv_w[axis];
                let r = 1.0 / if after { q + dq } else { q - dq };
                std::array::from_fn(|n| (d[n] - self.value[n] as f64 * dq) * r)
            }
        };
        std::array::from_fn(|n| {
            // The other pixel's value as an f32, as a GPU's helper holds it,
            // and the difference of the two f32 values.
            let v = self.value[n];
            if after {
                (v as f64 + step[n]) as f32 - v
            } else {
                v - (v as f64 - step[n]) as f32
            }
        })
    }
}
