//! The comparison of slides 7-9 drawn with affine functions only.
//!
//! For each triangle of the `quad` scene:
//!
//! 1. project its vertices, `window = viewport(PM p / w)`;
//! 2. coverage: a pixel centre is inside when the three edge functions
//!    (affine in window coordinates) are all positive, or zero on a top or
//!    left edge;
//! 3. **wrong**: `u` and `v` as the affine functions of window coordinates
//!    that take the vertices' values at the projected vertices, evaluated
//!    incrementally along each row;
//! 4. **correct**: `u` and `v` as the affine functions of object
//!    coordinates on the triangle, evaluated at the object-space point seen
//!    through the pixel centre: unproject the centre at `z_n = -1` and
//!    `z_n = 1` with `(P M)⁻¹` and meet the triangle's plane (slides 19-21).
//!
//! This binary does not clip: a quad that reaches the near or far plane is
//! refused (the `clipping` crate handles it).
use crate::{
    AffineFunction2, AffineFunction3, eval_row, interpolant_2d, interpolant_on_triangle,
    seen_through,
};
use canvas::UvBuffer;
use glam::{DVec2, DVec3};
use scenes::{Interpolation, NeedsClipping, Scene};

/// What [`render`] holds at a pixel it writes (the pixel inspector shows
/// it): the triangle, the affine functions it evaluates, and the value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seen {
    /// Which triangle of the scene.
    pub triangle: usize,
    /// The pixel: column, row.
    pub at: (u32, u32),
    /// The triangle's vertices in window coordinates `(x_w, y_w)`.
    pub window: [DVec2; 3],
    /// Its vertices in object coordinates.
    pub object: [DVec3; 3],
    /// `(u, v)` at its vertices.
    pub uv: [DVec2; 3],
    /// `u` and `v` as affine functions of window `(x, y)` (the wrong way).
    pub in_window: [AffineFunction2; 2],
    /// `u` and `v` as affine functions of object `(x, y, z)` (the right way).
    pub in_object: [AffineFunction3; 2],
    /// `smooth`: the object point seen through the pixel centre.
    pub seen_point: Option<DVec3>,
    /// `(u, v)` written at the pixel.
    pub value: [f32; 2],
}

/// The texture coordinates seen at every pixel of `scene`, interpolated as
/// `mode` says; `None` where no triangle covers the pixel centre.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let vp = scene.viewport;
    let mut panel = UvBuffer::new(vp.width, vp.height, None);
    render_seen(scene, mode, |s| canvas::set_uv(&mut panel, written(s)))?;
    Ok(panel)
}

/// [`render`], handing `observe` what it holds at each pixel it writes.
pub fn render_seen(
    scene: &Scene,
    mode: Interpolation,
    mut observe: impl FnMut(&Seen),
) -> Result<(), NeedsClipping> {
    let object_from_ndc = crate::object_from_ndc(scene);
    let vp = scene.viewport;
    let mut row_u = vec![0.0; vp.width as usize];
    let mut row_v = vec![0.0; vp.width as usize];

    for (triangle, tri) in scene.triangles.iter().enumerate() {
        let object = tri.map(|k| scene.positions[k].as_dvec3());
        let uv = tri.map(|k| scene.tex_coords[k].as_dvec2());
        let window = scene.project_unclipped(*tri)?.map(|v| v.window.truncate());
        let us = uv.map(|t| t.x);
        let vs = uv.map(|t| t.y);

        // The wrong way: u, v affine in window coordinates.
        let (Some(u_window), Some(v_window)) =
            (interpolant_2d(window, us), interpolant_2d(window, vs))
        else {
            continue; // seen edge-on: the triangle covers no pixel centre
        };
        // The right way: u, v affine in object coordinates.
        let (Some(u_object), Some(v_object)) = (
            interpolant_on_triangle(object, us),
            interpolant_on_triangle(object, vs),
        ) else {
            continue;
        };
        let edges = Edges::new(window);
        let Some((i0, i1, j0, j1)) = pixel_box(window, vp.width, vp.height) else {
            continue;
        };

        for j in j0..j1 {
            let y = j as f64 + 0.5;
            let n = (i1 - i0) as usize;
            let start = DVec2::new(i0 as f64 + 0.5, y);
            eval_row(&u_window, start, &mut row_u[..n]);
            eval_row(&v_window, start, &mut row_v[..n]);
            for i in i0..i1 {
                let centre = DVec2::new(i as f64 + 0.5, y);
                if !edges.covers(centre) {
                    continue;
                }
                let k = (i - i0) as usize;
                let (seen_point, seen) = match mode {
                    Interpolation::NoPerspective => (None, Some(DVec2::new(row_u[k], row_v[k]))),
                    Interpolation::Smooth => {
                        let p = seen_through(object_from_ndc, object, vp.ndc(centre));
                        (p, p.map(|p| DVec2::new(u_object.eval(p), v_object.eval(p))))
                    }
                };
                if let Some(t) = seen {
                    observe(&Seen {
                        triangle,
                        at: (i, j),
                        window,
                        object,
                        uv,
                        in_window: [u_window, v_window],
                        in_object: [u_object, v_object],
                        seen_point,
                        value: t.as_vec2().to_array(),
                    });
                }
            }
        }
    }
    Ok(())
}

/// The three edge functions of a triangle in window coordinates, oriented
/// so that its inside is where all three are positive.
struct Edges {
    functions: [AffineFunction2; 3],
    top_left: [bool; 3],
}

impl Edges {
    fn new(window: [DVec2; 3]) -> Self {
        let [p0, mut p1, mut p2] = window;
        if AffineFunction2::edge(p0, p1).eval(p2) < 0.0 {
            std::mem::swap(&mut p1, &mut p2); // make it counter-clockwise
        }
        let directed = [(p1, p2), (p2, p0), (p0, p1)];
        Edges {
            functions: directed.map(|(p, q)| AffineFunction2::edge(p, q)),
            top_left: directed.map(|(p, q)| is_top_left(p, q)),
        }
    }

    /// Inside: every edge function positive, or zero on a top or left edge.
    fn covers(&self, centre: DVec2) -> bool {
        (0..3).all(|k| {
            let e = self.functions[k].eval(centre);
            e > 0.0 || (e == 0.0 && self.top_left[k])
        })
    }
}

/// The top-left rule for a counter-clockwise triangle with window `y` up:
/// a top edge is horizontal and runs right to left (the triangle is below
/// it); a left edge runs downward (the triangle is on its right).
fn is_top_left(p: DVec2, q: DVec2) -> bool {
    (p.y == q.y && q.x < p.x) || q.y < p.y
}

/// The pixels whose centres can lie in the triangle: its bounding box,
/// clamped to the viewport, as half-open column and row ranges.
fn pixel_box(window: [DVec2; 3], width: u32, height: u32) -> Option<(u32, u32, u32, u32)> {
    let lo = window[0].min(window[1]).min(window[2]);
    let hi = window[0].max(window[1]).max(window[2]);
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    // Centre i + 0.5 lies in [lo, hi] for ceil(lo - 0.5) <= i <= floor(hi - 0.5).
    let first = |x: f64, n: u32| (x - 0.5).ceil().clamp(0.0, n as f64) as u32;
    let end = |x: f64, n: u32| ((x - 0.5).floor() + 1.0).clamp(0.0, n as f64) as u32;
    let (i0, i1) = (first(lo.x, width), end(hi.x, width));
    let (j0, j1) = (first(lo.y, height), end(hi.y, height));
    (i0 < i1 && j0 < j1).then_some((i0, i1, j0, j1))
}

/// The two panels' labels: the wrong one, then the right one.
pub const LABELS: [&str; 2] = [
    "affine in window coordinates (wrong)",
    "affine in object coordinates (correct)",
];

/// Where a fragment was written, `(i, j)`, and the `(u, v)` it wrote.
pub fn written(s: &Seen) -> ((u32, u32), [f32; 2]) {
    (s.at, s.value)
}
