//! The lecture's figures, in slide order.

use crate::{filtering, history, plots, scanline, slides, varyings};
use base64::Engine;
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
    fn write(&self, path: &Path) -> Result<(), String> {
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
        draw: Drawing::Still(slides::planes_in_window_space),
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
        draw: Drawing::Still(plots::normal_map),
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
        draw: Drawing::Still(plots::light_probe),
    },
    Figure {
        name: "slides-37-39-a-cube-map-unfolded.png",
        command: None,
        caption: "A cube map unfolded as a horizontal cross, each face labelled: -X +Z +X -Z across the middle, +Y above +Z, -Y below. A direction r picks the face of its largest |r_i| and the texel at s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.",
        draw: Drawing::Still(plots::cube_cross),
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
        draw: Drawing::Still(plots::spheres),
    },
    Figure {
        name: "slide-42-the-camera-turned.png",
        command: None,
        caption: "Slide 42's frame change, with a camera that is not the world's: turned 50 degrees to the right, it sees the mirror where it always does, and the mirror must show the world turned with it, so the shader's direction B(w), computed in eye coordinates, goes through V^-1 before the cube-map lookup. Forget V^-1 and the reflection turns with the camera: the picture is the unturned one.",
        draw: Drawing::Still(plots::camera_turned),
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

/// Every name `ch15` writes in `out/ch15/`: the figures (the animation
/// among them) and the page.
pub fn known() -> Vec<String> {
    let mut names: Vec<String> = FIGURES
        .iter()
        .enumerate()
        .map(|(k, f)| f.file(k + 1))
        .collect();
    names.push("index.html".to_string());
    names
}

/// Writes every figure under `dir`, all or nothing: the new set is drawn
/// into a fresh folder inside `dir` first, so an error leaves the old set
/// whole; then the files the last run wrote (its manifest, [`crate::manifest`]) are removed,
/// the new ones moved in, and each path printed. Files `ch15` did not
/// write are never touched.
pub fn write_all(dir: &Path) -> Result<(), String> {
    let created = !dir.exists();
    let result = write_all_in(dir);
    if result.is_err() && created {
        // Nothing is left of a run that failed: not even the folder.
        let _ = std::fs::remove_dir(dir);
        let _ = dir.parent().map(std::fs::remove_dir);
    }
    result
}

fn write_all_in(dir: &Path) -> Result<(), String> {
    // Every place a figure goes takes a file: found before anything is
    // drawn or moved, so that a refusal leaves the old set whole.
    for name in known() {
        let path = dir.join(&name);
        if std::fs::symlink_metadata(&path).is_ok_and(|m| !m.is_file()) {
            return Err(format!(
                "cannot write {}: something that is not a regular file is there",
                path.display()
            ));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    // What a killed run left (Ctrl-C and SIGTERM remove their own).
    crate::manifest::remove_stale_staging(dir, &known());
    canvas::unfinished::remove_stale(dir, ".ch15-gif-", "", &crate::manifest::GIF_SIGNATURES);
    let staging = tempfile::Builder::new()
        .prefix(&format!(".ch15-new-{}-", std::process::id()))
        .tempdir_in(dir)
        .map_err(|e| format!("cannot write in {}: {e}", dir.display()))?;
    let _listed = canvas::unfinished::Unfinished::new(staging.path());
    // The figures are drawn on every core, the animation first (the
    // longest); each is the same file however many draw them, and the
    // first error in figure order is the one reported.
    let mut names: Vec<String> = FIGURES
        .iter()
        .enumerate()
        .map(|(k, f)| f.file(k + 1))
        .collect();
    let mut order: Vec<usize> = (0..FIGURES.len()).collect();
    order.sort_by_key(|&k| !matches!(FIGURES[k].draw, Drawing::Animation));
    let drawn = canvas::parallel::each(FIGURES.len(), |job| {
        let k = order[job];
        FIGURES[k].draw.write(&staging.path().join(&names[k]))
    });
    let mut in_order: Vec<Option<Result<(), String>>> = (0..FIGURES.len()).map(|_| None).collect();
    for (job, result) in drawn.into_iter().enumerate() {
        in_order[order[job]] = Some(result);
    }
    in_order
        .into_iter()
        .flatten()
        .collect::<Result<Vec<()>, String>>()?;
    std::fs::write(staging.path().join("index.html"), index_html())
        .map_err(|e| format!("cannot write index.html in {}: {e}", dir.display()))?;
    names.push("index.html".to_string());
    let before = crate::manifest::wrote_before(dir);
    for old in &before {
        if !names.contains(old) {
            let _ = std::fs::remove_file(dir.join(old));
        }
    }
    for name in &names {
        let path = dir.join(name);
        std::fs::rename(staging.path().join(name), &path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        say!("{}", path.display());
    }
    crate::manifest::record(dir, &names, before)
}

/// `05-slide-22-along-one-column.png` as `5. Slide 22: along one column`,
/// `01-slides-07-09-...` as `1. Slides 7-9: ...`.
fn title(file: &str) -> String {
    let words: Vec<&str> = file
        .trim_end_matches(".png")
        .trim_end_matches(".gif")
        .split('-')
        .collect();
    let number = words[0].trim_start_matches('0');
    let kind = if words.get(1) == Some(&"slide") {
        "Slide"
    } else {
        "Slides"
    };
    let slides: Vec<&str> = words[2..]
        .iter()
        .take_while(|w| w.parse::<u32>().is_ok())
        .map(|w| w.trim_start_matches('0'))
        .collect();
    // File names cannot hold the heading's punctuation: `v-over-w` is
    // `v/w`, and "beyond the slides" is followed by what it is about.
    let mut what: Vec<String> = Vec::new();
    let rest = &words[2 + slides.len()..];
    let mut k = 0;
    while k < rest.len() {
        if k + 2 < rest.len()
            && rest[k + 1] == "over"
            && rest[k].len() == 1
            && rest[k + 2].len() == 1
        {
            what.push(format!("{}/{}", rest[k], rest[k + 2]));
            k += 3;
        } else {
            what.push(rest[k].to_string());
            k += 1;
        }
    }
    let what = what
        .join(" ")
        .replacen("beyond the slides ", "beyond the slides: ", 1);
    format!("{number}. {kind} {}: {what}", slides.join("-"))
}

/// Writes figure number `number` (`03` or `3`).
pub fn write_one(dir: &Path, number: &str) -> Result<(), String> {
    let k: usize = number
        .parse()
        .ok()
        .filter(|k| (1..=FIGURES.len()).contains(k))
        .ok_or_else(|| {
            format!(
                "no figure {number}; they run from 01 to {:02}",
                FIGURES.len()
            )
        })?;
    let create = || {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))
    };
    let figure = &FIGURES[k - 1];
    let path = dir.join(figure.file(k));
    if TEXTURE.get().is_some() && matches!(figure.draw, Drawing::Animation) {
        return Err(format!("figure {k:02} (the animation) takes no --texture"));
    }
    // Drawn in memory (a still) or into a staged file (the animation)
    // before the folder is made, so that a failure leaves nothing.
    let picture = match &figure.draw {
        Drawing::Still(draw) => Some(draw()?),
        Drawing::Animation => None,
    };
    if TEXTURE.get().is_some() && !TEXTURE_TAKEN.load(std::sync::atomic::Ordering::Relaxed) {
        return Err(format!(
            "figure {k:02} draws no textured quad or floor: --texture would change nothing in it"
        ));
    }
    create()?;
    match picture {
        Some(picture) => picture.save(&path).map_err(|e| e.to_string())?,
        None => crate::animation::write(&path)?,
    }
    say!("{}", path.display());
    crate::manifest::record(dir, &[figure.file(k)], crate::manifest::wrote_before(dir))
}

/// A page that shows the figures in order, each under its caption.
fn index_html() -> String {
    let mut html = String::from(
        "<!doctype html>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>Chapter 15: texture mapping</title>\n\
         <style>body{font-family:sans-serif;margin:1em;line-height:1.4}\
         h1,h2,p,pre{max-width:60rem;margin-left:auto;margin-right:auto}\
         pre{overflow-x:auto}code{overflow-wrap:anywhere}\
         .fig{margin:0 auto 2em;text-align:center}\
         .fig img{max-width:100%;height:auto}</style>\n\
         <h1>Chapter 15: texture mapping</h1>\n\
         <p>Every figure below is a still; <code>cargo run --release -p viewer</code> opens the same scenes \
         in a window, to tilt with the mouse and flip between affine and correct with the space bar. \
         Each figure is scaled to fit the page, every panel in view; click one to open it alone at its \
         own size, where the labels are sharpest.</p>\n",
    );
    let mut walked = false;
    for (k, f) in FIGURES.iter().enumerate() {
        // Slides 28-29's walk through one pixel stands where the page
        // reaches slide 28: before the first figure of a later slide.
        if !walked && f.first_slide() > 28 {
            html += &one_pixel_html();
            walked = true;
        }
        let (file, command) = (f.file(k + 1), f.command_line(k + 1));
        html += &format!(
            "<h2>{}</h2>\n<p>{}</p>\n<p><code>{}</code></p>\n<div class=\"fig\"><a href=\"{}\"><img src=\"{}\" alt=\"{}\"></a></div>\n",
            title(&file),
            f.caption,
            command,
            file,
            file,
            f.caption
        );
    }
    html
}

/// The walk through one pixel of the default quad (slides 28-29), as
/// `cargo run -p rational -- --inspect 256,256` prints it: the values
/// [`rational::demo`] held when it drew that pixel.
fn one_pixel_html() -> String {
    let quad = scenes::Quad::default();
    let checks = (quad.checks, quad.checks);
    let text = rational::inspect::inspection(&quad.scene(), checks, (256, 256))
        .map_or_else(|e| e.to_string(), |i| i.text());
    let escaped = text
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    format!(
        "<h2>Slides 28-29 at one pixel: the centre of the quad, number by number</h2>\n         <p>What the rasterizer and the interpolation hold at pixel (256, 256) of the default quad: \
         its window weights &lambda;, then <code>noperspective</code>, which blends the vertices' (u, v) \
         with &lambda; as they are, and <code>smooth</code>, which blends v/w and 1/w and divides, \
         v = (&Sigma; &lambda;<sub>k</sub> v<sub>k</sub>/w<sub>k</sub>) / (&Sigma; &lambda;<sub>k</sub>/w<sub>k</sub>). \
         Every binary prints this for any pixel with <code>--inspect X,Y</code>; the viewer shows it at a clicked pixel.</p>\n\
         <p><code>cargo run -p rational -- --inspect 256,256</code></p>\n<pre>{escaped}</pre>\n"
    )
}

/// Rewrites the small figures that are committed: `docs/affine.png` for the
/// README, and each crate's `doc/figure.md`, a PNG inlined as a data URI so
/// that `cargo doc` shows it offline.
pub fn write_doc_figures(root: &Path) -> Result<(), String> {
    let comparison = figure_of(&affine::demo::COMPARISON, quad(256))?;
    let docs = root.join("docs");
    std::fs::create_dir_all(&docs).map_err(|e| e.to_string())?;
    let readme_png = docs.join("affine.png");
    comparison.save(&readme_png).map_err(|e| e.to_string())?;
    say!("{}", readme_png.display());
    let alt = "The tilted checkerboard: affine in window coordinates (left, bent) and in object coordinates (right)";
    inline(&comparison, alt, &root.join("crates/affine/doc/figure.md"))?;
    let through = figure_of(&barycentric::demo::COMPARISON, quad(256))?;
    let alt = "The tilted checkerboard through the rasterizer: window weights (left) and 3D barycentric coordinates (right)";
    inline(
        &through,
        alt,
        &root.join("crates/barycentric/doc/figure.md"),
    )?;
    let opengl = figure_of(&rational::demo::COMPARISON, quad(256))?;
    let alt = "The tilted checkerboard as OpenGL draws it: noperspective (left) and smooth (right)";
    inline(&opengl, alt, &root.join("crates/rational/doc/figure.md"))?;
    let clipped = figure_of(&clipping::demo::COMPARISON, floor(256))?;
    let alt = "The floor: divided before clipping (left), clipped with noperspective (middle) and smooth (right)";
    inline(&clipped, alt, &root.join("crates/clipping/doc/figure.md"))?;
    let stages = figure_of(&pipeline::demo::COMPARISON, floor(200))?;
    let alt = "The floor through the pipeline, stage by stage";
    inline(&stages, alt, &root.join("crates/pipeline/doc/figure.md"))?;
    // Seen close, and 208 px a panel so that the four fit rustdoc's column
    // (about 916 px) at their own size: the two mistakes visible here too.
    let bumps = figure_of(&normals::demo::COMPARISON, bumps_close(208))?;
    let alt = "The normal-mapped quad, lit: noperspective, smooth, and the two mistakes";
    inline(&bumps, alt, &root.join("crates/normals/doc/figure.md"))?;
    let sky = figure_of(&cubemap::demo::COMPARISON, skybox(256))?;
    let alt = "Looking around inside a cube map: noperspective (left) and smooth (right)";
    inline(&sky, alt, &root.join("crates/cubemap/doc/figure.md"))?;
    let mirror = plots::spheres_sized(200)?;
    let alt = "A sphere as a mirror and as glass in the procedural cube map";
    inline(&mirror, alt, &root.join("crates/reflection/doc/figure.md"))
}

fn inline(picture: &Picture, alt: &str, path: &Path) -> Result<(), String> {
    let tmp = std::env::temp_dir().join(format!("ch15-inline-{}.png", std::process::id()));
    picture.save(&tmp).map_err(|e| e.to_string())?;
    let bytes = std::fs::read(&tmp).map_err(|e| e.to_string())?;
    let _ = std::fs::remove_file(&tmp);
    let data = base64::engine::general_purpose::STANDARD.encode(bytes);
    let md = format!(
        "<!-- written by `cargo run --release -p ch15 -- doc-figures` -->\n<img alt=\"{alt}\" src=\"data:image/png;base64,{data}\">\n"
    );
    std::fs::write(path, md).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    say!("{}", path.display());
    Ok(())
}

/// The figure `comparison` draws of `view`, exactly as its binary draws
/// it for the same flags; `ch15 figure NN --texture PATH` puts the
/// student's picture on the quad and the floor (in checker colours).
fn figure_of(comparison: &dyn Comparison, mut view: View) -> Result<Picture, String> {
    let uv_scene = matches!(view.scene, SceneRequest::Quad(_) | SceneRequest::Floor(_));
    if uv_scene && view.shade != Shade::Uv {
        view.texture = TEXTURE.get().cloned();
        TEXTURE_TAKEN.store(view.texture.is_some(), std::sync::atomic::Ordering::Relaxed);
    }
    comparison.figure(&view).map_err(|e| e.to_string())
}

/// The `quad` scene, `SCENES.md`'s defaults, `side x side` panels.
fn quad(side: u32) -> View {
    View::of(SceneRequest::Quad(Quad {
        width: side,
        height: side,
        ..Quad::default()
    }))
}

/// The `floor` scene, `SCENES.md`'s defaults, `side x side` panels.
fn floor(side: u32) -> View {
    View::of(SceneRequest::Floor(Floor {
        width: side,
        height: side,
        ..Floor::default()
    }))
}

/// The `skybox` scene with the procedural cube map.
fn skybox(side: u32) -> View {
    let sky = Skybox {
        width: side,
        height: side,
        ..Skybox::default()
    };
    View::of(SceneRequest::Skybox(sky, None))
}

/// The `mirror` scene of `material` in the procedural cube map.
fn mirror(material: Material) -> View {
    View::of(SceneRequest::Mirror(
        Quad::default(),
        material,
        GLASS_ETA,
        None,
    ))
}

/// `bumps` seen close, `--tilt 40 --distance 1.9 --checks 4`, so that each
/// bevel is tens of pixels wide.
fn bumps_close(side: u32) -> View {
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
static TEXTURE_TAKEN: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_get_their_punctuation_back() {
        assert_eq!(
            title("07-slides-19-23-v-over-w-and-1-over-w-are-planes.png"),
            "7. Slides 19-23: v/w and 1/w are planes"
        );
        assert_eq!(
            title("15-slide-30-beyond-the-slides-filtering-at-grazing-angles.png"),
            "15. Slide 30: beyond the slides: filtering at grazing angles"
        );
        assert_eq!(
            title("04-slides-07-09-beyond-the-slides-the-quad-tilting.gif"),
            "4. Slides 7-9: beyond the slides: the quad tilting"
        );
    }

    /// Figures 06 and 11 say their panels are figure 02's, pixel for pixel.
    #[test]
    fn the_rasterizer_and_opengl_draw_figure_02s_panels() {
        let rgb = |comparison: &dyn Comparison| match figure_of(comparison, quad(512)).unwrap() {
            Picture::Rgb8(image) => image,
            _ => panic!("an 8-bit figure"),
        };
        let panels = |image: &image::RgbImage| {
            // The panels and the margin under them: 512 rows and 16.
            let rows = 512 + 16;
            let skip = (image.height() - rows) as usize * image.width() as usize * 3;
            image.as_raw()[skip..].to_vec()
        };
        let affine = rgb(&affine::demo::COMPARISON);
        for other in [
            rgb(&barycentric::demo::COMPARISON),
            rgb(&rational::demo::COMPARISON),
        ] {
            assert_eq!(other.width(), affine.width());
            assert!(panels(&other) == panels(&affine));
        }
        let names: Vec<&str> = FIGURES.iter().map(|f| f.name).collect();
        assert!(names[1].contains("wrong-and-right"));
        assert!(
            names[5].contains("through-the-rasterizer")
                && names[10].contains("noperspective-and-smooth")
        );
    }

    /// The README names every figure by the file `ch15` writes, and no
    /// other.
    #[test]
    fn the_readme_names_the_figures_as_written() {
        let readme = include_str!("../README.md");
        let named: std::collections::BTreeSet<&str> = readme
            .split('`')
            .filter(|w| {
                w.len() > 3
                    && w.as_bytes()[..2].iter().all(u8::is_ascii_digit)
                    && w.as_bytes()[2] == b'-'
                    && (w.ends_with(".png") || w.ends_with(".gif"))
            })
            .collect();
        let written: std::collections::BTreeSet<String> = FIGURES
            .iter()
            .enumerate()
            .map(|(k, f)| f.file(k + 1))
            .collect();
        let written: std::collections::BTreeSet<&str> =
            written.iter().map(String::as_str).collect();
        assert_eq!(named, written);
    }

    #[test]
    fn the_figures_are_in_slide_order() {
        let slides: Vec<u32> = FIGURES.iter().map(Figure::first_slide).collect();
        assert!(slides.iter().all(|&s| s >= 4), "{slides:?}");
        assert!(slides.windows(2).all(|w| w[0] <= w[1]), "{slides:?}");
    }
}
