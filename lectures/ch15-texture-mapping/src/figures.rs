//! The lecture's figures, in slide order.

use crate::applications;
use crate::catalogue::{
    Drawing, FIGURES, TEXTURE_TAKEN, bumps_close, figure_of, floor, quad, skybox,
};
use base64::Engine;
use canvas::Picture;
use std::path::Path;

pub use crate::catalogue::TEXTURE;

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
    let mirror = applications::spheres_sized(200)?;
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
#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalogue::Figure;
    use scenes::Comparison;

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

    /// The page in slide order: the walk through one pixel (slides 28-29)
    /// after the depth test (slide 28) and before filtering (slide 30).
    #[test]
    fn the_page_walks_one_pixel_at_slide_28() {
        let page = index_html();
        let at = |heading: &str| page.find(heading).unwrap_or_else(|| panic!("{heading}"));
        let walk = at("<h2>Slides 28-29 at one pixel");
        assert!(at("<h2>17. Slide 28: the depth test") < walk);
        assert!(walk < at("<h2>18. Slide 30: beyond the slides: filtering"));
        assert!(
            at("<h2>3. Slides 7-9") < at("<h2>4. Slides 7-9: beyond the slides: the quad tilting")
        );
    }

    #[test]
    fn the_figures_are_in_slide_order() {
        let slides: Vec<u32> = FIGURES.iter().map(Figure::first_slide).collect();
        assert!(slides.iter().all(|&s| s >= 4), "{slides:?}");
        assert!(slides.windows(2).all(|w| w[0] <= w[1]), "{slides:?}");
    }
}
