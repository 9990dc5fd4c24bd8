//! `cargo bench -p viewer --bench llvmpipe`: every view of the viewer's
//! frame bench drawn by the CPU pipeline and by Mesa's llvmpipe, each on
//! one thread and on two, side by side in one run, and printed as a
//! table (medians of 20 frames after 3 unmeasured, in ms).
//!
//! - CPU: `frame::render`, the picture in memory (no overlay), with the
//!   workspace's threads set to 1 or 2.
//! - llvmpipe: the view's GL objects made once, then each frame its passes
//!   drawn and `glFinish`; and with `glReadPixels`, the picture in memory
//!   as the viewer's `o` needs it. `LP_NUM_THREADS` is read once, when the
//!   driver starts, so each thread count is its own process: this program
//!   started again with `--gl-child` and asked view by view.
//!
//! The size is the viewer's window, 1024 x 768, or `LLVMPIPE_BENCH_SIZE`
//! (`1920x1080`). The heat map (`d`) is the CPU's alone and left out.

use scenes::{SceneName, Shade};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use viewer::frame::{self, Assets};
use viewer::{Filter, Panel, State};

const FRAMES: usize = 20;

/// Every view of `benches/frame.rs` but the heat map: its name and state.
fn views() -> Vec<(String, State)> {
    let (w, h) = std::env::var("LLVMPIPE_BENCH_SIZE")
        .ok()
        .and_then(|s| {
            let (w, h) = s.split_once('x')?;
            Some((w.parse().ok()?, h.parse().ok()?))
        })
        .unwrap_or((1024, 768));
    let mut out = Vec::new();
    let mut view = |name: &str, scene: SceneName, panel: Panel, filter: Filter| {
        let mut state = State {
            scene,
            panel,
            filter,
            ..State::default()
        };
        if state.view().has_texture() {
            state.view_mut().shade = Shade::Checker;
        }
        state.resize(w, h);
        out.push((
            format!("{name} {}", viewer::state::name_of_scene(scene)),
            state,
        ));
    };
    for scene in SceneName::ALL {
        view("correct", scene, Panel::Correct, Filter::Nearest);
        view("affine", scene, Panel::Affine, Filter::Nearest);
        view("split", scene, Panel::Split, Filter::Nearest);
    }
    for scene in [
        SceneName::Quad,
        SceneName::Floor,
        SceneName::Skybox,
        SceneName::Mirror,
    ] {
        view("bilinear", scene, Panel::Correct, Filter::Bilinear);
    }
    for scene in [SceneName::Quad, SceneName::Floor] {
        view("mipmapped", scene, Panel::Correct, Filter::Mipmapped);
    }
    out
}

fn median(mut times: Vec<Duration>) -> f64 {
    times.sort();
    times[times.len() / 2].as_secs_f64() * 1e3
}

/// The GL child: reads a view's number a line, answers with the medians
/// of its frames, `finish readback` in ms (or `error ...`).
fn child() {
    let views = views();
    let stdin = std::io::stdin();
    for line in stdin.lock().lines().map_while(Result::ok) {
        let Ok(k) = line.trim().parse::<usize>() else {
            break;
        };
        let (_, state) = &views[k];
        let answer = (|| -> Result<String, String> {
            let assets = Assets::load(state)?;
            let gl = opengl::live::LiveGl {
                view: state.view(),
                mipmap: assets.mipmap(),
            };
            let prepared = gl.prepared(state.filter()).map_err(|e| e.to_string())?;
            let passes = match state.panel {
                Panel::Affine => opengl::draw::Passes::Whole(scenes::Interpolation::NoPerspective),
                Panel::Split => opengl::draw::Passes::Split,
                _ => opengl::draw::Passes::Whole(scenes::Interpolation::Smooth),
            };
            let time = |read_back| {
                opengl::draw::time_frames(prepared.clone(), passes, FRAMES, read_back)
                    .map(median)
                    .map_err(|e| e.to_string())
            };
            Ok(format!("{:.2} {:.2}", time(false)?, time(true)?))
        })()
        .unwrap_or_else(|e| format!("error {e}"));
        println!("{answer}");
        let _ = std::io::stdout().flush();
    }
}

fn main() {
    if std::env::args().any(|a| a == "--gl-child") {
        return child();
    }
    let exe = std::env::current_exe().expect("this program");
    let mut children: Vec<_> = [1, 2]
        .into_iter()
        .map(|threads| {
            let mut c = Command::new(&exe)
                .arg("--gl-child")
                .env("LP_NUM_THREADS", threads.to_string())
                .stdin(Stdio::piped())
                .stdout(Stdio::piped())
                .spawn()
                .expect("the GL child starts");
            let out = BufReader::new(c.stdout.take().expect("piped"));
            (c, out)
        })
        .collect();
    let renderer = opengl::draw::renderer().unwrap_or_else(|e| format!("no OpenGL: {e}"));
    let views = views();
    let (w, h) = views[0].1.size();
    println!(
        "{w} x {h}, medians of {FRAMES} frames (ms); llvmpipe: {renderer}; GL: draw + glFinish / + glReadPixels"
    );
    println!();
    println!(
        "| view | CPU, 1 thread | CPU, 2 | llvmpipe, 1 thread | llvmpipe, 2 | CPU 2 / llvmpipe 2 (read back) |"
    );
    println!("| --- | --- | --- | --- | --- | --- |");
    for (k, (name, state)) in views.iter().enumerate() {
        let assets = Assets::load(state).expect("procedural textures");
        let cpu: Vec<f64> = [1, 2]
            .into_iter()
            .map(|t| {
                canvas::parallel::with_threads(t, || {
                    let _ = frame::render(state, &assets);
                    let _ = frame::render(state, &assets);
                    median(
                        (0..FRAMES)
                            .map(|_| {
                                let start = Instant::now();
                                std::hint::black_box(frame::render(state, &assets).expect("drawn"));
                                start.elapsed()
                            })
                            .collect(),
                    )
                })
            })
            .collect();
        let gl: Vec<String> = children
            .iter_mut()
            .map(|(c, out)| {
                let stdin = c.stdin.as_mut().expect("piped");
                writeln!(stdin, "{k}").expect("the child reads");
                let mut line = String::new();
                out.read_line(&mut line).expect("the child answers");
                line.trim().to_string()
            })
            .collect();
        let read_back = |s: &str| s.split(' ').nth(1).and_then(|x| x.parse::<f64>().ok());
        let ratio = read_back(&gl[1]).map_or("-".to_string(), |g| format!("{:.2}", cpu[1] / g));
        let cell = |s: &str| s.replace(' ', " / ");
        println!(
            "| {name} | {:.2} | {:.2} | {} | {} | {ratio} |",
            cpu[0],
            cpu[1],
            cell(&gl[0]),
            cell(&gl[1])
        );
    }
    for (mut c, _) in children {
        drop(c.stdin.take());
        let _ = c.wait();
    }
}
