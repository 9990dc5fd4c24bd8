//! The real window, under Xvfb: the viewer opens, draws, takes a drag and
//! keys from xdotool, saves what it shows, and what it saved is what the
//! screen shows and what the printed command line draws.
//!
//! Needs Xvfb, xdotool and xwd (Debian: `xvfb xdotool x11-apps`), so it is
//! ignored by the default `cargo test`; `.ci/xvfb-smoke` installs them and
//! runs it with `--ignored`.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

/// Kills the child when dropped, so a failed assertion leaves no process.
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// A display number no other X server uses, and that no other test of
/// this run has been given (the tests run in parallel: two of them once
/// found the same number free and shared one server).
fn free_display() -> u32 {
    static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(90);
    loop {
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        assert!(n < 400, "no free X display number");
        if !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists()
            && !Path::new(&format!("/tmp/.X{n}-lock")).exists()
        {
            return n;
        }
    }
}

/// How the viewer exited, within 10 s (else the test fails: `what`).
fn exit_of(viewer: &mut Killed, what: &str) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = viewer.0.try_wait().expect("waits") {
            return status;
        }
        assert!(start.elapsed() < Duration::from_secs(10), "{what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// An X server of its own for one test, and its display name.
fn xvfb() -> (Killed, String) {
    let n = free_display();
    let display = format!(":{n}");
    let server = Killed(
        Command::new("Xvfb")
            .args([&display, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb runs (Debian package xvfb)"),
    );
    let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
    wait_for("Xvfb", Duration::from_secs(20), || socket.exists());
    (server, display)
}

fn wait_for(what: &str, timeout: Duration, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .args(args)
        .env("DISPLAY", display)
        .output()
        .expect("xdotool runs (Debian package xdotool)");
    assert!(
        out.status.success(),
        "xdotool {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

fn line(lines: &Receiver<String>, starting: &str) -> String {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        let l = lines
            .recv_timeout(left)
            .unwrap_or_else(|_| panic!("the viewer did not print a line starting {starting:?}"));
        if l.trim_start().starts_with(starting) {
            return l;
        }
    }
}

/// A left-button drag from `from` to `to` (window pixels), in `steps` moves.
fn drag(display: &str, window: &str, from: (u32, u32), to: (u32, u32), steps: u32) {
    let at = |(x, y): (u32, u32)| [x.to_string(), y.to_string()];
    let [x, y] = at(from);
    xdotool(
        display,
        &["mousemove", "--window", window, &x, &y, "mousedown", "1"],
    );
    for k in 1..=steps {
        let f =
            |a: u32, b: u32| (a as i64 + (b as i64 - a as i64) * k as i64 / steps as i64) as u32;
        let [x, y] = at((f(from.0, to.0), f(from.1, to.1)));
        xdotool(display, &["mousemove", "--window", window, &x, &y]);
        std::thread::sleep(Duration::from_millis(20));
    }
    xdotool(display, &["mouseup", "1"]);
}

/// The window's pixels as the X server shows them.
fn screenshot(display: &str, window: &str) -> (u32, u32, Vec<[u8; 3]>) {
    let dump = Command::new("xwd")
        .args(["-id", window, "-silent"])
        .env("DISPLAY", display)
        .output()
        .expect("xwd runs (Debian package x11-apps)");
    assert!(
        dump.status.success(),
        "xwd: {}",
        String::from_utf8_lossy(&dump.stderr)
    );
    read_xwd(&dump.stdout)
}

/// Screenshots until `shown` holds of one (the window draws when it gets to
/// it, later on a loaded machine), or 20 s have passed; the last one.
fn screen_when(
    display: &str,
    window: &str,
    shown: impl Fn(u32, u32, &[[u8; 3]]) -> bool,
) -> (u32, u32, Vec<[u8; 3]>) {
    let start = Instant::now();
    loop {
        let (w, h, screen) = screenshot(display, window);
        if shown(w, h, &screen) || start.elapsed() > Duration::from_secs(20) {
            return (w, h, screen);
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// The arguments of a printed `cargo run ... -- ARGS` line.
fn args_of(line: &str) -> Vec<String> {
    let (_, args) = line.split_once(" -- ").expect("a cargo run line");
    args.split_whitespace().map(str::to_string).collect()
}

/// An xwd dump (32 bits a pixel, masks 0xff0000, 0xff00, 0xff) as RGB rows, top down.
fn read_xwd(bytes: &[u8]) -> (u32, u32, Vec<[u8; 3]>) {
    let field = |k: usize| u32::from_be_bytes(bytes[4 * k..4 * k + 4].try_into().expect("4 bytes"));
    let (header, width, height) = (field(0) as usize, field(4), field(5));
    let (byte_order, bits, stride, colours) = (field(7), field(11), field(12) as usize, field(19));
    assert_eq!(bits, 32, "32 bits a pixel");
    assert_eq!((field(14), field(15), field(16)), (0xff0000, 0xff00, 0xff));
    let start = header + 12 * colours as usize;
    let mut pixels = Vec::new();
    for y in 0..height as usize {
        for x in 0..width as usize {
            let at = start + y * stride + 4 * x;
            let p: [u8; 4] = bytes[at..at + 4].try_into().expect("4 bytes");
            let v = if byte_order == 0 {
                u32::from_le_bytes(p)
            } else {
                u32::from_be_bytes(p)
            };
            pixels.push([(v >> 16) as u8, (v >> 8) as u8, v as u8]);
        }
    }
    (width, height, pixels)
}

#[test]
#[ignore = "opens a real window: needs Xvfb, xdotool, xwd (.ci/xvfb-smoke)"]
fn the_real_window_draws_takes_a_drag_and_saves_what_it_shows() {
    let (_xvfb, display) = xvfb();

    let dir = std::env::temp_dir().join(format!("viewer-xvfb-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let mut child = Command::new(env!("CARGO_BIN_EXE_viewer"))
        .args(["--scene", "quad", "--tilt", "40"])
        .current_dir(&dir)
        .env("DISPLAY", &display)
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("the viewer starts");
    let stdout = child.stdout.take().expect("piped");
    let mut viewer = Killed(child);
    let (send, lines) = channel();
    std::thread::spawn(move || {
        for l in BufReader::new(stdout).lines().map_while(Result::ok) {
            if send.send(l).is_err() {
                break;
            }
        }
    });
    line(&lines, "viewer: a 1024 x 768 window");
    let window = xdotool(
        &display,
        &["search", "--sync", "--name", "texture mapping: the viewer"],
    );
    let window = window.lines().next().expect("one window").to_string();
    std::thread::sleep(Duration::from_millis(500)); // the first frame
    xdotool(&display, &["windowfocus", "--sync", &window]);

    // Drag 128 pixels up: 128 * 180 / 768 = 30 degrees less tilt.
    drag(&display, &window, (512, 500), (512, 372), 8);
    xdotool(&display, &["key", "space"]); // correct -> affine
    std::thread::sleep(Duration::from_millis(300));
    xdotool(&display, &["key", "s"]);
    let saved = line(&lines, "saved ");
    let this_view = line(&lines, "this view:");
    let same = line(&lines, "same pixels:");
    assert!(
        this_view.contains("--tilt 10 ") && this_view.contains("--panel affine"),
        "{this_view}"
    );

    let path = dir.join(saved.trim_start_matches("saved ").trim());
    let png = image::open(&path).expect("the saved PNG reads").to_rgb8();
    assert_eq!(png.dimensions(), (1024, 768));

    // What the printed command line draws is the saved PNG.
    let args = args_of(&same);
    assert!(same.contains("-p pipeline"), "{same}");
    let comparison = &pipeline::demo::COMPARISON;
    let request = command::parse(&scenes::Comparison::offer(comparison), &args)
        .expect("the printed flags parse");
    let drawn = command::draw(comparison, &request).expect("drawn");
    assert!(
        drawn == canvas::Picture::Rgb8(png.clone()),
        "{same} draws another picture"
    );

    // What the screen shows is the saved PNG, below the overlay.
    let below_overlay = 200;
    let differ = |w: u32, h: u32, screen: &[[u8; 3]]| {
        (below_overlay..h.min(768))
            .flat_map(|y| (0..w.min(1024)).map(move |x| (x, y)))
            .filter(|&(x, y)| screen[(y * w + x) as usize] != png.get_pixel(x, y).0)
            .count()
    };
    let (w, h, screen) = screen_when(&display, &window, |w, h, s| differ(w, h, s) == 0);
    assert_eq!((w, h), (1024, 768));
    assert_eq!(
        differ(w, h, &screen),
        0,
        "pixels on screen that differ from the saved PNG"
    );
    let checks = png
        .pixels()
        .filter(|p| p.0 == canvas::LIGHT || p.0 == canvas::DARK)
        .count();
    assert!(
        checks > 50_000,
        "the checkerboard is on screen ({checks} pixels)"
    );

    // Another scene and panel: the viewer's own printed line draws the saved PNG.
    xdotool(&display, &["key", "3"]); // skybox
    drag(&display, &window, (300, 300), (360, 330), 3);
    xdotool(&display, &["key", "d"]); // the heat map
    std::thread::sleep(Duration::from_millis(300));
    xdotool(&display, &["key", "s"]);
    let saved = line(&lines, "saved ");
    let this_view = line(&lines, "this view:");
    line(&lines, "(no comparison binary draws this panel");
    assert!(this_view.contains("--scene skybox") && this_view.contains("--panel difference"));
    assert!(
        !this_view.contains("--yaw 30 "),
        "the drag turned the sky: {this_view}"
    );
    let state = viewer::cli::parse(&args_of(&this_view)).expect("the printed line parses");
    let assets = viewer::Assets::load(&state).expect("procedural textures");
    let again = viewer::frame::picture(&state, &assets).expect("drawn");
    let path = dir.join(saved.trim_start_matches("saved ").trim());
    let png = image::open(&path).expect("the saved PNG reads").to_rgb8();
    assert!(
        again == canvas::Picture::Rgb8(png),
        "{this_view} draws another picture"
    );

    // The help overlay: the keys' lines in light ink over a darkened box.
    xdotool(&display, &["key", "h"]);
    let ink = |w: u32, screen: &[[u8; 3]]| {
        (200..420u32)
            .flat_map(|y| (0..600u32).map(move |x| (x, y)))
            .filter(|&(x, y)| screen[(y * w + x) as usize] == [0xf0, 0xf0, 0xf0])
            .count()
    };
    let (w, _, screen) = screen_when(&display, &window, |w, _, s| ink(w, s) > 3000);
    let ink = ink(w, &screen);
    assert!(
        ink > 3000,
        "the help's text is on screen ({ink} ink pixels)"
    );

    xdotool(&display, &["key", "q"]);
    let status = exit_of(&mut viewer, "q closes the window");
    assert!(status.success(), "{status}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Losing the window to another program (`xdotool windowclose`), being
/// killed from the X server (`xkill`, `xdotool windowkill`) and losing the
/// server itself each end the viewer with one line, `viewer: ...`, and
/// exit status 2 (Xlib alone would print its own lines and exit 1, and a
/// destroyed window left the viewer running without one).
#[test]
#[ignore = "opens a real window: needs Xvfb and xdotool (.ci/xvfb-smoke)"]
fn a_lost_window_or_display_is_one_line_and_exit_2() {
    for how in ["windowclose", "windowkill", "the server"] {
        let (mut xvfb, display) = xvfb();
        let (mut viewer, window) = open_viewer(&display, &["--scene", "quad"], Stdio::piped());
        match how {
            "the server" => {
                let _ = xvfb.0.kill();
                let _ = xvfb.0.wait();
            }
            _ => {
                xdotool(&display, &[how, &window]);
            }
        }
        let status = exit_of(&mut viewer, &format!("{how}: the viewer stops"));
        let mut stderr = String::new();
        use std::io::Read;
        viewer
            .0
            .stderr
            .take()
            .expect("piped")
            .read_to_string(&mut stderr)
            .expect("read");
        assert_eq!(status.code(), Some(2), "{how}: {status} {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{how}: {stderr}");
        assert!(stderr.starts_with("viewer: "), "{how}: {stderr}");
    }
}

/// The viewer started on `display` with `args` (its standard error to
/// `stderr`), once its window is up and has drawn: it and the window's id.
fn open_viewer(display: &str, args: &[&str], stderr: Stdio) -> (Killed, String) {
    let viewer = Killed(
        Command::new(env!("CARGO_BIN_EXE_viewer"))
            .args(args)
            .env("DISPLAY", display)
            .env_remove("WAYLAND_DISPLAY")
            .stdout(Stdio::null())
            .stderr(stderr)
            .spawn()
            .expect("the viewer starts"),
    );
    let window = xdotool(
        display,
        &["search", "--sync", "--name", "texture mapping: the viewer"],
    );
    let window = window.lines().next().expect("one window").to_string();
    std::thread::sleep(Duration::from_millis(500)); // the first frame
    (viewer, window)
}

/// The clipboard's text, through xclip (`None` while nothing is there).
fn clipboard(display: &str) -> Option<String> {
    let out = Command::new("xclip")
        .args(["-o", "-selection", "clipboard"])
        .env("DISPLAY", display)
        .output()
        .expect("xclip runs (Debian package xclip)");
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The line of `text` that starts (after its indent) with `label`.
fn line_of<'a>(text: &'a str, label: &str) -> &'a str {
    text.lines()
        .find(|l| l.trim_start().starts_with(label))
        .unwrap_or_else(|| panic!("no line {label:?} in\n{text}"))
}

/// The pixel inspector in the real window: a click pins a pixel, marks it
/// and shows its panel; Ctrl+C copies the values, which are the pipeline
/// binary's `--inspect` at that pixel; a drag keeps the same pixel and
/// its values change; `i` over it lets it go.
#[test]
#[ignore = "opens a real window: needs Xvfb, xdotool, xwd, xclip (.ci/xvfb-smoke)"]
fn a_click_pins_a_pixel_and_ctrl_c_copies_its_values() {
    let (_xvfb, display) = xvfb();
    let args = ["--scene", "quad", "--tilt", "40"];
    let (mut viewer, window) = open_viewer(&display, &args, Stdio::inherit());
    xdotool(&display, &["windowfocus", "--sync", &window]);

    // Window (600, 400), y down, is the picture's pixel (600, 767 - 400).
    xdotool(
        &display,
        &["mousemove", "--window", &window, "600", "400", "click", "1"],
    );
    let ring = |w: u32, s: &[[u8; 3]]| {
        let at = |x: u32, y: u32| s[(y * w + x) as usize];
        at(603, 400) == [255; 3] && at(597, 400) == [255; 3] && at(605, 400) == [0; 3]
    };
    let (w, _, screen) = screen_when(&display, &window, |w, _, s| ring(w, s));
    assert!(ring(w, &screen), "the pinned pixel is marked");
    // The panel, on the left half (away from the pixel): its light ink.
    let ink = (150..500u32)
        .flat_map(|y| (8..450u32).map(move |x| (x, y)))
        .filter(|&(x, y)| screen[(y * w + x) as usize] == [0xf0; 3])
        .count();
    assert!(
        ink > 5000,
        "the inspector's text is on screen ({ink} ink pixels)"
    );

    xdotool(&display, &["key", "ctrl+c"]);
    let start = Instant::now();
    let copied = loop {
        match clipboard(&display) {
            Some(t) if t.starts_with("pixel (600, 367)") => break t,
            _ if start.elapsed() > Duration::from_secs(10) => panic!("nothing copied"),
            _ => std::thread::sleep(Duration::from_millis(100)),
        }
    };
    // What `pipeline --inspect 600,367` prints for this view (its main's own call).
    let comparison = &pipeline::demo::COMPARISON;
    let args = ["--tilt", "40", "--width", "1024", "--height", "768"];
    let request = command::parse(&scenes::Comparison::offer(comparison), args).expect("parses");
    let printed = scenes::Comparison::inspect(comparison, &request.view, (600, 367))
        .expect("inspects")
        .expect("inspected")
        .text();
    for label in ["(u, v) = (u/w, v/w) / (1/w)", "window weights", "1/w = "] {
        assert_eq!(line_of(&copied, label), line_of(&printed, label), "{label}");
    }

    // A drag tilts the quad; the same pixel stays pinned, its values change.
    drag(&display, &window, (200, 500), (200, 420), 4);
    std::thread::sleep(Duration::from_millis(300));
    let (w, _, screen) = screen_when(&display, &window, |w, _, s| ring(w, s));
    assert!(ring(w, &screen), "still marked after the drag");
    xdotool(&display, &["key", "ctrl+c"]);
    let start = Instant::now();
    let uv = "(u, v) = (u/w, v/w) / (1/w)";
    let after = loop {
        match clipboard(&display) {
            Some(t)
                if t.starts_with("pixel (600, 367)") && line_of(&t, uv) != line_of(&copied, uv) =>
            {
                break t;
            }
            _ if start.elapsed() > Duration::from_secs(10) => {
                panic!("the values did not follow the drag")
            }
            _ => std::thread::sleep(Duration::from_millis(100)),
        }
    };
    assert!(after.contains("smooth (correct)"), "{after}");

    // `i` over the pinned pixel lets it go.
    xdotool(&display, &["mousemove", "--window", &window, "600", "400"]);
    xdotool(&display, &["key", "i"]);
    let (w, _, screen) = screen_when(&display, &window, |w, _, s| !ring(w, s));
    assert!(!ring(w, &screen), "let go: no mark");

    xdotool(&display, &["key", "q"]);
    let status = exit_of(&mut viewer, "q closes the window");
    assert!(status.success(), "{status}");
}
