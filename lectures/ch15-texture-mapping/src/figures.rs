//! The lecture's figures, in slide order.

use crate::plots;
use base64::Engine;
use canvas::Picture;
use scenes::cli::{Offer, Request, SceneName, parse};
use scenes::comparison::DrawError;
use std::path::Path;

/// One figure of the lecture.
pub struct Figure {
    /// File name under `out/ch15/`: number, slides, what it shows.
    pub file: &'static str,
    /// What a student should see in it.
    pub caption: &'static str,
    /// Draws it.
    pub draw: fn() -> Result<Picture, String>,
}

/// Every figure, in slide order.
pub const FIGURES: &[Figure] = &[
    Figure {
        file: "01-slides-07-09-wrong-and-right.png",
        caption: "The tilted checkerboard with u, v affine in window coordinates (bent) and affine in object coordinates (foreshortened).",
        draw: || compare("affine", affine::demo::comparison, &[]),
    },
    Figure {
        file: "02-slides-07-09-the-varyings-as-colour.png",
        caption: "The same two panels coloured by (u, v) itself: red grows with u, green with v.",
        draw: || compare("affine", affine::demo::comparison, &["--shade", "uv"]),
    },
    Figure {
        file: "03-slides-11-13-an-affine-function.png",
        caption: "v = a x + b y + c fixed by its values at three points, over the whole plane; and the three edge functions whose signs say which pixels the triangle covers.",
        draw: plots::affine_function,
    },
];

/// Writes every figure under `dir`, printing each path as it is written.
pub fn write_all(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for figure in FIGURES {
        let path = dir.join(figure.file);
        (figure.draw)()?.save(&path).map_err(|e| e.to_string())?;
        println!("{}", path.display());
    }
    let index = dir.join("index.html");
    std::fs::write(&index, index_html())
        .map_err(|e| format!("cannot write {}: {e}", index.display()))?;
    println!("{}", index.display());
    Ok(())
}

/// A page that shows the figures in order, each under its caption.
fn index_html() -> String {
    let mut html = String::from(
        "<!doctype html>\n<meta charset=\"utf-8\">\n<title>Chapter 15: texture mapping</title>\n\
         <style>body{font-family:sans-serif;max-width:60em;margin:2em auto}img{max-width:100%}</style>\n\
         <h1>Chapter 15: texture mapping</h1>\n",
    );
    for f in FIGURES {
        html += &format!(
            "<h2>{}</h2>\n<p>{}</p>\n<img src=\"{}\" alt=\"{}\">\n",
            f.file.trim_end_matches(".png"),
            f.caption,
            f.file,
            f.caption
        );
    }
    html
}

/// Rewrites the small figures that are committed: `docs/affine.png` for the
/// README, and each crate's `doc/figure.md`, a PNG inlined as a data URI so
/// that `cargo doc` shows it offline.
pub fn write_doc_figures(root: &Path) -> Result<(), String> {
    let small = ["--width", "256", "--height", "256"];
    let comparison = compare("affine", affine::demo::comparison, &small)?;
    let docs = root.join("docs");
    std::fs::create_dir_all(&docs).map_err(|e| e.to_string())?;
    let readme_png = docs.join("affine.png");
    comparison.save(&readme_png).map_err(|e| e.to_string())?;
    println!("{}", readme_png.display());
    let alt = "The tilted checkerboard: affine in window coordinates (left, bent) and in object coordinates (right)";
    inline(&comparison, alt, &root.join("crates/affine/doc/figure.md"))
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
    println!("{}", path.display());
    Ok(())
}

/// A comparison binary's picture for the command line `args`, exactly as
/// `cargo run -p <binary> -- <args>` draws it.
fn compare(
    binary: &'static str,
    comparison: fn(&Request) -> Result<Picture, DrawError>,
    args: &[&str],
) -> Result<Picture, String> {
    let offer = Offer {
        binary,
        about: "",
        scenes: &[SceneName::Quad],
    };
    let request = parse(&offer, args).map_err(|e| e.to_string())?;
    comparison(&request).map_err(|e| e.to_string())
}
