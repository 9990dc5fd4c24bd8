//! `cargo run --release -p viewer --example doc_figure`: rewrites
//! `lectures/viewer/doc/figure.md`, the viewer's front-page figure: one
//! frame exactly as the window shows it (picture and overlay), drawn
//! without a window and inlined as a PNG so the docs show it offline.

use base64::Engine;
use scenes::SceneName;
use std::process::ExitCode;
use viewer::frame::{self, Assets};
use viewer::{Panel, State, overlay};

fn main() -> ExitCode {
    let mut state = State {
        scene: SceneName::Quad,
        panel: Panel::Split,
        help: false,
        ..State::default()
    };
    if let Some(quad) = state.view_mut().quad_mut() {
        (quad.tilt_deg, quad.fov_deg) = (70.0, 40.0);
    }
    state.resize(800, 560);
    let (w, h) = state.size();
    let assets = match Assets::load(&state) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("doc_figure: {e}");
            return ExitCode::from(2);
        }
    };
    // The overlay states the frame time; the figure's is the fifth frame's
    // (the first ones pay for cold caches and fresh pages).
    let mut drawn = Err(String::new());
    let mut start = std::time::Instant::now();
    for _ in 0..5 {
        start = std::time::Instant::now();
        drawn = frame::render(&state, &assets);
    }
    let picture = match drawn {
        Ok(p) => p,
        Err(e) => {
            eprintln!("doc_figure: {e}");
            return ExitCode::from(2);
        }
    };
    let mut buffer = vec![0u32; (w * h) as usize];
    overlay::present(&picture, &mut buffer, w, h);
    let ms = start.elapsed().as_secs_f64() * 1e3;
    let time = overlay::FrameTime {
        draw_ms: ms,
        show_ms: 0.0, // no window: nothing shown
    };
    let status = overlay::status(&state, Some(time), None);
    overlay::draw(&mut buffer, w, h, &state, &status);
    let rgb: Vec<u8> = buffer
        .iter()
        .flat_map(|p| [(p >> 16) as u8, (p >> 8) as u8, *p as u8])
        .collect();
    let mut png = Vec::new();
    let written = image::RgbImage::from_raw(w, h, rgb)
        .ok_or_else(|| "sizes disagree".to_string())
        .and_then(|img| {
            img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
                .map_err(|e| e.to_string())
        });
    if let Err(e) = written {
        eprintln!("doc_figure: {e}");
        return ExitCode::from(2);
    }
    let alt = "The viewer's window: the quad at tilt 70, affine on the left half and correct on the right, with the status over it";
    let md = format!(
        "<!-- written by `cargo run --release -p viewer --example doc_figure` -->\n<img alt=\"{alt}\" src=\"data:image/png;base64,{}\">\n",
        base64::engine::general_purpose::STANDARD.encode(&png)
    );
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/doc/figure.md");
    let tmp = format!("{path}.tmp");
    match std::fs::write(&tmp, md).and_then(|()| std::fs::rename(&tmp, path)) {
        Ok(()) => {
            println!("{path}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("doc_figure: cannot write {path}: {e}");
            ExitCode::from(2)
        }
    }
}
