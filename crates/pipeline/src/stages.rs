//! The stages of slides 24-30, in the order OpenGL runs them.

use barycentric::{Fragment, Scissor, rasterize_scissored};
use canvas::Raster;
use clipping::{ClipVertex, clip_triangle_for};
use glam::{DVec3, DVec4};
use rational::{Interpolation, TriangleVaryings};
use scenes::Viewport;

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
///    fragment shader makes the colour, or discards the fragment
///    (`None`); a colour is written with its depth.
///
/// Nothing is allocated per pixel. A frame buffer whose colour and depth
/// buffers differ in size (its fields are public) draws nothing.
pub fn draw<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    fragment_shader: impl FnMut([f32; N]) -> Option<P>,
) {
    draw_observed(
        framebuffer,
        interpolation,
        vertices,
        triangles,
        vertex_shader,
        fragment_shader,
        |_| {},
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

/// [`draw`], calling `observe` with what the pipeline holds at each
/// fragment it writes (after the depth test and the fragment shader).
pub fn draw_observed<V, P: Copy, const N: usize>(
    framebuffer: &mut Framebuffer<P>,
    interpolation: Interpolation,
    vertices: &[V],
    triangles: &[[usize; 3]],
    vertex_shader: impl Fn(&V) -> ClipVertex<N>,
    mut fragment_shader: impl FnMut([f32; N]) -> Option<P>,
    mut observe: impl FnMut(&Seen<N>),
) {
    let (viewport, scissor, row0) = (
        framebuffer.viewport,
        framebuffer.writable(),
        framebuffer.first_row,
    );
    let width = framebuffer.color.width() as usize;
    if (framebuffer.depth.width(), framebuffer.depth.height())
        != (framebuffer.color.width(), framebuffer.color.height())
    {
        return; // a colour and a depth buffer of two sizes: no pixel is both
    }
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
            rasterize_scissored(window, viewport, scissor, |f: Fragment| {
                // Window depth is clamped to the depth range [0, 1], as in OpenGL.
                let z_w = f.z_w.clamp(0.0, 1.0);
                // The pixel's place in both buffers (the scissor keeps it inside them).
                let at = (f.j - row0) as usize * width + f.i as usize;
                if z_w >= framebuffer.depth.pixels()[at] {
                    return; // the depth test "less" fails
                }
                let value = varyings.at(interpolation, f.weights);
                if let Some(colour) = fragment_shader(value) {
                    framebuffer.color.pixels_mut()[at] = colour;
                    framebuffer.depth.pixels_mut()[at] = z_w;
                    observe(&Seen {
                        triangle: t,
                        piece: k,
                        pieces,
                        clip: piece,
                        ndc: [n0, n1, n2],
                        window,
                        fragment: f,
                        varyings,
                        value,
                    });
                }
            });
        }
    }
}
