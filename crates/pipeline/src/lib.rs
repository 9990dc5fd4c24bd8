//! # pipeline: the varying-variable pipeline, assembled (slides 24-30)
//!
//! *Floor 5. Assembles `clipping`, `rational` and `barycentric`; `normals` and `cubemap` draw through it.*
//!
//! The earlier crates each taught one step; here they run in OpenGL's
//! order, as one function, [`draw`]:
//!
//! | step | slide | where |
//! | --- | --- | --- |
//! | vertex shader: clip coordinates and varyings per vertex | 24 | a closure you pass |
//! | clipping in clip space; new vertices' varyings interpolated linearly there | 24 | [`clipping::clip_triangle`] |
//! | `v/w` per varying and `1/w` per vertex | 25 | [`rational::TriangleVaryings`] |
//! | the divide, `x_n = x_c / w_c` | 26 | [`divide`] |
//! | the viewport: window coordinates place the triangle | 27 | [`scenes::Viewport::window`] |
//! | per pixel, `z_w`, `v/w` and `1/w` interpolated linearly | 28 | [`barycentric::rasterize`] |
//! | the scissor test (`glScissor`): only pixels in a rectangle | | [`Framebuffer::scissor`], [`barycentric::rasterize_scissored`] |
//! | the z-buffer test on `z_w` ("less", cleared to 1) | 28 | [`Framebuffer`] |
//! | `v = (v/w) / (1/w)` | 29 | [`rational::smooth`] |
//! | the fragment shader: varyings to a colour, or discard | 30 | a closure you pass |
//!
//! Everything is generic over the number of varyings `N`; nothing is
//! allocated per pixel; and because every fragment passes the depth test
//! only when it is nearer than what is already there, the picture does not
//! depend on the order the triangles are drawn in (when their depths
//! differ). The scissor rectangle lets passes share a frame buffer: the
//! viewer (`lectures/viewer`) draws its split view as an affine pass on
//! the left half and a correct pass on the right, bit for bit the two
//! panels.
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! ## The figure
//!
//! `cargo run -p pipeline -- --scene quad|floor` draws a scene through
//! [`draw`] with two shaders as short as the slides' ([`demo`]), and walks
//! the stages: eye space seen from above, with the sides of the view
//! volume, the triangles (grey) and the part clipping keeps (coloured); the
//! clipped pieces in normalized device coordinates; the pixels each piece
//! covers in the window; and the final `noperspective` and `smooth` panels.
//!
//! ## One pixel, inspected
//!
//! `cargo run -p pipeline -- --inspect 256,256` prints what the pipeline
//! held at the centre pixel of the default quad ([`inspect`]; `--json`
//! for a program). Its window weights are `λ = (0.352561, 0.645259,
//! 0.002180)`; `noperspective` blends the vertices' `(u, v)` with them
//! and gets `(0.645259, 0.647439)`. `smooth` blends `1/w` at the vertices,
//! `(0.468609, 0.258664, 0.258664)`, into `1/w = 0.332682`, and `(u/w,
//! v/w)` into `(0.166905, 0.167469)`; their quotient is `(u, v) =
//! (0.501695, 0.503390)`: almost the middle of the checkerboard, where the
//! eye looks. The affine answer is 0.2 of the board away, 1.6 checks:
//! that is the bend of slides 7-9 at this pixel (slides 28-29).
//!
//! ```
//! use scenes::Interpolation::{NoPerspective, Smooth};
//! let quad = scenes::Quad::default().scene();
//! let smooth = pipeline::inspect::seen(&quad, Smooth, (256, 256)).unwrap();
//! let affine = pipeline::inspect::seen(&quad, NoPerspective, (256, 256)).unwrap();
//! let near = |a: [f32; 2], b: [f32; 2]| (a[0] - b[0]).abs() < 1e-6 && (a[1] - b[1]).abs() < 1e-6;
//! assert!(near(smooth.value, [0.501695, 0.503390]));
//! assert!(near(affine.value, [0.645259, 0.647439]));
//! ```
//!
//! ## Derivatives across the quad (`dFdx`, `dFdy`)
//!
//! A mipmap needs to know how far `(u, v)` moves from one pixel to the
//! next, and a GPU answers it from its 2 x 2 quads of pixels: the
//! fragment shader's `dFdx(v)` is the difference of `v` between the two
//! pixels of the quad's row, `dFdy(v)` between the two of its column.
//! Where the quad's other pixel lies outside the triangle, the GPU shades
//! it anyway as a *helper pixel*, with the triangle's own interpolants,
//! and throws its colour away. [`draw`] gives every fragment shader a
//! [`FragmentInput`] that does the same when asked (`dfdx`, `dfdy`): `noperspective`
//! steps by a constant, `smooth` by `(dP - v dQ) / (Q ± dQ)` with `P =
//! v/w`, `Q = 1/w` and their constant steps `dP`, `dQ` (slide 29: the
//! step of a perspective-correct varying changes from pixel to pixel).
//! `tests/derivatives.rs` holds every pixel of three scenes to the quad's
//! difference of the triangle's own values, at helper pixels too.
//!
//! ## Four pixels a step: how real hardware does it
//!
//! The stages above read as a loop over pixels, and [`draw_scalar`] is
//! that loop: one pixel, its weights, its depth test, its varyings, its
//! shader, then the next. No GPU and no fast software rasterizer works
//! like that. They take neighbouring pixels together and do each
//! operation once for all of them: a GPU in 2 x 2 quads and warps of 32
//! or 64, Mesa's llvmpipe eight lanes a step in AVX2. [`draw`] does the
//! same wherever nothing observes the pixels ([`lanes`]):
//!
//! | a pixel at a time ([`draw_scalar`]) | four at a time ([`draw`]) |
//! | --- | --- |
//! | `λ = λ(first) + k a` for the `k`-th pixel of the span | the same for `k, k+1, k+2, k+3` in one [`barycentric::Lane`] (`fearless_simd::f64x4`) ([`barycentric::rasterize_lanes`]) |
//! | `z_w`, clamped, against the z-buffer | four depths, one compare, a bit per lane |
//! | `1/w = Σ λ_k / w_k`, its reciprocal, `v = (Σ λ_k v_k/w_k) · w` | the same sums across the lanes ([`rational::TriangleVaryings::at_lanes`]) |
//! | the fragment shader | one pixel at a time for the lanes that passed; or, written for lanes ([`LaneShader`], [`draw_lanes`]), once for all four |
//!
//! The rasterizer plugs each pixel in on its own (slide 12's step taken
//! `k` at once) rather than adding `a` pixel after pixel: a running sum
//! makes every pixel wait for the one before it, and it is what stops a
//! row from being made in lanes. Every lane then does its pixel's
//! arithmetic in the reference's order, so the two paths write the same
//! bits; `tests/lanes.rs` (at the workspace's root) holds them to it on
//! random triangles, in every scene and on any number of threads. On
//! x86-64 the lanes are compiled for each width of register the processor
//! may have, SSE2's 128 bits as the baseline and AVX2's 256, and the
//! processor picks (the same operations, so the same bits;
//! [`canvas::widest`]).
//! A fragment shader can run in the lanes too, as a GPU runs every
//! shader: a [`LaneShader`] is written twice, once for one fragment (the
//! lecture's, what [`draw`] calls) and once for four, each step one vector
//! operation, and [`draw_lanes`] draws with the second. The mirror's
//! bounce is one (the `reflection` crate's `lanes` module): its square
//! root and divide for four fragments at once made the mirror's frame
//! 24% faster (BENCHMARKS.md, issue 30). A shader as light as the sky's choice of
//! face gains nothing: taking its four answers out of the lanes costs
//! what the lanes save. What a GPU adds beyond this: `f32` throughout
//! (twice the lanes a register), and fixed-function units for the
//! texture reads and the depth test.
//!
//! [`live`] is the same drawing for a window, frame after frame: the
//! texture read through a filter, several scissored passes into one frame
//! buffer, in bands of rows on every core ([`live::banded`]: each band a
//! [`Framebuffer::band`] of the window's rows, the same pixels as the
//! whole); the viewer draws every scene through it. Its heat map needs
//! both modes at every pixel; [`both::draw_both`] draws them from one
//! rasterization, the stages they share done once.
//!
//! This crate has no exercises of its own: it is the assembly of the
//! earlier crates' exercises. With their `exercise` features on, it runs
//! on your functions.

pub mod both;
pub mod demo;
mod drawing;
mod heat;
pub mod inspect;
pub mod lanes;
pub mod live;
mod stages;
mod stages_figure;

pub use barycentric::Scissor;
pub use stages::{
    FragmentInput, Framebuffer, LaneShader, Seen, divide, draw, draw_lanes, draw_scalar,
    draw_with_derivatives,
};
