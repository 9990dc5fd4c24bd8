//! Figures of what the pipeline keeps per vertex and per pixel: a colour
//! glued to each vertex (slides 16-17), the internal variables `v/w` and
//! `1/w` at the vertices (slide 25), and the depth test on `z_w` (slide 28).

use canvas::tiny_skia::Pixmap;
use canvas::{BACKGROUND, Picture, Raster, draw_label, figure, from_pixmap, to_pixmap};
use clipping::ClipVertex;
use glam::{DVec2, DVec3};
use pipeline::{FragmentInput, Framebuffer};
use scenes::{Interpolation, Quad, Scene};

/// The colours glued to the quad's corners `p0..p3`: red, green, blue, yellow.
const CORNER_COLOURS: [[f64; 3]; 4] = [
    [1.0, 0.1, 0.1],
    [0.1, 0.8, 0.1],
    [0.1, 0.2, 1.0],
    [1.0, 0.9, 0.1],
];

/// The quad drawn through the pipeline with a colour as its one varying:
/// the vertex shader passes `varying_colour = colour[k]`, the fragment
/// shader writes it.
pub fn colour_panel(scene: &Scene, mode: Interpolation) -> Raster<[u8; 3]> {
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<(DVec3, [f64; 3])> = scene
        .positions
        .iter()
        .zip(CORNER_COLOURS)
        .map(|(p, c)| (p.as_dvec3(), c))
        .collect();
    let mut framebuffer = Framebuffer::new(scene.viewport, BACKGROUND);
    pipeline::draw(
        &mut framebuffer,
        mode,
        &vertices,
        &scene.triangles,
        |&(p, colour)| ClipVertex {
            clip: pm * p.extend(1.0), // gl_Position = P M p
            varyings: colour,         // varying_colour = colour
        },
        |fragment: &FragmentInput<3>| {
            let varying_colour = fragment.value;
            Some(varying_colour.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8))
        },
        None,
    );
    framebuffer.color
}

/// The window position of the object-space point `p` of `scene`.
fn window_of(scene: &Scene, p: DVec3) -> DVec2 {
    let clip = scene.clip_from_object().as_dmat4() * p.extend(1.0);
    scene.viewport.window(clip.truncate() / clip.w).truncate()
}

/// The midpoints in object space of the quad's right edge `p1 p2` and of
/// its diagonal `p0 p2`, and the window pixels they are seen at.
fn midpoints(scene: &Scene) -> [((usize, usize), (u32, u32)); 2] {
    [(1, 2), (0, 2)].map(|(a, b)| {
        let m = (scene.positions[a].as_dvec3() + scene.positions[b].as_dvec3()) / 2.0;
        let w = window_of(scene, m);
        ((a, b), (w.x.floor() as u32, w.y.floor() as u32))
    })
}

/// A small black cross centred on pixel `(i, j)` (raster rows, y up).
fn cross(raster: &mut Raster<[u8; 3]>, (i, j): (u32, u32)) {
    for d in -6i32..=6 {
        for (x, y) in [(i as i32 + d, j as i32), (i as i32, j as i32 + d)] {
            if d.abs() > 1
                && x >= 0
                && y >= 0
                && (x as u32) < raster.width()
                && (y as u32) < raster.height()
            {
                raster.set(x as u32, y as u32, [0, 0, 0]);
            }
        }
    }
}

/// Slides 16-17: a colour glued to each corner of the tilted quad and
/// interpolated as a varying, affine in window coordinates or in object
/// coordinates; crosses mark the object-space midpoints of the right edge
/// and of the diagonal.
pub fn colours_at_the_vertices() -> Result<Picture, String> {
    let scene = Quad::default().scene();
    let mut panels = [Interpolation::NoPerspective, Interpolation::Smooth]
        .map(|mode| colour_panel(&scene, mode));
    for panel in &mut panels {
        for (_, at) in midpoints(&scene) {
            cross(panel, at);
        }
    }
    Ok(Picture::Rgb8(figure(
        "slides 16-17: a colour at each vertex, red, green, blue, yellow; crosses at the midpoints in 3D of an edge and of the diagonal",
        &[
            (
                "noperspective: affine in window coordinates (wrong)",
                &panels[0],
            ),
            (
                "smooth: affine in object coordinates, the mean colour at each cross (correct)",
                &panels[1],
            ),
        ],
    )))
}

/// What OpenGL keeps at one vertex (slide 25): its window position, `w`,
/// `1/w`, and `u/w`, `v/w` for the texture coordinates `(u, v)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Internal {
    /// Window coordinates `(x_w, y_w)`.
    pub window: DVec2,
    /// `w_c`, the vertex's clip `w`.
    pub w: f64,
    /// `1/w`.
    pub inv_w: f64,
    /// `(u/w, v/w)`.
    pub uv_over_w: DVec2,
}

/// [`Internal`] at every vertex of `scene`.
pub fn internal_variables(scene: &Scene) -> Vec<Internal> {
    let pm = scene.clip_from_object().as_dmat4();
    scene
        .positions
        .iter()
        .zip(&scene.tex_coords)
        .map(|(p, uv)| {
            let clip = pm * p.as_dvec3().extend(1.0);
            Internal {
                window: scene.viewport.window(clip.truncate() / clip.w).truncate(),
                w: clip.w,
                inv_w: 1.0 / clip.w,
                uv_over_w: uv.as_dvec2() / clip.w,
            }
        })
        .collect()
}

/// Slide 25: the tilted quad (its smooth checkerboard, faded) with, at each
/// vertex, the internal variables OpenGL makes there.
pub fn internal_variables_at_the_vertices() -> Result<Picture, String> {
    let quad = Quad {
        width: 640,
        height: 640,
        ..Quad::default()
    };
    let scene = quad.scene();
    let uv = rational::demo::render(&scene, Interpolation::Smooth).map_err(|e| e.to_string())?;
    let faded = uv.map(|t| {
        t.map_or(BACKGROUND, |t| {
            canvas::checker(t, quad.checks).map(|c| (c as u16 / 2 + 128) as u8)
        })
    });
    let mut pixmap = to_pixmap(&faded).ok_or("empty panel")?;
    for (k, v) in internal_variables(&scene).iter().enumerate() {
        label_vertex(&mut pixmap, k, v, quad.height);
    }
    Ok(Picture::Rgb8(figure(
        "slide 25: at each vertex OpenGL keeps 1/w and v/w for every varying v (here u and v); the far vertices p2, p3 have the smaller 1/w",
        &[(
            "the quad, 640 x 640, its vertices p0..p3 and their internal variables",
            &from_pixmap(&pixmap),
        )],
    )))
}

/// Five lines beside vertex `k`, kept inside the panel and off the quad:
/// above a far vertex, below a near one.
fn label_vertex(pixmap: &mut Pixmap, k: usize, v: &Internal, height: u32) {
    let lines = [
        format!("p{k}"),
        format!("w   = {:.3}", v.w),
        format!("1/w = {:.3}", v.inv_w),
        format!("u/w = {:.3}", v.uv_over_w.x),
        format!("v/w = {:.3}", v.uv_over_w.y),
    ];
    let (line_h, width) = (20, 12 * 16 + 8);
    let block = lines.len() as u32 * line_h;
    // Pixmap rows run down; the window's y runs up.
    let (x, y) = (v.window.x, height as f64 - v.window.y);
    let left = (x - width as f64 / 2.0).clamp(6.0, (pixmap.width() - width) as f64) as u32;
    let top = if y < height as f64 / 2.0 {
        y - 14.0 - block as f64
    } else {
        y + 14.0
    };
    let top = top.clamp(6.0, (height - block) as f64) as u32;
    for (n, line) in lines.iter().enumerate() {
        draw_label(
            pixmap,
            left,
            top + n as u32 * line_h,
            2,
            line,
            [20, 20, 20],
            [255, 255, 255],
        );
    }
    for d in [DVec2::new(7.0, 7.0), DVec2::new(7.0, -7.0)] {
        crate::plots::line(pixmap, v.window - d, v.window + d, [200, 30, 30], 3.0);
    }
}

/// A scene of the depth figure and the two colours of its checks.
type Painted = (Scene, [[u8; 3]; 2]);

/// The two quads of the depth figure: the tilted checkerboard, and a
/// second, orange quad through its centre tilted the other way, their
/// intersection the line through the centre.
fn crossing_quads() -> [Painted; 2] {
    let second = Quad {
        tilt_deg: -35.0,
        checks: 4,
        ..Quad::default()
    };
    [
        (Quad::default().scene(), [canvas::LIGHT, canvas::DARK]),
        (second.scene(), [[250, 170, 60], [170, 90, 20]]),
    ]
}

/// `scenes` drawn through the pipeline into one frame buffer in the order
/// given, the depth test deciding each pixel.
fn depth_tested(scenes: &[&Painted]) -> Framebuffer<[u8; 3]> {
    let mut framebuffer = Framebuffer::new(scenes[0].0.viewport, BACKGROUND);
    for (scene, colours) in scenes {
        draw_checker(&mut framebuffer, scene, *colours);
    }
    framebuffer
}

/// One scene's smooth checkerboard into `framebuffer`, depth tested:
/// `colours[0]` where `floor(n u) + floor(n v)` is even.
fn draw_checker(framebuffer: &mut Framebuffer<[u8; 3]>, scene: &Scene, colours: [[u8; 3]; 2]) {
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<(DVec3, DVec2)> = scene
        .positions
        .iter()
        .zip(&scene.tex_coords)
        .map(|(p, t)| (p.as_dvec3(), t.as_dvec2()))
        .collect();
    let checks = scene.checks;
    pipeline::draw(
        framebuffer,
        Interpolation::Smooth,
        &vertices,
        &scene.triangles,
        |&(p, uv)| ClipVertex {
            clip: pm * p.extend(1.0),
            varyings: uv.to_array(),
        },
        |fragment: &FragmentInput<2>| {
            let varying_uv = fragment.value;
            let n = checks as f32;
            let k = (varying_uv[0] * n).floor() + (varying_uv[1] * n).floor();
            Some(colours[k.rem_euclid(2.0) as usize])
        },
        None,
    );
}

/// The painter's picture: each scene drawn in order over the last,
/// without a depth test.
fn painted(scenes: &[&Painted]) -> Raster<[u8; 3]> {
    let viewport = scenes[0].0.viewport;
    let mut out = Raster::new(viewport.width, viewport.height, BACKGROUND);
    for scene in scenes {
        let alone = depth_tested(&[scene]);
        for (o, (c, d)) in out
            .pixels_mut()
            .iter_mut()
            .zip(alone.color.pixels().iter().zip(alone.depth.pixels()))
        {
            if *d < 1.0 {
                *o = *c;
            }
        }
    }
    out
}

/// `z_w` as grey, dark near and light far, the cleared 1 white.
fn depth_panel(depth: &Raster<f64>) -> Raster<[u8; 3]> {
    let drawn: Vec<f64> = depth
        .pixels()
        .iter()
        .copied()
        .filter(|&z| z < 1.0)
        .collect();
    let lo = drawn.iter().copied().fold(1.0, f64::min);
    let hi = drawn.iter().copied().fold(0.0, f64::max);
    depth.map(|z| {
        if z >= 1.0 {
            [255, 255, 255]
        } else {
            let t = ((z - lo) / (hi - lo).max(1e-12)).clamp(0.0, 1.0);
            [(30.0 + 190.0 * t).round() as u8; 3]
        }
    })
}

/// Slide 28: two quads that cross, drawn in order without a depth test
/// (the second hides the first), the z-buffer of window depths `z_w`,
/// and the picture with the depth test "less".
pub fn the_depth_test() -> Result<Picture, String> {
    let [first, second] = crossing_quads();
    let painted = painted(&[&first, &second]);
    let tested = depth_tested(&[&first, &second]);
    Ok(Picture::Rgb8(figure(
        "slide 28: z_w, interpolated linearly in the window, decides which surface a pixel shows",
        &[
            (
                "without a depth test: the orange quad, drawn second, covers the first",
                &painted,
            ),
            (
                "the z-buffer: z_w of the nearest fragment, dark near, light far",
                &depth_panel(&tested.depth),
            ),
            (
                "with the depth test (less): each pixel keeps the nearer; they cross at the centre line",
                &tested.color,
            ),
        ],
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure of slides 16-17: at each cross the smooth colour is the mean
    /// of the edge's two ends, within rounding; the noperspective colour is
    /// not.
    #[test]
    fn the_smooth_colour_is_the_mean_at_the_midpoints() {
        let scene = Quad::default().scene();
        let smooth = colour_panel(&scene, Interpolation::Smooth);
        let affine = colour_panel(&scene, Interpolation::NoPerspective);
        for ((a, b), (i, j)) in midpoints(&scene) {
            let mean: Vec<f64> = (0..3)
                .map(|c| (CORNER_COLOURS[a][c] + CORNER_COLOURS[b][c]) / 2.0 * 255.0)
                .collect();
            let off = |p: [u8; 3]| {
                (0..3)
                    .map(|c| (p[c] as f64 - mean[c]).abs())
                    .fold(0.0, f64::max)
            };
            // The cross's pixel centre is within half a pixel of the point.
            assert!(
                off(smooth.get(i, j)) <= 3.0,
                "{:?} vs {mean:?}",
                smooth.get(i, j)
            );
            assert!(
                off(affine.get(i, j)) >= 20.0,
                "{:?} vs {mean:?}",
                affine.get(i, j)
            );
        }
    }

    /// Figure of slide 25: the internal variables at the vertices are all
    /// OpenGL needs: blended with a pixel's window weights and divided,
    /// they give the pipeline's smooth `(u, v)` there.
    #[test]
    fn the_internal_variables_give_the_smooth_uv() {
        let scene = Quad::default().scene();
        let at = internal_variables(&scene);
        assert!(at[2].inv_w < at[1].inv_w && at[3].inv_w < at[0].inv_w);
        let drawn = rational::demo::render(&scene, Interpolation::Smooth).unwrap();
        let [t0, t1, t2] = scene.triangles[0];
        let lambda =
            barycentric::barycentric_functions([at[t0].window, at[t1].window, at[t2].window])
                .unwrap();
        let mut checked = 0;
        for (i, j) in (0..32).flat_map(|a| (0..32).map(move |b| (16 * a + 8, 16 * b + 8))) {
            let c = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
            let l = lambda.map(|f| f.eval(c));
            if l.iter().any(|&x| x < 0.01) {
                continue;
            }
            let inv_w: f64 = [t0, t1, t2]
                .iter()
                .zip(l)
                .map(|(&k, l)| l * at[k].inv_w)
                .sum();
            let uv_over_w: DVec2 = [t0, t1, t2]
                .iter()
                .zip(l)
                .map(|(&k, l)| l * at[k].uv_over_w)
                .sum();
            let uv = uv_over_w / inv_w;
            let want = drawn.get(i, j).unwrap().as_dvec2();
            assert!((uv - want).length() < 1e-5, "{uv} vs {want} at ({i}, {j})");
            checked += 1;
        }
        assert!(checked > 100, "{checked} pixels checked");
    }

    /// Figure of slide 28: with the depth test the picture does not depend
    /// on the order the quads are drawn in, and each pixel shows the nearer
    /// quad; without it the second covers the first over a large part.
    #[test]
    fn the_depth_test_keeps_the_nearer_whatever_the_order() {
        let [first, second] = crossing_quads();
        let ab = depth_tested(&[&first, &second]);
        let ba = depth_tested(&[&second, &first]);
        let differ = ab
            .color
            .pixels()
            .iter()
            .zip(ba.color.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(differ <= 4, "{differ} pixels depend on the order");
        let (alone_a, alone_b) = (depth_tested(&[&first]), depth_tested(&[&second]));
        let mut both = 0;
        for k in 0..ab.color.pixels().len() {
            let (za, zb) = (alone_a.depth.pixels()[k], alone_b.depth.pixels()[k]);
            if za < 1.0 && zb < 1.0 && (za - zb).abs() > 1e-6 {
                both += 1;
                let nearer = if za < zb { &alone_a } else { &alone_b };
                assert_eq!(ab.color.pixels()[k], nearer.color.pixels()[k]);
            }
        }
        let painted = painted(&[&first, &second]);
        let hidden = painted
            .pixels()
            .iter()
            .zip(ab.color.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            both > 20_000 && hidden > 10_000,
            "{both} covered twice, {hidden} differ"
        );
    }
}
