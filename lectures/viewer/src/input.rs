//! Input: the window's events as [`Input`]s, and what each does to the
//! [`State`]. Nothing here needs a window, so all of it is tested.

use crate::state::{DrawnBy, Panel, State};
use scenes::SceneName;
use winit::event::MouseScrollDelta;
use winit::keyboard::{Key as WinitKey, NamedKey};

/// One thing the student did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Input {
    /// The pointer moved by `(dx, dy)` window pixels (y down) with the button held.
    Drag {
        /// Pixels to the right.
        dx: f64,
        /// Pixels down.
        dy: f64,
    },
    /// The wheel turned by `lines` (positive: away from the student).
    Scroll {
        /// Lines (a touchpad's pixels are counted 40 to a line).
        lines: f64,
    },
    /// A key went down.
    Key(Key),
    /// Pin the inspector to the picture's pixel `(i, j)` (column from the
    /// left, row from the bottom): a click there, or `i` over it. `i` over
    /// the pixel already pinned lets it go (`toggle`).
    Pin {
        /// Column from the left.
        i: u32,
        /// Row from the bottom.
        j: u32,
        /// Let go if this pixel is the one pinned already.
        toggle: bool,
    },
    /// The window's drawable area is now `width x height` pixels.
    Resize {
        /// Pixels across.
        width: u32,
        /// Pixels down.
        height: u32,
    },
}

/// The keys the viewer knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A printable key, lower case.
    Char(char),
    /// The space bar.
    Space,
    /// An arrow key.
    Left,
    /// An arrow key.
    Right,
    /// An arrow key.
    Up,
    /// An arrow key.
    Down,
    /// Escape.
    Escape,
    /// F1.
    F1,
    /// Ctrl+C: copy the inspector's text.
    Copy,
}

/// What the program around the state must do after an input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Nothing changed.
    Nothing,
    /// The state changed: draw a new frame.
    Redraw,
    /// Save the current picture as PNG and print its command lines.
    Save,
    /// The textures changed (the exposure): load them again, then draw.
    Reload,
    /// Copy the pinned pixel's inspection to the clipboard.
    Copy,
    /// Close the window.
    Quit,
}

/// The keys and what they do, as the help overlay lists them.
pub const KEYS: &[(&str, &str)] = &[
    ("drag", "tilt the quad; look around (floor, skybox)"),
    ("wheel + -", "field of view"),
    ("arrows", "tilt or look, a degree a press"),
    ("1 2 3 4 5", "quad, floor, skybox, mirror, bumps"),
    ("space", "flip affine / correct"),
    ("[ ]", "exposure of an HDR environment, a stop a press"),
    ("a c b d", "affine, correct, both (split), difference"),
    ("t", "shading: checker, uv (bumps: lit, normal)"),
    ("f", "filter: nearest, bilinear, mipmapped"),
    ("m", "mirror: mirror or glass"),
    ("g", "bumps: green up (OpenGL) or down (DirectX)"),
    ("click, i", "inspect a pixel (i again: let go)"),
    ("ctrl+c", "copy the inspected pixel's values"),
    ("o", "draw by OpenGL (llvmpipe) or by the CPU pipeline"),
    ("x", "where OpenGL and the CPU pipeline differ"),
    ("r", "reset the camera"),
    ("s", "save PNG, print its command lines"),
    ("h F1", "this help"),
    ("q esc", "quit"),
];

/// Degrees of field of view a line of the wheel changes.
pub const FOV_PER_LINE: f32 = 2.5;
/// Smallest and largest field of view the wheel reaches, in degrees.
pub use scenes::FOV_RANGE;
/// Largest tilt reached by dragging, in degrees (`SCENES.md`: below 90).
pub use scenes::MAX_TILT;

/// What `input` does to `state`.
pub fn apply(state: &mut State, input: Input) -> Action {
    let before = state.clone();
    let action = match input {
        Input::Drag { dx, dy } => {
            drag(state, dx as f32, dy as f32);
            Action::Redraw
        }
        Input::Scroll { lines } => {
            let view = state.view_mut();
            view.set_fov_deg(view.fov_deg() - lines as f32 * FOV_PER_LINE);
            Action::Redraw
        }
        Input::Resize { width, height } => {
            let max = command::MAX_SIZE;
            if width == 0 || height == 0 {
                return Action::Nothing; // minimised: nothing to draw
            }
            let (width, height) = within_memory(width.min(max), height.min(max));
            state.resize(width, height);
            Action::Redraw
        }
        Input::Key(key) => press(state, key),
        Input::Pin { i, j, toggle } => {
            let (width, height) = state.size();
            state.pinned = match state.pinned {
                Some(p) if toggle && p == (i, j) => None,
                _ if i < width && j < height => Some((i, j)),
                p => p, // outside the picture (the window's black margin)
            };
            Action::Redraw
        }
    };
    match action {
        Action::Redraw if *state == before => Action::Nothing,
        a => a,
    }
}

/// A drag of `(dx, dy)` pixels: the view turns by that many pixels'
/// worth of degrees ([`scenes::View::degrees_per_pixel`]).
fn drag(state: &mut State, dx: f32, dy: f32) {
    let view = state.view_mut();
    let k = view.degrees_per_pixel();
    view.turn(dx * k, dy * k);
}

fn press(state: &mut State, key: Key) -> Action {
    use Key::*;
    match key {
        Char('q') | Escape => return Action::Quit,
        Char('s') => return Action::Save,
        Copy => return Action::Copy,
        Char('h') | F1 => state.help = !state.help,
        Char(c @ '1'..='5') => {
            state.scene = SceneName::ALL[c as usize - '1' as usize];
        }
        Space => {
            state.panel = match state.panel {
                Panel::Affine => Panel::Correct,
                _ => Panel::Affine,
            }
        }
        Char('a') => state.panel = Panel::Affine,
        Char('c') => state.panel = Panel::Correct,
        Char('b') => state.panel = Panel::Split,
        Char('d') => state.panel = Panel::Difference,
        Char('t') => state.view_mut().next_shade(),
        Char('f') => {
            let filters = state.filters();
            let at = filters.iter().position(|&f| f == state.filter());
            state.filter = filters[at.map_or(0, |k| (k + 1) % filters.len())];
        }
        Char('m') => state.view_mut().toggle_material(),
        Char('g') => state.view_mut().toggle_convention(),
        Char('[') | Char(']') if state.view().has_environment() => {
            let step = if key == Char(']') { 1.0 } else { -1.0 };
            let view = state.view_mut();
            view.exposure = (view.exposure + step).clamp(-20.0, 20.0);
            return Action::Reload;
        }
        Char('o') => {
            state.drawn_by = match state.drawn_by {
                DrawnBy::Cpu => DrawnBy::OpenGl,
                _ => DrawnBy::Cpu,
            }
        }
        Char('x') => {
            state.drawn_by = match state.drawn_by {
                DrawnBy::Apart => DrawnBy::Cpu,
                _ => DrawnBy::Apart,
            }
        }
        Char('r') => state.view_mut().reset_camera(),
        Char('+') | Char('=') => zoom(state.view_mut(), -5.0),
        Char('-') => zoom(state.view_mut(), 5.0),
        Up => state.view_mut().turn(0.0, -1.0),
        Down => state.view_mut().turn(0.0, 1.0),
        Left => state.view_mut().turn(-1.0, 0.0),
        Right => state.view_mut().turn(1.0, 0.0),
        Char(_) => return Action::Nothing,
    }
    Action::Redraw
}

/// The field of view widened by `deg` degrees (narrowed where negative).
fn zoom(view: &mut scenes::View, deg: f32) {
    view.set_fov_deg(view.fov_deg() + deg);
}

/// What pressing `key` asks, the pointer over the picture's pixel
/// `under` (if it is): `i` pins the inspector there (or lets it go), and
/// means nothing away from the picture; every other key is itself.
pub fn pressed(key: Key, under: Option<(u32, u32)>) -> Option<Input> {
    match (key, under) {
        (Key::Char('i'), Some((i, j))) => Some(Input::Pin { i, j, toggle: true }),
        (Key::Char('i'), None) => None,
        (key, _) => Some(Input::Key(key)),
    }
}

/// The key a window's key event names, if the viewer knows it.
pub fn key_from_winit(key: &WinitKey) -> Option<Key> {
    match key {
        WinitKey::Named(NamedKey::Space) => Some(Key::Space),
        WinitKey::Named(NamedKey::ArrowLeft) => Some(Key::Left),
        WinitKey::Named(NamedKey::ArrowRight) => Some(Key::Right),
        WinitKey::Named(NamedKey::ArrowUp) => Some(Key::Up),
        WinitKey::Named(NamedKey::ArrowDown) => Some(Key::Down),
        WinitKey::Named(NamedKey::Escape) => Some(Key::Escape),
        WinitKey::Named(NamedKey::F1) => Some(Key::F1),
        WinitKey::Character(text) => {
            let mut chars = text.chars();
            match (chars.next(), chars.next()) {
                (Some(' '), None) => Some(Key::Space),
                (Some(c), None) => Some(Key::Char(c.to_ascii_lowercase())),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The key a window's key event names while Ctrl is held: Ctrl+C copies;
/// the rest mean nothing to the viewer (Ctrl+C must not also show the
/// correct panel).
pub fn key_with_ctrl(key: &WinitKey) -> Option<Key> {
    match key {
        WinitKey::Character(text) if text.eq_ignore_ascii_case("c") => Some(Key::Copy),
        _ => None,
    }
}

/// Whether holding `key` down repeats it (the arrows and the field of view do; toggles do not).
pub fn repeats(key: Key) -> bool {
    matches!(
        key,
        Key::Left | Key::Right | Key::Up | Key::Down | Key::Char('+' | '=' | '-')
    )
}

/// The wheel's turn in lines.
pub fn scroll_lines(delta: MouseScrollDelta) -> f64 {
    match delta {
        MouseScrollDelta::LineDelta(_, y) => y as f64,
        MouseScrollDelta::PixelDelta(p) => p.y / 40.0,
    }
}

/// The left button and the pointer's last position: turns motion into
/// drags, and a press and release without motion into a click.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pointer {
    held: bool,
    dragged: bool,
    last: Option<(f64, f64)>,
}

impl Pointer {
    /// The left button went down (`true`) or up; released where it was
    /// pressed, it clicked there: the position, window pixels (y down).
    pub fn button(&mut self, pressed: bool) -> Option<(f64, f64)> {
        let clicked = self.held && !pressed && !self.dragged;
        self.held = pressed;
        if pressed {
            self.dragged = false;
        }
        if clicked { self.last } else { None }
    }

    /// Where the pointer is, window pixels (y down), if it is in the window.
    pub fn position(&self) -> Option<(f64, f64)> {
        self.last
    }

    /// The pointer is at `(x, y)`: a drag by the motion since the last
    /// position, if the button is held.
    pub fn moved(&mut self, x: f64, y: f64) -> Option<Input> {
        let last = self.last.replace((x, y));
        match (self.held, last) {
            (true, Some((x0, y0))) if (x, y) != (x0, y0) => {
                self.dragged = true;
                Some(Input::Drag {
                    dx: x - x0,
                    dy: y - y0,
                })
            }
            _ => None,
        }
    }

    /// The picture's pixel under window position `(x, y)` (y down) in a
    /// window `height` pixels high: the picture's row 0 is the window's
    /// bottom row.
    pub fn pixel(x: f64, y: f64, height: u32) -> Option<(u32, u32)> {
        let (x, y) = (x.floor(), y.floor());
        let inside = x >= 0.0 && y >= 0.0 && y < height as f64;
        inside.then(|| (x as u32, height - 1 - y as u32))
    }

    /// The pointer left the window: the next motion starts afresh.
    pub fn left(&mut self) {
        self.last = None;
    }
}

/// A window's size scaled down, if need be, so that its heaviest view
/// stays within the memory a request may take ([`command::MAX_REQUEST_BYTES`]
/// less its inputs, at [`crate::cli::VIEW_BYTES_PER_PIXEL`]); the rest of
/// the window stays black.
pub fn within_memory(width: u32, height: u32) -> (u32, u32) {
    let budget = (command::MAX_REQUEST_BYTES - command::INPUT_BYTES) as f64;
    let need = width as f64 * height as f64 * f64::from(crate::cli::VIEW_BYTES_PER_PIXEL);
    if need <= budget {
        return (width, height);
    }
    let k = (budget / need).sqrt();
    let scaled = |n: u32| ((n as f64 * k).floor() as u32).max(1);
    (scaled(width), scaled(height))
}
