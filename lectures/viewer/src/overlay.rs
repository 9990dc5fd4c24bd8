//! What goes on the screen: the picture packed into the window's frame
//! buffer, and the small text overlays over it (not part of the picture,
//! never saved).

use crate::input::KEYS;
use crate::state::{Panel, State, name_of_filter, name_of_shade};
use canvas::Raster;

/// The frame time above which the overlay says 60 fps is not kept, in ms.
pub const FRAME_BUDGET_MS: f64 = 1000.0 / 60.0;

/// `0RGB`, the pixel format the window's frame buffer takes.
#[inline(always)]
pub fn pack([r, g, b]: [u8; 3]) -> u32 {
    (r as u32) << 16 | (g as u32) << 8 | b as u32
}

/// The picture into a `width x height` frame buffer whose first row is the
/// window's top (window coordinates put row 0 at the bottom); what does
/// not fit is cut, what the picture does not cover is black.
///
/// In the AVX2 build where the processor has it ([`canvas::widest`]):
/// its byte shuffles pack eight pixels a step, where the baseline build
/// takes each byte alone (one thread, 1024 x 768: 7.9 against 2.3
/// million instructions a frame).
pub fn present(picture: &Raster<[u8; 3]>, buffer: &mut [u32], width: u32, height: u32) {
    let (w, h) = (width as usize, height as usize);
    if w == 0 {
        return; // a window with no columns (minimized) has no rows to fill
    }
    // The rows shared out among the threads, each a run of whole rows,
    // each thread in this thread's build.
    let level = canvas::widest::level();
    let rows_each = h.div_ceil(canvas::parallel::threads()).max(1);
    let end = (w * h).min(buffer.len());
    let parts: Vec<_> = buffer[..end]
        .chunks_mut(rows_each * w)
        .map(std::sync::Mutex::new)
        .collect();
    canvas::parallel::each(parts.len(), |k| {
        let mut part = parts[k]
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        let first = k * rows_each;
        canvas::widest::at(
            level,
            #[inline(always)]
            || present_rows(picture, &mut part, w, h, first),
        );
    });
}

/// [`present`]'s loop over `rows`, the window's rows from `first` down,
/// to be compiled in either build.
#[inline(always)]
fn present_rows(picture: &Raster<[u8; 3]>, rows: &mut [u32], w: usize, h: usize, first: usize) {
    for (y, row) in rows.chunks_exact_mut(w).enumerate() {
        let j = h - 1 - (first + y);
        if j < picture.height() as usize {
            let src = picture.row(j as u32);
            let n = src.len().min(w);
            for (dst, &p) in row[..n].iter_mut().zip(&src[..n]) {
                *dst = pack(p);
            }
            row[n..].fill(0);
        } else {
            row.fill(0);
        }
    }
}

/// A number of degrees for the overlay: to a tenth, without a trailing `.0`.
pub fn deg(x: f32) -> String {
    let tenth = format!("{x:.1}");
    tenth.strip_suffix(".0").unwrap_or(&tenth).to_string()
}

/// How long a frame took, in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTime {
    /// Drawing the picture and packing it into the window's buffer.
    pub draw_ms: f64,
    /// Handing the buffer to the window system and waiting for it (the
    /// frame before's, since the overlay is drawn before it is shown).
    pub show_ms: f64,
}

impl FrameTime {
    /// The whole frame.
    pub fn total_ms(&self) -> f64 {
        self.draw_ms + self.show_ms
    }
}

/// The status lines: the scene and its numbers, the panel, the shading
/// and filter, the frame time (and whether 60 fps is kept), a message.
pub fn status(state: &State, time: Option<FrameTime>, message: Option<&str>) -> Vec<String> {
    let scene = state.view().caption();
    let varying = state.scene.varying();
    let panel = match state.panel {
        Panel::Affine => format!("affine: {varying} noperspective (wrong)"),
        Panel::Correct => format!("correct: {varying} smooth, (v/w) / (1/w)"),
        Panel::Split => "split: affine (left) | correct (right)".to_string(),
        Panel::Difference if state.view().has_environment() => {
            "angle between lookups: red 1/10, yellow 1, white 10 deg".to_string()
        }
        Panel::Difference => {
            "|uv_affine - uv_correct|: red 1/10, yellow 1, white 10 checks".to_string()
        }
    };
    let texture = match (state.shade(), state.filter()) {
        (Some(shade), filter) if state.filters().len() > 1 => {
            format!(
                "shade {}, filter {}",
                name_of_shade(shade),
                name_of_filter(filter)
            )
        }
        (Some(shade), _) => format!("shade {}", name_of_shade(shade)),
        (None, filter) => format!("cube map, filter {}", name_of_filter(filter)),
    };
    let time = match time {
        None => "frame: -".to_string(),
        Some(t) => {
            let ms = t.total_ms();
            let parts = format!("draw {:.1} + show {:.1}", t.draw_ms, t.show_ms);
            if ms > FRAME_BUDGET_MS {
                format!(
                    "frame {ms:.1} ms ({parts}): {:.0} fps, below 60",
                    1000.0 / ms
                )
            } else {
                format!("frame {ms:.1} ms ({parts}): 60 fps kept")
            }
        }
    };
    let mut lines = vec![scene, panel];
    if state.panel == Panel::Difference {
        lines.push("magenta: covered in one panel only".to_string());
    }
    lines.extend([texture, time]);
    if let Some(m) = message {
        lines.push(m.to_string());
    }
    if !state.help {
        lines.push("H: the keys".to_string());
    }
    lines
}

/// The help overlay's lines: every key and what it does.
pub fn help_lines() -> Vec<String> {
    let width = KEYS.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    KEYS.iter()
        .map(|(k, what)| format!("{k:width$}  {what}"))
        .collect()
}

/// The glyphs' size for a box of `cols` characters at `x`: 8 x 8 font
/// pixels, doubled where the doubled box fits the window's width.
pub fn text_scale(width: u32, x: u32, cols: u32) -> u32 {
    if x + cols * 16 + 16 <= width { 2 } else { 1 }
}

/// The 8 x 8 glyph of `c`: ASCII, Latin-1 (`·`, `±`, `¹`) and Greek
/// (`λ`, `Σ`, `Δ`, `η`) from the font; `?` for the rest.
pub fn glyph(c: char) -> [u8; 8] {
    use font8x8::legacy::{BASIC_LEGACY, GREEK_LEGACY, LATIN_LEGACY};
    let u = c as usize;
    match u {
        0..=127 => BASIC_LEGACY[u],
        0xa0..=0xff => LATIN_LEGACY[u - 0xa0],
        0x390..=0x3c9 => GREEK_LEGACY[u - 0x390],
        _ => BASIC_LEGACY[b'?' as usize],
    }
}

/// Draws `lines` in a darkened box with its top-left corner at `(x, y)`
/// (buffer pixels, y down); what falls outside the buffer is cut. Returns
/// the box's height.
pub fn draw_box(
    buffer: &mut [u32],
    width: u32,
    height: u32,
    x: u32,
    y: u32,
    lines: &[String],
) -> u32 {
    let cols = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u32;
    let scale = text_scale(width, x, cols);
    draw_box_scaled(buffer, width, height, (x, y, scale), lines)
}

/// [`draw_box`] with the glyphs `scale` font pixels a side.
fn draw_box_scaled(
    buffer: &mut [u32],
    width: u32,
    height: u32,
    (x, y, scale): (u32, u32, u32),
    lines: &[String],
) -> u32 {
    let cols = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u32;
    let (side, pad) = (8 * scale, 4 * scale);
    let line_h = side + 2 * scale;
    let (box_w, box_h) = (cols * side + 2 * pad, lines.len() as u32 * line_h + 2 * pad);
    let (w, h) = (width as usize, height as usize);
    if x >= width || buffer.len() < w * h {
        return box_h;
    }
    let x1 = ((x + box_w) as usize).min(w);
    let y1 = ((y + box_h) as usize).min(h);
    for row in (y as usize).min(h)..y1 {
        for p in &mut buffer[row * w + x as usize..row * w + x1] {
            *p = (*p >> 2) & 0x003f_3f3f; // a quarter of each channel
        }
    }
    for (n, line) in lines.iter().enumerate() {
        let top = y + pad + n as u32 * line_h;
        for (k, c) in line.chars().enumerate() {
            let bits = glyph(c);
            let left = x + pad + k as u32 * side;
            for (gy, row_bits) in bits.iter().enumerate() {
                for gx in 0..8u32 {
                    if row_bits >> gx & 1 == 0 {
                        continue;
                    }
                    for sy in 0..scale {
                        let py = (top + gy as u32 * scale + sy) as usize;
                        let px = (left + gx * scale) as usize;
                        if py < h && px < w {
                            let end = (px + scale as usize).min(w);
                            buffer[py * w + px..py * w + end].fill(0x00f0_f0f0);
                        }
                    }
                }
            }
        }
    }
    box_h
}

/// Everything over the picture: the status box at the top left, the help
/// box under it when asked for, the split's dividing line. Returns the
/// row below the boxes.
pub fn draw(buffer: &mut [u32], width: u32, height: u32, state: &State, status: &[String]) -> u32 {
    if state.panel == Panel::Split && width > 2 {
        let x = (width / 2) as usize;
        for row in buffer.chunks_exact_mut(width as usize) {
            row[x - 1] = 0x00ff_ffff;
        }
    }
    let margin = 8;
    let used = draw_box(buffer, width, height, margin, margin, status);
    let mut below = 2 * margin + used;
    if state.help {
        below += margin
            + draw_box(
                buffer,
                width,
                height,
                margin,
                2 * margin + used,
                &help_lines(),
            );
    }
    below
}

/// The inspector panel's width, in characters.
pub const INSPECTOR_COLS: usize = 56;

/// The inspector's panel: `lines` in a box at the font's own size, on
/// the half of the window away from the pinned pixel at column `i` (so
/// that it never hides it), below the other boxes (from row `below`). The font has no superscripts: `⁻¹` is
/// written `^-1`.
pub fn draw_inspector(
    buffer: &mut [u32],
    (width, height): (u32, u32),
    lines: &[String],
    i: u32,
    below: u32,
) {
    let lines: Vec<String> = lines.iter().map(|l| l.replace("⁻¹", "^-1")).collect();
    let cols = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u32;
    let margin = 8;
    let x = if i < width / 2 {
        width.saturating_sub(cols * 8 + 8 + margin)
    } else {
        margin
    };
    draw_box_scaled(buffer, width, height, (x, below, 1), &lines);
}

/// Marks the pinned pixel `(i, j)` of the picture (row 0 at the window's
/// bottom): a black and white square ring around it, the pixel itself
/// left as it is.
pub fn draw_marker(buffer: &mut [u32], width: u32, height: u32, (i, j): (u32, u32)) {
    let (w, h) = (width as i64, height as i64);
    if buffer.len() < (w * h) as usize || j as i64 >= h {
        return;
    }
    let (cx, cy) = (i as i64, h - 1 - j as i64);
    for dy in -5i64..=5 {
        for dx in -5i64..=5 {
            let ring = dx.abs().max(dy.abs());
            let colour = match ring {
                3 => 0x00ff_ffff,
                4 | 5 => 0,
                _ => continue,
            };
            let (x, y) = (cx + dx, cy + dy);
            if (0..w).contains(&x) && (0..h).contains(&y) {
                buffer[(y * w + x) as usize] = colour;
            }
        }
    }
}
