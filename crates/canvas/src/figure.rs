//! Panels side by side, each under its label.

use crate::Raster;
use tiny_skia::{Color, Paint, PathBuilder, Pixmap, PixmapPaint, Rect, Stroke, Transform};

const MARGIN: u32 = 16;
const GLYPH: u32 = 8;
/// Paper between a panel's label and its frame.
const LABEL_GAP: u32 = 10;
const INK: [u8; 3] = [20, 20, 20];
const PAPER: [u8; 3] = [255, 255, 255];

/// Width in pixels of `text` in one line at `scale`.
pub fn text_width(text: &str, scale: u32) -> u32 {
    text.chars().count() as u32 * GLYPH * scale
}

/// The figure: a title line, then the panels left to right, each with its
/// label wrapped over it and a thin frame around it, on white paper.
pub fn figure(title: &str, panels: &[(&str, &Raster<[u8; 3]>)]) -> image::RgbImage {
    let panel_h = panels.iter().map(|(_, p)| p.height()).max().unwrap_or(0);
    let min_w = panels.iter().map(|(_, p)| p.width()).min().unwrap_or(0);
    let scale = if min_w >= 384 { 2 } else { 1 };
    let line_h = GLYPH * scale + 4;
    let wrapped: Vec<Vec<String>> = panels
        .iter()
        .map(|(label, p)| wrap(label, (p.width() / (GLYPH * scale)).max(1) as usize))
        .collect();
    let label_lines = wrapped.iter().map(Vec::len).max().unwrap_or(0) as u32;
    let width = MARGIN + panels.iter().map(|(_, p)| p.width() + MARGIN).sum::<u32>();
    let title_lines = match title {
        "" => Vec::new(),
        t => wrap(t, ((width - 2 * MARGIN) / (GLYPH * scale)).max(1) as usize),
    };
    let title_h = match title_lines.len() as u32 {
        0 => 0,
        n => n * line_h + MARGIN / 2,
    };
    let height = MARGIN + title_h + label_lines * line_h + LABEL_GAP + panel_h + MARGIN;
    let mut pixmap = Pixmap::new(width, height).expect("figure size is positive");
    pixmap.fill(color(PAPER));
    for (k, line) in title_lines.iter().enumerate() {
        draw_text(
            &mut pixmap,
            MARGIN,
            MARGIN + k as u32 * line_h,
            scale,
            line,
            INK,
        );
    }

    let mut x = MARGIN;
    for ((_, panel), lines) in panels.iter().zip(&wrapped) {
        let top = MARGIN + title_h;
        for (k, line) in lines.iter().enumerate() {
            draw_text(&mut pixmap, x, top + k as u32 * line_h, scale, line, INK);
        }
        let y = top + label_lines * line_h + LABEL_GAP;
        draw_raster(&mut pixmap, x, y, panel);
        frame(&mut pixmap, x, y, panel.width(), panel.height());
        x += panel.width() + MARGIN;
    }
    to_rgb(&pixmap)
}

/// Draws `text` with its top-left corner at `(x, y)` (pixmap rows, y down),
/// each font pixel a `scale × scale` square of colour `ink`.
pub fn draw_text(pixmap: &mut Pixmap, x: u32, y: u32, scale: u32, text: &str, ink: [u8; 3]) {
    let mut paint = Paint::default();
    paint.set_color(color(ink));
    paint.anti_alias = false;
    for (n, c) in text.chars().enumerate() {
        let glyph = font8x8::legacy::BASIC_LEGACY
            .get(c as usize)
            .copied()
            .unwrap_or([0; 8]);
        let gx = x + n as u32 * GLYPH * scale;
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..GLYPH {
                if bits >> col & 1 == 1 {
                    let px = (gx + col * scale) as f32;
                    let py = (y + row as u32 * scale) as f32;
                    if let Some(r) = Rect::from_xywh(px, py, scale as f32, scale as f32) {
                        pixmap.fill_rect(r, &paint, Transform::identity(), None);
                    }
                }
            }
        }
    }
}

/// [`draw_text`] on a box of `paper` two pixels wider than the text on
/// every side: a label that stays legible over the lines of a plot.
pub fn draw_label(
    pixmap: &mut Pixmap,
    x: u32,
    y: u32,
    scale: u32,
    text: &str,
    ink: [u8; 3],
    paper: [u8; 3],
) {
    let mut paint = Paint::default();
    paint.set_color(color(paper));
    let (w, h) = (text_width(text, scale) + 4, GLYPH * scale + 4);
    if let Some(r) = Rect::from_xywh(x as f32 - 2.0, y as f32 - 2.0, w as f32, h as f32) {
        pixmap.fill_rect(r, &paint, Transform::identity(), None);
    }
    draw_text(pixmap, x, y, scale, text, ink);
}

fn wrap(text: &str, max_chars: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let line = lines.last_mut().expect("lines is never empty");
        if line.is_empty() {
            line.push_str(word);
        } else if line.len() + 1 + word.len() <= max_chars {
            line.push(' ');
            line.push_str(word);
        } else {
            lines.push(word.to_string());
        }
    }
    lines
}

/// The raster as an opaque tiny-skia pixmap (rows top down, as pixmaps
/// store them), to draw over; `None` for an empty raster.
pub fn to_pixmap(raster: &Raster<[u8; 3]>) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(raster.width(), raster.height())?;
    // Row by row into the pixmap's bytes (an iterator chain over every byte
    // compiled to far more instructions than these copies).
    let rows = pixmap
        .data_mut()
        .chunks_exact_mut(4 * raster.width() as usize);
    for (dst, src) in rows.zip(raster.rows_top_down()) {
        for (d, &[r, g, b]) in dst.chunks_exact_mut(4).zip(src) {
            d.copy_from_slice(&[r, g, b, 255]);
        }
    }
    Some(pixmap)
}

/// An opaque pixmap back as a raster (alpha dropped, rows flipped to bottom up).
pub fn from_pixmap(pixmap: &Pixmap) -> Raster<[u8; 3]> {
    let (w, h) = (pixmap.width(), pixmap.height());
    let mut raster = Raster::new(w, h, [0; 3]);
    for (y, row) in pixmap.data().chunks_exact(4 * w as usize).enumerate() {
        for (i, p) in row.chunks_exact(4).enumerate() {
            raster.set(i as u32, h - 1 - y as u32, [p[0], p[1], p[2]]);
        }
    }
    raster
}

fn draw_raster(pixmap: &mut Pixmap, x: u32, y: u32, raster: &Raster<[u8; 3]>) {
    let Some(src) = to_pixmap(raster) else {
        return;
    };
    pixmap.draw_pixmap(
        x as i32,
        y as i32,
        src.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

fn frame(pixmap: &mut Pixmap, x: u32, y: u32, w: u32, h: u32) {
    let Some(rect) = Rect::from_xywh(
        x as f32 - 0.5,
        y as f32 - 0.5,
        w as f32 + 1.0,
        h as f32 + 1.0,
    ) else {
        return;
    };
    let path = PathBuilder::from_rect(rect);
    let mut paint = Paint::default();
    paint.set_color(color([120, 120, 120]));
    let stroke = Stroke {
        width: 1.0,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}

fn color([r, g, b]: [u8; 3]) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

fn to_rgb(pixmap: &Pixmap) -> image::RgbImage {
    let data = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    image::RgbImage::from_raw(pixmap.width(), pixmap.height(), data)
        .expect("buffer has width x height pixels")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_keeps_words_whole() {
        assert_eq!(
            wrap("affine in window coordinates", 12),
            ["affine in", "window", "coordinates"]
        );
    }

    #[test]
    fn figure_holds_both_panels() {
        let a = Raster::new(40, 30, [255, 0, 0]);
        let b = Raster::new(40, 30, [0, 0, 255]);
        let fig = figure("t", &[("red", &a), ("blue", &b)]);
        assert_eq!(fig.width(), MARGIN * 3 + 80);
        let reds = fig.pixels().filter(|p| p.0 == [255, 0, 0]).count();
        let blues = fig.pixels().filter(|p| p.0 == [0, 0, 255]).count();
        assert_eq!((reds, blues), (1200, 1200));
    }
}
