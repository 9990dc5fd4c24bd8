//! The fragment shader's derivatives (`dFdx`, `dFdy`) are a GPU's: the
//! difference across the pixel's 2 x 2 quad, both values from the
//! pixel's own triangle, at centres it covers or not (helper pixels).

use barycentric::barycentric_functions;
use glam::{DVec2, Vec2};
use pipeline::{FragmentInput, Framebuffer, Seen, demo, draw};
use rational::Interpolation;
use scenes::{Floor, Quad, Scene};

/// Every pixel's last written fragment, as [`draw`]'s observer saw it.
fn seen(scene: &Scene, mode: Interpolation) -> Vec<Option<Seen<2>>> {
    let vp = scene.viewport;
    let mut all = vec![None; (vp.width * vp.height) as usize];
    let mut fb = Framebuffer::new(vp, ());
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<_> = (0..scene.positions.len()).collect();
    draw(
        &mut fb,
        mode,
        &vertices,
        &scene.triangles,
        |&k| clipping::ClipVertex {
            clip: pm * scene.positions[k].as_dvec3().extend(1.0),
            varyings: scene.tex_coords[k].as_dvec2().to_array(),
        },
        |_: &FragmentInput<2>| Some(()),
        Some(&mut |s: &Seen<2>| all[(s.fragment.j * vp.width + s.fragment.i) as usize] = Some(*s)),
    );
    all
}

/// The varyings of `s`'s piece at the centre of pixel `(i, j)`, whether
/// the piece covers it or not: its window weights plugged in there.
fn at(s: &Seen<2>, mode: Interpolation, i: u32, j: u32) -> Vec2 {
    let lambda = barycentric_functions(s.window.map(|p| p.truncate())).expect("drawn");
    let centre = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
    Vec2::from_array(s.varyings.at(mode, lambda.map(|l| l.eval(centre))))
}

/// The quad, and the quad with one corner's texture coordinate moved, so
/// that its two triangles map `(u, v)` differently (across the diagonal
/// the quad's other pixel belongs to a triangle with other interpolants),
/// and the floor, clipped into pieces.
fn scenes() -> Vec<(&'static str, Scene)> {
    let quad = Quad {
        width: 96,
        height: 80,
        ..Quad::default()
    }
    .scene();
    let mut bent = quad.clone();
    bent.tex_coords[3] = Vec2::new(0.3, 0.6);
    let floor = Floor {
        width: 128,
        height: 96,
        ..Floor::default()
    }
    .scene();
    vec![("quad", quad), ("bent quad", bent), ("floor", floor)]
}

#[test]
fn each_step_is_the_difference_across_the_quad_from_the_pixels_own_triangle() {
    for (name, scene) in scenes() {
        for mode in Interpolation::BOTH {
            let seen = seen(&scene, mode);
            let steps = demo::render_steps(&scene, mode).expect("drawn");
            let w = scene.viewport.width;
            let (mut helpers, mut other_triangle) = (0, 0);
            for (k, s) in seen.iter().enumerate() {
                let (i, j) = (k as u32 % w, k as u32 / w);
                let Some(s) = s else {
                    assert_eq!(steps.get(i, j), None, "{name} ({i}, {j})");
                    continue;
                };
                let got = steps.get(i, j).expect("drawn where seen");
                let (i0, j0) = (i & !1, j & !1);
                let dx = at(s, mode, i0 + 1, j) - at(s, mode, i0, j);
                let dy = at(s, mode, i, j0 + 1) - at(s, mode, i, j0);
                // Each value is within an f32 rounding or two of the other way's.
                let near = |a: Vec2, b: Vec2| (a - b).abs().max_element() <= 1e-6;
                assert!(
                    near(got.dx, dx),
                    "{name} {mode:?} ({i}, {j}): {} vs {dx}",
                    got.dx
                );
                assert!(
                    near(got.dy, dy),
                    "{name} {mode:?} ({i}, {j}): {} vs {dy}",
                    got.dy
                );
                // What the quad's other pixels across and up are.
                let others = [(i ^ 1, j), (i, j ^ 1)].map(|(a, b)| {
                    let inside = a < w && b < scene.viewport.height;
                    inside.then(|| seen[(b * w + a) as usize]).flatten()
                });
                for other in others {
                    match other {
                        None => helpers += 1,
                        Some(o) if (o.triangle, o.piece) != (s.triangle, s.piece) => {
                            other_triangle += 1
                        }
                        Some(_) => {}
                    }
                }
            }
            // The quads' sides cut quads; the floor spans the panel and
            // its horizon falls between two quads' rows.
            if name != "floor" {
                assert!(helpers > 20, "{name}: {helpers} helper pixels");
            }
            if name != "quad" {
                assert!(other_triangle > 20, "{name}: {other_triangle}");
            }
        }
    }
}
