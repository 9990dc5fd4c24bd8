//! `cargo run --release -p viewer`: the window. Everything it shows comes
//! from the library (`viewer::frame`); this file only connects winit's
//! events to `viewer::apply` and the frame to softbuffer.

use command::CliError;
use std::num::NonZeroU32;
use std::process::ExitCode;
use std::rc::Rc;
use std::time::Instant;
use viewer::input::{key_from_winit, key_with_ctrl, repeats, scroll_lines};
use viewer::overlay::FrameTime;
use viewer::state::DrawnBy;
use viewer::{Action, Assets, Input, Pointer, State, apply, frame, overlay};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::window::{Window, WindowId};

/// `println!` that does not panic when the reader has gone.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

type Surface = softbuffer::Surface<Rc<Window>, Rc<Window>>;

struct App {
    state: State,
    assets: Assets,
    window: Option<(Rc<Window>, Surface)>,
    pointer: Pointer,
    /// How long handing the last frame to the window system took.
    last_present_ms: f64,
    message: Option<String>,
    error: Option<String>,
    /// The viewer itself asked to stop (its window then goes, normally).
    closing: bool,
    /// Whether Ctrl is held.
    ctrl: bool,
    /// The pinned pixel's inspection as text, for Ctrl+C.
    inspected: Option<String>,
    /// The clipboard, opened at the first copy (and kept: on X11 the
    /// copied text lives in the program that copied it).
    clipboard: Option<arboard::Clipboard>,
}

impl App {
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let (width, height) = self.state.size();
        let attributes = Window::default_attributes()
            .with_title("texture mapping: the viewer")
            .with_inner_size(PhysicalSize::new(width, height));
        let window = Rc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| format!("cannot open a window: {e}"))?,
        );
        let context = softbuffer::Context::new(window.clone())
            .map_err(|e| format!("cannot reach the display: {e}"))?;
        let surface = Surface::new(&context, window.clone())
            .map_err(|e| format!("cannot draw into the window: {e}"))?;
        self.window = Some((window, surface));
        Ok(())
    }

    fn redraw(&mut self) -> Result<(), String> {
        let Some((window, surface)) = &mut self.window else {
            return Ok(());
        };
        let size = window.inner_size();
        let (Some(w), Some(h)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height)) else {
            return Ok(()); // minimised
        };
        let start = Instant::now();
        let (picture, note) = frame::render_noted(&self.state, &self.assets);
        let drawn = start.elapsed();
        let showing = Instant::now();
        surface
            .resize(w, h)
            .map_err(|e| format!("cannot resize the frame buffer: {e}"))?;
        let mut buffer = surface
            .buffer_mut()
            .map_err(|e| format!("cannot draw into the window: {e}"))?;
        let waited = showing.elapsed();
        let packing = Instant::now();
        let (width, height) = (w.get(), h.get());
        let message = match &picture {
            Ok(p) => {
                overlay::present(p, &mut buffer, width, height);
                self.message.clone().or(note)
            }
            Err(e) => {
                buffer.fill(overlay::pack(canvas::BACKGROUND));
                Some(e.clone())
            }
        };
        let time = FrameTime {
            draw_ms: (drawn + packing.elapsed()).as_secs_f64() * 1e3,
            show_ms: (waited.as_secs_f64() * 1e3) + self.last_present_ms,
        };
        let status = overlay::status(&self.state, Some(time), message.as_deref());
        let below = overlay::draw(&mut buffer, width, height, &self.state, &status);
        self.inspected = None;
        if let Some(at) = self.state.pinned {
            let lines = match frame::inspect(&self.state, &self.assets, picture.as_ref().ok()) {
                Some(Ok(inspection)) => {
                    self.inspected = Some(inspection.text());
                    let sections = frame::inspected_sections(&self.state, at);
                    inspection.wrapped(sections, overlay::INSPECTOR_COLS)
                }
                Some(Err(e)) => vec![format!("pixel {at:?}: {e}")],
                None => vec![],
            };
            overlay::draw_inspector(&mut buffer, (width, height), &lines, at.0, below);
            overlay::draw_marker(&mut buffer, width, height, at);
        }
        let presenting = Instant::now();
        buffer
            .present()
            .map_err(|e| format!("cannot show the frame: {e}"))?;
        self.last_present_ms = presenting.elapsed().as_secs_f64() * 1e3;
        Ok(())
    }

    fn input(&mut self, event_loop: &ActiveEventLoop, input: Input) {
        let before = self.state.clone();
        let action = apply(&mut self.state, input);
        // `o` and `x` without OpenGL: the overlay says why, nothing changes.
        if self.state.drawn_by != DrawnBy::Cpu
            && let Err(e) = opengl::draw::renderer()
        {
            self.state.drawn_by = DrawnBy::Cpu;
            self.message = Some(format!("o, x: {e}"));
            if let Some((window, _)) = &self.window {
                window.request_redraw();
            }
            return;
        }
        match action {
            Action::Nothing => return,
            Action::Redraw => self.message = None,
            Action::Quit => {
                self.closing = true;
                return event_loop.exit();
            }
            Action::Save => self.message = Some(viewer::save::save(&self.state, &self.assets)),
            Action::Copy => self.message = Some(self.copy()),
            Action::Reload => self.message = None,
        }
        // Another scene, file or exposure: its textures read, or nothing changes.
        if !self.assets.serve(&self.state) {
            match Assets::load(&self.state) {
                Ok(assets) => self.assets = assets,
                Err(e) => (self.state, self.message) = (before, Some(e)),
            }
        }
        if let Some((window, _)) = &self.window {
            window.request_redraw();
        }
    }
}

impl App {
    /// Ctrl+C: the pinned pixel's values to the clipboard; the overlay's line.
    fn copy(&mut self) -> String {
        let Some(text) = self.inspected.clone() else {
            return "nothing to copy: click a pixel (or press i over it) to inspect it".into();
        };
        if self.clipboard.is_none() {
            match arboard::Clipboard::new() {
                Ok(c) => self.clipboard = Some(c),
                Err(e) => return format!("cannot reach the clipboard: {e}"),
            }
        }
        let clipboard = self.clipboard.as_mut().expect("opened above");
        match clipboard.set_text(text) {
            Ok(()) => "copied the inspected pixel's values".into(),
            Err(e) => format!("cannot copy: {e}"),
        }
    }

    /// The picture's pixel under window position `(x, y)`, if any.
    fn pixel_at(&self, (x, y): (f64, f64)) -> Option<(u32, u32)> {
        let (window, _) = self.window.as_ref()?;
        Pointer::pixel(x, y, window.inner_size().height)
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_none()
            && let Err(e) = self.open(event_loop)
        {
            self.error = Some(e);
            event_loop.exit();
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => {
                self.closing = true;
                event_loop.exit();
            }
            WindowEvent::Destroyed if !self.closing => {
                self.error = Some("the window was destroyed by another program".into());
                event_loop.exit();
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw() {
                    self.error = Some(e);
                    event_loop.exit();
                }
            }
            WindowEvent::Resized(size) => self.input(
                event_loop,
                Input::Resize {
                    width: size.width,
                    height: size.height,
                },
            ),
            WindowEvent::ModifiersChanged(m) => self.ctrl = m.state().control_key(),
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                let key = if self.ctrl {
                    key_with_ctrl(&event.logical_key)
                } else {
                    key_from_winit(&event.logical_key)
                };
                let Some(key) = key.filter(|&k| !event.repeat || repeats(k)) else {
                    return;
                };
                let under = self.pointer.position().and_then(|p| self.pixel_at(p));
                if let Some(input) = viewer::input::pressed(key, under) {
                    self.input(event_loop, input);
                }
            }
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => {
                let clicked = self.pointer.button(state == ElementState::Pressed);
                if let Some((i, j)) = clicked.and_then(|p| self.pixel_at(p)) {
                    self.input(
                        event_loop,
                        Input::Pin {
                            i,
                            j,
                            toggle: false,
                        },
                    );
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let Some(drag) = self.pointer.moved(position.x, position.y) {
                    self.input(event_loop, drag);
                }
            }
            WindowEvent::CursorLeft { .. } => self.pointer.left(),
            WindowEvent::DroppedFile(path) => {
                match viewer::dropped::dropped(&self.state, &path) {
                    Ok((state, assets)) => {
                        (self.state, self.assets) = (state, assets);
                        self.message = None;
                    }
                    Err(e) => self.message = Some(e),
                }
                if let Some((window, _)) = &self.window {
                    window.request_redraw();
                }
            }
            WindowEvent::MouseWheel { delta, .. } => self.input(
                event_loop,
                Input::Scroll {
                    lines: scroll_lines(delta),
                },
            ),
            _ => {}
        }
    }
}

/// Each frame allocates tens of megabytes of frame buffers and frees them.
/// glibc hands blocks that big back to the kernel at once (by `munmap`, or
/// by trimming the heap), so every frame faulted its pages in afresh and
/// zeroed them (perf: a third of the time in the kernel's page faults). The
/// quad's heat-map frame took 16.8 ms in the window; keeping freed memory
/// for reuse makes it 6.8 ms.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn keep_freed_memory() {
    // SAFETY: mallopt only sets two of glibc's malloc tunables (32 MiB is the
    // largest mmap threshold it accepts); no other thread runs yet.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn keep_freed_memory() {}

/// When the connection to the X server is lost (the server gone, the
/// viewer killed by `xkill`), Xlib calls this and would exit 1 with its
/// own lines: one line, `viewer: ...`, and exit status 2 instead.
#[cfg(target_os = "linux")]
fn on_lost_connection() {
    unsafe extern "C" fn lost(_: *mut x11_dl::xlib::Display) -> std::os::raw::c_int {
        // Xlib must not be called again; exit without unwinding into C.
        eprintln!("viewer: the connection to the X server was lost");
        std::process::exit(2)
    }
    if let Ok(xlib) = x11_dl::xlib::Xlib::open() {
        // SAFETY: sets Xlib's process-wide I/O error handler to a function
        // that never returns into Xlib; no display is open yet.
        // (x11-dl never unloads libX11, so winit's copy keeps the handler.)
        unsafe { (xlib.XSetIOErrorHandler)(Some(lost)) };
    }
}

#[cfg(not(target_os = "linux"))]
fn on_lost_connection() {}

fn main() -> ExitCode {
    keep_freed_memory();
    on_lost_connection();
    // A window system library that fails by panicking, or an exercise not
    // written yet (`--features rational/exercise`: its `todo!`), still ends
    // the viewer with one line and status 2. A frame is drawn on every core,
    // so several threads can stop at once: the first one says so and ends
    // the process; the others wait for it, silently.
    static STOPPING: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    std::panic::set_hook(Box::new(|info| {
        if STOPPING.swap(true, std::sync::atomic::Ordering::SeqCst) {
            loop {
                std::thread::park();
            }
        }
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown failure".into());
        let place = info
            .location()
            .map(|l| format!(" (at {}:{})", l.file(), l.line()))
            .unwrap_or_default();
        let first = what.lines().next().unwrap_or("");
        eprintln!("viewer: stopped: {first}{place}");
        std::process::exit(2);
    }));
    let args: Vec<String> = match std::env::args_os()
        .skip(1)
        .map(|a| a.into_string())
        .collect::<Result<_, _>>()
    {
        Ok(a) => a,
        Err(_) => return fail("an argument is not valid UTF-8"),
    };
    let state = match viewer::cli::parse(&args) {
        Ok(s) => s,
        Err(CliError::Help(text)) => {
            print!("{text}");
            return ExitCode::SUCCESS;
        }
        Err(CliError::Invalid(line)) => {
            eprintln!("{line}");
            return ExitCode::from(2);
        }
    };
    let assets = match Assets::load(&state) {
        Ok(a) => a,
        Err(e) => return fail(e),
    };
    let event_loop = match EventLoop::new() {
        Ok(l) => l,
        Err(e) => {
            return fail(format!(
                "no display to open a window on (is DISPLAY set? Wayland desktops provide it through XWayland): {}",
                without_source_location(&e.to_string())
            ));
        }
    };
    let (width, height) = state.size();
    say!("viewer: a {width} x {height} window; drag to tilt, H for the keys, S to save");
    let mut app = App {
        state,
        assets,
        window: None,
        pointer: Pointer::default(),
        last_present_ms: 0.0,
        ctrl: false,
        inspected: None,
        clipboard: None,
        message: None,
        error: None,
        closing: false,
    };
    if let Err(e) = event_loop.run_app(&mut app) {
        return fail(format!("the window's event loop failed: {e}"));
    }
    match app.error {
        Some(e) => fail(e),
        None => ExitCode::SUCCESS,
    }
}

/// winit's message without the `os error at FILE:LINE: ` it starts with.
fn without_source_location(message: &str) -> String {
    match message.strip_prefix("os error at ") {
        Some(rest) => rest
            .splitn(3, ':')
            .nth(2)
            .unwrap_or(rest)
            .trim()
            .to_string(),
        None => message.to_string(),
    }
}

/// Prints `viewer: message` on standard error and gives exit status 2.
fn fail(message: impl std::fmt::Display) -> ExitCode {
    eprintln!("viewer: {message}");
    ExitCode::from(2)
}
