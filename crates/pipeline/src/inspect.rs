//! The pixel inspector: slides 18-30 at one pixel of `quad` or `floor`,
//! number by number, in both modes. Every value is the one the pipeline
//! computed while drawing the pixel ([`crate::draw`]'s observer), never
//! computed a second time.

use crate::drawing::{LABELS, draw_uv_observed};
use crate::{Framebuffer, Seen};
use rational::inspect::lines as uv_lines;
use scenes::comparison::Inspector;
use scenes::inspection::{Inspection, Line, Value, two_panels};
use scenes::{Interpolation, Scene, Viewport};
use std::convert::Infallible;

/// What both panels hold at one pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pixel {
    /// Column from the left, row from the bottom (`SCENES.md`).
    pub at: (u32, u32),
    /// The affine panel's fragment there (`None`: no triangle covers it).
    pub noperspective: Option<Seen<2>>,
    /// The correct panel's.
    pub smooth: Option<Seen<2>>,
}

/// What the pipeline holds at pixel `(i, j)` of `scene` drawn in `mode`:
/// the fragment written last there (the one the picture shows), or `None`.
pub fn seen(scene: &Scene, mode: Interpolation, at: (u32, u32)) -> Option<Seen<2>> {
    last_seen(scene.viewport, None, at, |fb, observe| {
        draw_uv_observed(fb, scene, mode, observe)
    })
}

/// The fragment `draw` writes last at pixel `(i, j)`: `draw` draws into a
/// frame buffer of `viewport`, cleared to `clear` and scissored to that
/// one pixel, handing what it holds at each fragment to the observer it
/// is given ([`crate::draw`]'s observer).
pub fn last_seen<P: Copy, const N: usize>(
    viewport: Viewport,
    clear: P,
    (i, j): (u32, u32),
    draw: impl FnOnce(&mut Framebuffer<P>, &mut dyn FnMut(&Seen<N>)),
) -> Option<Seen<N>> {
    let mut fb = Framebuffer::one_pixel(viewport, clear, (i, j));
    let mut last = None;
    draw(&mut fb, &mut |s| last = Some(*s));
    last
}

/// Both modes at pixel `at` of `scene`.
pub fn pixel(scene: &Scene, at: (u32, u32)) -> Pixel {
    Pixel {
        at,
        noperspective: seen(scene, Interpolation::NoPerspective, at),
        smooth: seen(scene, Interpolation::Smooth, at),
    }
}

pub use scenes::inspection::texel;

/// The stages' lines of one fragment: the triangle and its piece after
/// clipping, the piece's vertices in clip, NDC and window coordinates.
pub fn stage_lines<const N: usize>(s: &Seen<N>) -> Vec<Line> {
    let table = |rows: &[[f64; 3]]| Value::Table(rows.iter().map(|r| r.to_vec()).collect());
    let mut out = clipping::inspect::piece_lines(s.triangle, s.piece, s.pieces, &s.clip);
    out.extend([
        Line::new(
            "ndc",
            "NDC (x, y, z) = clip (x, y, z) / w",
            table(&s.ndc.map(|v| v.to_array())),
        ),
        Line::new(
            "window",
            "window (x, y, z)",
            table(&s.window.map(|v| v.to_array())),
        ),
    ]);
    out
}

/// The lines of one fragment of `quad` or `floor`: [`stage_lines`], then
/// the interpolation's ([`rational::inspect::lines`]).
pub fn lines(mode: Interpolation, s: &Seen<2>, texels: (u32, u32)) -> Vec<Line> {
    let mut out = stage_lines(s);
    let (weights, value) = (s.fragment.weights, s.value);
    out.extend(uv_lines(mode, &s.varyings, weights, value, texels));
    out
}

/// `quad` or `floor` drawn whole, each fragment it writes handed to
/// `observe` ([`draw_uv_observed`]).
pub fn render_seen(
    scene: &Scene,
    mode: Interpolation,
    observe: &mut dyn FnMut(&Seen<2>),
) -> Result<(), scenes::NeedsClipping> {
    let mut fb = Framebuffer::new(scene.viewport, None);
    draw_uv_observed(&mut fb, scene, mode, observe);
    Ok(())
}

/// The binary's pixel inspector: [`render_seen`]'s fragment at the pixel,
/// laid out by [`lines`] (the viewer's, [`inspection`], draws the one
/// pixel alone: the same fragment).
pub const INSPECTOR: Inspector<Seen<2>> = Inspector::new(render_seen, lines, |s| {
    ((s.fragment.i, s.fragment.j), s.value)
});

/// Both panels at pixel `at` as `cargo run -p pipeline -- --inspect X,Y`
/// prints them (`texels`: the texture's size), without the colour lines.
pub fn inspection(scene: &Scene, texels: (u32, u32), at: (u32, u32)) -> Inspection {
    let titles = LABELS;
    let covered = |mode| {
        Ok::<_, Infallible>(seen(scene, mode, at).map(|s| (lines(mode, &s, texels), s.value)))
    };
    let Ok(inspection) = two_panels(at, titles, texels, covered);
    inspection
}
