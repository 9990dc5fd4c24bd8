//! The affine panel is GLSL's `noperspective`: linear in window
//! coordinates, also at the vertices clipping makes (SCENES.md; the GL
//! core specification's "Clipping Shader Outputs", section 13.5.1 of GL
//! 4.5). Where every vertex lies in front of the eye,
//! clipping only cuts the picture at the view volume, so the pipeline's
//! affine panel, which clips, must equal (a) the `affine` crate's, which
//! never clips, and (b) a reference written here from SCENES.md alone:
//! the quad projected in f64 and its texture coordinates blended with 2D
//! window barycentric weights at each pixel centre.

use canvas::{UvBuffer, uv_rgb16};
use glam::DVec2;
use scenes::Interpolation;
use scenes::Quad;

#[path = "reference/sweep.rs"]
mod sweep;

/// Quads that cross the sides of the view volume (and the sweep's, some
/// of which do): the tall narrow window, a close wide one, a
/// narrow field of view.
fn clipped_quads() -> Vec<Quad> {
    let q = Quad::default();
    let mut quads = vec![
        Quad {
            width: 256,
            height: 400,
            tilt_deg: 70.0,
            ..q
        },
        Quad {
            width: 320,
            height: 180,
            tilt_deg: 40.0,
            distance: 1.2,
            ..q
        },
        Quad {
            width: 200,
            height: 200,
            tilt_deg: -65.0,
            fov_deg: 25.0,
            ..q
        },
    ];
    quads.extend(sweep::quads());
    quads
}

/// SCENES.md's projection, model matrix and viewport, in f64: the window
/// position of object point `(x, y, 0)` of the quad.
fn window(q: &Quad, x: f64, y: f64) -> DVec2 {
    let (s, c) = (q.tilt_deg as f64).to_radians().sin_cos();
    // M = translation(0, 0, -distance) * rotation_x(-tilt)
    let eye = [x, c * y, -s * y - q.distance as f64];
    let f = 1.0 / ((q.fov_deg as f64).to_radians() / 2.0).tan();
    let a = q.width as f64 / q.height as f64;
    let w_c = -eye[2];
    let (x_n, y_n) = (f / a * eye[0] / w_c, f * eye[1] / w_c);
    DVec2::new(
        (x_n + 1.0) * q.width as f64 / 2.0,
        (y_n + 1.0) * q.height as f64 / 2.0,
    )
}

/// The `noperspective` uv at pixel `(i, j)`: `None` where no triangle
/// covers its centre, or where the centre lies within `1e-9` of an edge
/// (a tie the top-left rule decides, left out).
fn reference(q: &Quad, i: u32, j: u32) -> Option<Option<DVec2>> {
    let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let p = corners.map(|(x, y)| window(q, x, y));
    let t = corners.map(|(x, y)| DVec2::new((x + 1.0) / 2.0, (y + 1.0) / 2.0));
    let centre = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
    for tri in [[0, 1, 2], [0, 2, 3]] {
        let [a, b, c] = tri.map(|k| p[k]);
        let area = (b - a).perp_dot(c - a);
        let l = [
            (c - b).perp_dot(centre - b) / area,
            (a - c).perp_dot(centre - c) / area,
            (b - a).perp_dot(centre - a) / area,
        ];
        if l.iter().any(|x| x.abs() < 1e-9) {
            return None;
        }
        if l.iter().all(|&x| x > 0.0) {
            return Some(Some(l[0] * t[tri[0]] + l[1] * t[tri[1]] + l[2] * t[tri[2]]));
        }
    }
    Some(None)
}

/// Pixels of the quad's affine panel that some quad in `clipped_quads`
/// gets wrong, against `want`: (covered, coverage mismatches, largest
/// difference in 1/65535).
fn against(
    q: &Quad,
    got: &UvBuffer,
    want: impl Fn(u32, u32) -> Option<Option<DVec2>>,
) -> (usize, usize, i32) {
    let (mut covered, mut mismatched, mut units) = (0, 0, 0);
    for j in 0..q.height {
        for i in 0..q.width {
            let Some(want) = want(i, j) else { continue };
            match (got.get(i, j), want) {
                (Some(g), Some(w)) => {
                    covered += 1;
                    let (g, w) = (uv_rgb16(g), uv_rgb16(w.as_vec2()));
                    for k in 0..2 {
                        units = units.max((g[k] as i32 - w[k] as i32).abs());
                    }
                }
                (None, None) => {}
                _ => mismatched += 1,
            }
        }
    }
    (covered, mismatched, units)
}

#[test]
fn clipping_does_not_change_the_pipelines_affine_panel() {
    for q in clipped_quads() {
        let scene = q.scene();
        let piped = pipeline::demo::render(&scene, Interpolation::NoPerspective).unwrap();
        let unclipped = affine::demo::render(&scene, Interpolation::NoPerspective).unwrap();
        let (covered, mismatched, units) = against(&q, &piped, |i, j| {
            Some(unclipped.get(i, j).map(|uv| uv.as_dvec2()))
        });
        assert!(covered > 500, "{q:?}: only {covered} pixels");
        assert_eq!(
            mismatched, 0,
            "{q:?}: pipeline and affine cover different pixels"
        );
        assert!(
            units <= 1,
            "{q:?}: pipeline and affine differ by {units}/65535 (bound 1)"
        );

        let (covered, mismatched, units) = against(&q, &piped, |i, j| reference(&q, i, j));
        eprintln!("{q:?}: {covered} covered, {mismatched} covered differently, max {units}/65535");
        assert!(covered > 500, "{q:?}: only {covered} pixels");
        assert!(
            mismatched * 1000 <= covered,
            "{q:?}: {mismatched} of {covered} pixels covered differently from SCENES.md's"
        );
        assert!(
            units <= 1,
            "{q:?}: differs from SCENES.md's by {units}/65535 (bound 1)"
        );
    }
}

/// The first quad crosses the sides of the view volume: clipping makes
/// vertices there, so the test above is not empty.
#[test]
fn the_first_quad_is_clipped() {
    let q = clipped_quads()[0];
    let outside = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .filter(|&&(x, y)| {
            let p = window(&q, x, y);
            p.x < 0.0 || p.x > q.width as f64 || p.y < 0.0 || p.y > q.height as f64
        })
        .count();
    assert!(outside > 0, "{q:?}: no corner outside the window");
}
