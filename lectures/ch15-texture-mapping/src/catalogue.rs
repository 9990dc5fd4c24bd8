//! The lecture's figures, in slide order: what each shows, its caption,
//! the command that makes it alone, and how it is drawn.

use crate::{applications, filtering, history, planes, plots, scanline, slides, varyings};
use canvas::Picture;
use scenes::{
    Comparison, Convention, Floor, GLASS_ETA, Material, Quad, SceneRequest, Shade, Skybox, View,
};
use std::path::Path;

/// One figure of the lecture.
pub struct Figure {
    /// File name under `out/ch15/`, after its number: slides, what it shows.
    pub name: &'static str,
    /// What a student should see in it.
    pub caption: &'static str,
    /// The comparison binary's command that makes this figure alone, if one
    /// does (else `ch15 figure NN` does).
    pub command: Option<&'static str>,
    /// Draws it.
    pub draw: Drawing,
}

/// How a figure is made.
pub enum Drawing {
    /// A still picture, saved as PNG.
    Still(fn() -> Result<Picture, String>),
    /// The animation of [`crate::animation`], written as a GIF.
    Animation,
}

impl Drawing {
    /// Writes the figure at `path`.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        match self {
            Drawing::Still(draw) => draw()?.save(path).map_err(|e| e.to_string()),
            Drawing::Animation => crate::animation::write(path),
        }
    }
}

/// Every figure, in slide order.
pub const FIGURES: &[Figure] = &[
    Figure {
        name: "slides-04-06-a-texture-glued-to-a-quad.png",
        caption: "Texture coordinates at the vertices glue the image to the triangles; the fetched texel, (floor(u W), floor(v H)), can go straight to the frame buffer, or be the diffuse colour that lighting then shades: the same checks, brighter under a point light just left of and below the quad's centre.",
        command: None,
        draw: Drawing::Still(slides::texture_as_colour),
    },
    Figure {
        name: "slides-07-09-wrong-and-right.png",
        command: Some("cargo run -p affine"),
        caption: "The tilted checkerboard with u, v affine in window coordinates, u = λ0 u0 + λ1 u1 + λ2 u2 with the window weights (bent), and affine in object coordinates (foreshortened).",
        draw: Drawing::Still(|| figure_of(&affine::demo::COMPARISON, quad(512))),
    },
    Figure {
        name: "slides-07-09-the-varyings-as-colour.png",
        command: None,
        caption: "The same two panels coloured by (u, v) itself, red growing with u and green with v, with white lines where u or v crosses a multiple of 1/8: straight in the correct panel, bent at the diagonal in the wrong one (cargo run -p affine -- --shade uv draws the colours alone).",
        draw: Drawing::Still(slides::varyings_as_colour),
    },
    Figure {
        name: crate::animation::NAME,
        caption: "The quad tilting from 0 to 80 degrees: at 0 the two panels agree; the further it tilts, the more the affine panel bends.",
        command: None,
        draw: Drawing::Animation,
    },
    Figure {
        name: "slides-11-13-an-affine-function.png",
        command: None,
        caption: "v = a x + b y + c fixed by its values at three points, over the whole plane; and the three edge functions whose signs say which pixels the triangle covers.",
        draw: Drawing::Still(plots::affine_function),
    },
    Figure {
        name: "slides-12-17-through-the-rasterizer.png",
        command: Some("cargo run -p barycentric"),
        caption: "The same comparison through the rasterizer: v = Σ λ_k v_k blended with the window barycentric weights (wrong), or with the 3D barycentric coordinates of the point seen through each pixel (correct). Its panels are figure 02's, pixel for pixel, and that is its point: the rasterizer's weights, computed by another route (edge functions, then the point seen through the pixel), give the very same texture coordinates as the affine functions of slides 11-15.",
        draw: Drawing::Still(|| figure_of(&barycentric::demo::COMPARISON, quad(512))),
    },
    Figure {
        name: "slides-14-15-affine-functions-in-3d.png",
        caption: "Three values at a triangle's corners fix an affine function v = a x + b y + c z + d only on the triangle's plane: here three different ones, which part off the plane and meet on it.",
        command: None,
        draw: Drawing::Still(slides::affine_in_3d),
    },
    Figure {
        name: "slides-16-17-colours-at-the-vertices.png",
        caption: "Any varying, not only texture coordinates: a colour glued to each corner (red, green, blue, yellow) and blended over each triangle. Interpolated affinely in object coordinates (smooth, OpenGL's default), the colour at the midpoint in 3D of an edge or of the diagonal (the crosses) is the mean of its ends' colours; interpolated in the window (noperspective) it is not: there the blend reaches the mean at the window midpoint, nearer the eye.",
        command: None,
        draw: Drawing::Still(varyings::colours_at_the_vertices),
    },
    Figure {
        name: "slides-19-23-v-over-w-and-1-over-w-are-planes.png",
        caption: "Over the tilted quad, the level lines of v crowd towards the far edge, while those of v/w and 1/w are straight, parallel and evenly spaced: these two are affine in window coordinates, so the rasterizer may interpolate them. v/w and 1/w are both divided by the largest 1/w on the quad (0.469, at the near corners), so that each spans [0, 1] like v; a constant factor keeps a function affine, and the lines are drawn every 0.1 of each scaled value.",
        command: None,
        draw: Drawing::Still(planes::planes_in_window_space),
    },
    Figure {
        name: "slide-22-along-one-column.png",
        command: None,
        caption: "Along the centre column of pixels: v interpolated affinely is a straight line, the correct v a rational curve; v/w and 1/w, the quantities OpenGL interpolates, are straight lines.",
        draw: Drawing::Still(scanline::along_a_column),
    },
    Figure {
        name: "slides-24-30-noperspective-and-smooth.png",
        command: Some("cargo run -p rational"),
        caption: "As OpenGL draws it: the texture coordinates declared noperspective (wrong) or smooth, v = (v/w) / (1/w) (correct). Its panels are figure 02's again, pixel for pixel: interpolating v/w and 1/w in the window and dividing gives exactly the interpolant affine in object coordinates, which is what slides 19-23 prove; what OpenGL does at each stage to get there is figures 15-17 and the walk through one pixel.",
        draw: Drawing::Still(|| figure_of(&rational::demo::COMPARISON, quad(512))),
    },
    Figure {
        name: "slides-24-30-error-of-the-affine-mode.png",
        command: None,
        caption: "How wrong the affine mode is, pixel by pixel: the error uv_affine - uv_correct in u, in v and its length |uv_affine - uv_correct|, one scale, a contour every tenth. Zero at the vertices, largest inside, and creased along the diagonal, where the two triangles' affine interpolants meet: the bend of the checkerboard.",
        draw: Drawing::Still(scanline::error_heat_map),
    },
    Figure {
        name: "slides-24-30-beyond-the-slides-subdivision-and-spans.png",
        caption: "Before a divide per pixel was cheap: cutting the quad into k x k pieces (error falls as 1/k^2, triangles grow as 2 k^2), or dividing exactly every L pixels along a row and stepping affinely between (one divide per L pixels). The largest errors are printed under each plot.",
        command: None,
        draw: Drawing::Still(history::historical_fixes),
    },
    Figure {
        name: "slide-24-the-floor-clipped-before-the-divide.png",
        command: Some("cargo run -p clipping"),
        caption: "The floor runs behind the eye. Divided before clipping (x_n = x_c / w_c with w_c < 0), its near corners (w_c = -46.6) land mirrored, left for right, at y_w = 428, next to the far corners at y_w = 407, so the whole floor collapses into the thin strip of rows between them; clipped in clip space first, against -w <= x, y, z <= w, it reaches the horizon, wrong with noperspective and right with smooth.",
        draw: Drawing::Still(|| figure_of(&clipping::demo::COMPARISON, floor(512))),
    },
    Figure {
        name: "slides-24-30-the-pipeline-stage-by-stage.png",
        command: Some("cargo run -p pipeline -- --scene floor"),
        caption: "The floor through the whole pipeline, gl_Position = P V p, clipped to -w <= x, y, z <= w, divided (x_n = x_c / w_c) and put in the window: eye space from above with the view volume and what clipping keeps, the clipped pieces in NDC, the pixels each piece covers, and the final panels, v = (v/w) / (1/w) on the right. The NDC square and the window differ only by the viewport's scale and by the pixels, which the window panel's inset shows 6 times larger.",
        draw: Drawing::Still(|| figure_of(&pipeline::demo::COMPARISON, floor(512))),
    },
    Figure {
        name: "slide-25-the-internal-variables-at-the-vertices.png",
        caption: "What OpenGL makes at each vertex before it rasterizes: 1/w and, for each varying v, v/w. Over the tilted quad the far vertices p2 and p3 have w = 3.87, the near ones 2.13: their 1/w differ by almost a factor 2, and that ratio is what bends the affine panel. Blended at a pixel with its window weights, these numbers and one divide give the smooth (u, v) (the walk below does it for one pixel).",
        command: None,
        draw: Drawing::Still(varyings::internal_variables_at_the_vertices),
    },
    Figure {
        name: "slide-28-the-depth-test.png",
        caption: "z_w is affine in window coordinates too, so the rasterizer interpolates it linearly, and the z-buffer keeps, per pixel, the nearest z_w drawn so far. Two quads that cross: drawn in order without the test, the second covers the first wherever it lies; with the test (\"less\", cleared to 1) each pixel shows the nearer surface, whatever the order of drawing, and the two meet along the line where they cross.",
        command: None,
        draw: Drawing::Still(varyings::the_depth_test),
    },
    Figure {
        name: "slide-30-beyond-the-slides-filtering-at-grazing-angles.png",
        caption: "Far down the floor one pixel covers many texels. Nearest and bilinear sampling read one or four of them and alias into moire; a mipmap, with the level log2 of the texels a pixel spans, from the screen-space derivatives of (u, v), averages them (trilinear filtering: resampling, Gortler's chapter 18).",
        command: None,
        draw: Drawing::Still(filtering::grazing_angles),
    },
    Figure {
        name: "slides-32-33-a-normal-map.png",
        command: None,
        caption: "A normal map is a texture whose texels are directions: rgb = n / 2 + 0.5, so the flat tops of these bevelled tiles are lilac (128, 128, 255) and each bevel takes the colour of its slope. Beside it, the eye-space normal of the tilted quad, --shade normal.",
        draw: Drawing::Still(applications::normal_map),
    },
    Figure {
        name: "slides-32-33-the-lit-relief-and-two-mistakes.png",
        command: Some("cargo run -p normals -- --tilt 40 --distance 1.9 --checks 4"),
        caption: "The normal-mapped quad lit by one light, seen close (tilt 40 deg, distance 1.9, 4 x 4 tiles) so that each bevel is tens of pixels wide: noperspective (wrong) and smooth (correct) texture coordinates, and the two mistakes: decoding without 2 rgb - 1 (everything dim and tilted), and the green channel read in the wrong convention, which negates each normal's v component: the bevels facing up and down the quad swap their light and shade (those facing left and right keep theirs), so under this light from above the tiles look dented along v.",
        draw: Drawing::Still(|| figure_of(&normals::demo::COMPARISON, bumps_close(512))),
    },
    Figure {
        name: "slides-34-36-a-light-probe.png",
        command: None,
        caption: "A light probe: a mirrored ball photographed from afar shows every direction d on one disk, at (d_x, d_y) / sqrt(2 (1 + d_z)), the camera at its centre and what lies behind the ball squeezed into the rim. The cube map made from one probe shows the camera on +Z, and its -Z face, which the probe holds only in a thin ring at its rim, is the softest: there the probe's resolution runs out (the probes are photographed at 1024 px and shown smaller; at 384 px that face smeared into streaks and the face borders caught the neighbours' colours). Made from two probes 90 degrees apart, it has neither flaw.",
        draw: Drawing::Still(applications::light_probe),
    },
    Figure {
        name: "slides-37-39-a-cube-map-unfolded.png",
        command: None,
        caption: "A cube map unfolded as a horizontal cross, each face labelled: -X +Z +X -Z across the middle, +Y above +Z, -Y below. A direction r picks the face of its largest |r_i| and the texel at s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.",
        draw: Drawing::Still(applications::cube_cross),
    },
    Figure {
        name: "slides-37-39-the-skybox.png",
        command: Some("cargo run -p cubemap"),
        caption: "Looking around inside the cube map, textureCube(env, p) with the cube's position p as the varying: interpolated noperspective, p bends the cube's edges; smooth shows each pixel its own ray. (OpenGL's cube-map table is left-handed, so from inside a right-handed scene the labels read mirrored.)",
        draw: Drawing::Still(|| figure_of(&cubemap::demo::COMPARISON, skybox(512))),
    },
    Figure {
        name: "slides-40-42-the-mirror.png",
        command: Some("cargo run -p reflection"),
        caption: "The quad as a mirror: each fragment looks the cube map up in the bounced direction B(w) = 2 (w . n) n - w, turned from eye to world coordinates.",
        draw: Drawing::Still(|| figure_of(&reflection::demo::COMPARISON, mirror(Material::Mirror))),
    },
    Figure {
        name: "slides-40-43-a-sphere-as-mirror-and-glass.png",
        command: None,
        caption: "A sphere with smooth per-vertex normals, as a mirror (one bounce, B(w)): the whole environment in one ball, the light probe of slide 34 again; and as a ball of glass (eta = 1/1.5), refracted in at the front and out at the back: a lens, which shows what lies behind it upside down, the faces above and below swapped at its rim.",
        draw: Drawing::Still(applications::spheres),
    },
    Figure {
        name: "slide-42-the-camera-turned.png",
        command: None,
        caption: "Slide 42's frame change, with a camera that is not the world's: turned 50 degrees to the right, it sees the mirror where it always does, and the mirror must show the world turned with it, so the shader's direction B(w), computed in eye coordinates, goes through V^-1 before the cube-map lookup. Forget V^-1 and the reflection turns with the camera: the picture is the unturned one.",
        draw: Drawing::Still(applications::camera_turned),
    },
    Figure {
        name: "slide-43-glass.png",
        command: Some("cargo run -p reflection -- --material glass"),
        caption: "The quad as glass: the direction is refract(-w, n, eta), bent by Snell's law with eta = 1/1.5 from air into glass. GLSL's refract returns zero where k = 1 - eta² (1 - (n . w)²) is negative, total internal reflection; entering a denser medium that never happens, since k >= 1 - eta² = 0.556, so every pixel here is refracted (the shader's fallback, B(w), is for a ray leaving glass).",
        draw: Drawing::Still(|| figure_of(&reflection::demo::COMPARISON, mirror(Material::Glass))),
    },
];

impl Figure {
    /// `NN-name`: its number in slide order, then its name.
    pub fn file(&self, number: usize) -> String {
        format!("{number:02}-{}", self.name)
    }

    /// The first slide it belongs to: `slides-24-30-...` is at slide 24.
    pub fn first_slide(&self) -> u32 {
        self.name
            .split('-')
            .nth(1)
            .and_then(|n| n.parse().ok())
            .unwrap_or(0)
    }

    /// The command that makes it alone.
    pub fn command_line(&self, number: usize) -> String {
        match self.command {
            Some(c) => c.to_string(),
            None => format!("cargo run --release -p ch15 -- figure {number:02}"),
        }
    }
}

/// The figure `comparison` draws of `view`, exactly as its binary draws
/// it for the same flags; `ch15 figure NN --texture PATH` puts the
/// student's picture on the quad and the floor (in checker colours).
pub fn figure_of(comparison: &dyn Comparison, mut view: View) -> Result<Picture, String> {
    let uv_scene = matches!(view.scene, SceneRequest::Quad(_) | SceneRequest::Floor(_));
    if uv_scene && view.shade != Shade::Uv {
        view.texture = TEXTURE.get().cloned();
        TEXTURE_TAKEN.store(view.texture.is_some(), std::sync::atomic::Ordering::Relaxed);
    }
    comparison.figure(&view).map_err(|e| e.to_string())
}

/// The `quad` scene, `SCENES.md`'s defaults, `side x side` panels.
pub fn quad(side: u32) -> View {
    View::of(SceneRequest::Quad(Quad {
        width: side,
        height: side,
        ..Quad::default()
    }))
}

/// The `floor` scene, `SCENES.md`'s defaults, `side x side` panels.
pub fn floor(side: u32) -> View {
    View::of(SceneRequest::Floor(Floor {
        width: side,
        height: side,
        ..Floor::default()
    }))
}

/// The `skybox` scene with the procedural cube map.
pub fn skybox(side: u32) -> View {
    let sky = Skybox {
        width: side,
        height: side,
        ..Skybox::default()
    };
    View::of(SceneRequest::Skybox(sky, None))
}

/// The `mirror` scene of `material` in the procedural cube map.
pub fn mirror(material: Material) -> View {
    View::of(SceneRequest::Mirror(
        Quad::default(),
        material,
        GLASS_ETA,
        None,
    ))
}

/// `bumps` seen close, `--tilt 40 --distance 1.9 --checks 4`, so that each
/// bevel is tens of pixels wide.
pub fn bumps_close(side: u32) -> View {
    let quad = Quad {
        width: side,
        height: side,
        tilt_deg: 40.0,
        distance: 1.9,
        checks: 4,
        ..Quad::default()
    };
    View::of(SceneRequest::Bumps(quad, None, Convention::Gl))
}

/// `ch15 figure NN --texture PATH`: the picture the quad and floor
/// comparisons draw in place of the checkerboard.
pub static TEXTURE: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();

/// Whether a figure drawn since the start took [`TEXTURE`].
pub static TEXTURE_TAKEN: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
