//! A scene drawn live: the interface the viewer draws every scene
//! through, offered by each crate whose scene goes through the pipeline
//! (`quad` and `floor` here, `bumps` in `normals`, `skybox` in `cubemap`,
//! `mirror` in `reflection`).
//!
//! What a window needs beyond a comparison binary's [`scenes::Comparison`]:
//! the texture read through a [`Filter`], several passes into one frame
//! buffer, each with its scissor rectangle (two passes draw the split view,
//! as OpenGL draws two viewports' worth with `glScissor`), and where each
//! pixel reads its texture, to compare the two modes' reads.

use crate::{Framebuffer, Scissor, drawing, inspect};
use canvas::{
    BACKGROUND, Mipmap, Picture, Raster, UV_BACKGROUND, UvBuffer, UvLod, UvSteps, uv_rgb16,
};
use glam::Vec2;
use scenes::inspection::{Inspection, Line, Value};
use scenes::{DrawError, Filter, Interpolation, Scene, Shade, Viewport};
use std::ops::Range;

pub use crate::heat::{
    HEAT_DECADES, ONE_PANEL_ONLY, decades, heat, heat_four, heat_map, heat_pixel,
};

/// One pass: the pixels of `scissor`, the varyings interpolated as
/// `interpolation` says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pass {
    /// The pixels this pass may write.
    pub scissor: Scissor,
    /// How its varyings are interpolated.
    pub interpolation: Interpolation,
}

impl Pass {
    /// One pass over the whole of `viewport`.
    pub fn whole(viewport: Viewport, interpolation: Interpolation) -> Pass {
        Pass {
            scissor: Scissor {
                x: 0,
                y: 0,
                width: viewport.width,
                height: viewport.height,
            },
            interpolation,
        }
    }

    /// The split view: `noperspective` on the left half, `smooth` on the right.
    pub fn split(viewport: Viewport) -> [Pass; 2] {
        let (width, height) = (viewport.width, viewport.height);
        let half = width / 2;
        [
            Pass {
                scissor: Scissor {
                    x: 0,
                    y: 0,
                    width: half,
                    height,
                },
                interpolation: Interpolation::NoPerspective,
            },
            Pass {
                scissor: Scissor {
                    x: half,
                    y: 0,
                    width: width - half,
                    height,
                },
                interpolation: Interpolation::Smooth,
            },
        ]
    }
}

/// A frame drawn a band of rows at a time on every core
/// ([`canvas::parallel::par_bands`]): each band gets its own frame buffer
/// ([`Framebuffer::band`], cleared to `clear`); `draw` runs each of
/// `passes` into it in order, the pass's scissor cut to the band's rows;
/// then `shade(color, rows)` colours them (`rows` counted in `color`).
///
/// The same bytes on any number of threads: the rasterizer plugs each
/// row's values in at the row's first covered pixel whatever the scissor
/// keeps, and no pixel's depth test or shading reads another pixel, so a
/// band's pixels are those rows of the whole frame. What each band
/// repeats is the per-vertex and per-triangle work (the vertex shader,
/// clipping, the set-up), a few hundred triangles at most here. Nothing
/// the size of the window is written but the frame itself.
pub fn banded<P: Copy + Send + Sync + 'static, Q: Copy + Send + 'static, E: Send>(
    viewport: Viewport,
    clear: P,
    passes: &[Pass],
    draw: impl Fn(&mut Framebuffer<P>, Interpolation) -> Result<(), E> + Sync,
    shade: impl Fn(&Raster<P>, Range<u32>) -> Vec<Q> + Sync,
) -> Result<Raster<Q>, E> {
    canvas::parallel::try_par_bands(viewport.width, viewport.height, |rows| {
        let mut fb = band(viewport, rows.clone(), clear);
        for pass in passes {
            fb.scissor = pass.scissor;
            draw(&mut fb, pass.interpolation)?;
        }
        let shaded = shade(&fb.color, 0..rows.len() as u32);
        keep(fb);
        Ok(shaded)
    })
}

/// The frame buffers of the last frame's bands, kept for the next
/// frame's ([`band`], [`keep`]): a frame's bands are the same sizes frame
/// after frame, and memory freed at the end of one frame went back to the
/// system, so the next frame's buffers came back a page at a time, a
/// fault for each 4 KiB (with the bands' pixel vectors kept too,
/// [`canvas::parallel::band_pixels`]: the quad on one thread in a fresh
/// process 6.6 against 2.3 ms a frame; BENCHMARKS.md, issue 30). Of one
/// pixel type at a time: a band of another type empties it.
static SPARE: std::sync::Mutex<Vec<Box<dyn std::any::Any + Send>>> =
    std::sync::Mutex::new(Vec::new());

/// At most this many kept: sixteen bands a thread on up to 16 threads,
/// two frame buffers a band for the heat map.
const MOST_KEPT: usize = 512;

/// [`Framebuffer::band`], in a kept frame buffer's memory where there is one.
fn band<P: Copy + Send + 'static>(
    viewport: Viewport,
    rows: Range<u32>,
    clear: P,
) -> Framebuffer<P> {
    let kept = {
        let mut spare = SPARE
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        match spare.iter().position(|b| b.is::<Framebuffer<P>>()) {
            Some(k) => Some(spare.swap_remove(k)),
            None => {
                spare.clear(); // another type's: not wanted now
                None
            }
        }
    };
    match kept.and_then(|b| b.downcast::<Framebuffer<P>>().ok()) {
        Some(fb) => fb.into_band(viewport, rows, clear),
        None => Framebuffer::band(viewport, rows, clear),
    }
}

/// `fb` kept for a band of a later frame.
fn keep<P: Send + 'static>(fb: Framebuffer<P>) {
    let mut spare = SPARE
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if spare.len() < MOST_KEPT {
        spare.push(Box::new(fb));
    }
}

/// The [`banded`] shading of a shader that needs nothing but the pixel:
/// `f` at each pixel of the rows.
pub fn pixelwise<P: Copy, Q: Send + 'static>(
    f: impl Fn(P) -> Q,
) -> impl Fn(&Raster<P>, Range<u32>) -> Vec<Q> {
    move |color, rows| {
        let mut pixels = canvas::parallel::band_pixels(rows.len() * color.width() as usize);
        for j in rows {
            pixels.extend(color.row(j).iter().map(|&p| f(p)));
        }
        pixels
    }
}

/// [`pixelwise`] four pixels a step: `four` of each four neighbouring
/// pixels of a row, where it takes them (`Some`: a read whose four chains
/// of operations run side by side), else `f` at each.
pub fn pixelwise_fours<P: Copy, Q: Send + 'static>(
    f: impl Fn(P) -> Q,
    four: impl Fn([P; 4]) -> Option<[Q; 4]>,
) -> impl Fn(&Raster<P>, Range<u32>) -> Vec<Q> {
    move |color, rows| {
        let mut pixels = canvas::parallel::band_pixels(rows.len() * color.width() as usize);
        for j in rows {
            let mut fours = color.row(j).chunks_exact(4);
            for p in &mut fours {
                match four([p[0], p[1], p[2], p[3]]) {
                    Some(q) => pixels.extend(q),
                    None => pixels.extend(p.iter().map(|&p| f(p))),
                }
            }
            pixels.extend(fours.remainder().iter().map(|&p| f(p)));
        }
        pixels
    }
}

/// A view prepared to draw: its textures read, its matrices set. Every
/// program draws a pipeline scene through one: a comparison binary's raw
/// panel is its one whole-window pass ([`Live::panel`]), the viewer's
/// frames are its passes with a filter, its heat map and its inspection.
pub trait Live {
    /// The frame buffer's size.
    fn viewport(&self) -> Viewport;

    /// One raw panel as `SCENES.md` defines it (what the comparison
    /// binary writes): the whole window in one pass, `interpolation`'s,
    /// the lecture's way: the fragment shader reads the texture, nearest
    /// (the uv shading: the 16-bit image). [`Live::frame`] with one whole
    /// pass and the nearest filter gives the same colours, the texture
    /// read after the pipeline (`viewer/tests/frame.rs` holds the two
    /// equal in every scene).
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError>;

    /// `passes` drawn in order into one frame buffer, each within its
    /// scissor rectangle (the depth test across them), and coloured, the
    /// texture read through `filter`.
    fn frame(&self, passes: &[Pass], filter: Filter) -> Result<Raster<[u8; 3]>, DrawError>;

    /// The heat map of how far apart the two modes' texture reads are at
    /// each pixel ([`heat_map`]): in checks (or texels of a texture) for
    /// texture coordinates, in degrees for the directions a cube map is
    /// looked up in.
    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError>;

    /// The texture coordinates at every pixel; `None` for a scene that has
    /// none (the cube-map scenes).
    fn uv(&self, _interpolation: Interpolation) -> Option<Result<UvBuffer, DrawError>> {
        None
    }

    /// The lecture's variables at pixel `at` of both panels, as the
    /// scene's pixel inspector reports them (its comparison binary's
    /// `--inspect`), with what `filter` adds (the mipmap's level).
    fn inspect(&self, at: (u32, u32), filter: Filter) -> Result<Inspection, DrawError>;
}

/// The figure of a view's two panels ([`Live::panel`]) under `title`:
/// the wrong one (`noperspective`) first, each under its label.
pub fn figure(live: &dyn Live, title: &str, labels: [&str; 2]) -> Result<Picture, DrawError> {
    let [a, c] = Interpolation::BOTH.map(|mode| live.panel(mode));
    let (a, c) = (a?.eight_bit(), c?.eight_bit());
    let panels = [(labels[0], &a), (labels[1], &c)];
    Ok(Picture::Rgb8(canvas::figure(title, &panels)))
}

/// What nearest sampling reads: the checkerboard's rule, or a file's texels.
#[derive(Clone, Copy, Debug)]
pub enum Nearest<'a> {
    /// `SCENES.md`'s checkerboard of this many squares.
    Checks(u32),
    /// A texture read from a file (row 0 at the bottom).
    Texels(&'a Raster<[u8; 3]>),
}

impl Nearest<'_> {
    /// The texel at `(u, v)`: `SCENES.md`'s checker rule, or the file's
    /// texel `(floor(u W), floor(v H))`.
    pub fn sample(&self, uv: Vec2) -> [u8; 3] {
        match self {
            Nearest::Checks(checks) => canvas::checker(uv, *checks),
            Nearest::Texels(texture) => canvas::sample_nearest(texture, uv),
        }
    }
}

/// A 2D texture as the filters read it: its nearest rule and its mipmap.
#[derive(Clone, Copy)]
pub struct Texture<'a> {
    /// What nearest sampling reads.
    pub nearest: Nearest<'a>,
    /// What bilinear and mipmapped sampling read; `None`: the texture is
    /// read nearest whatever the filter (a binary's panel, which never
    /// filters, builds no mipmap).
    pub mipmap: Option<&'a Mipmap>,
}

impl Texture<'_> {
    /// The filter it is read through: `filter`, or nearest where it has
    /// no mipmap.
    pub fn filter(&self, filter: Filter) -> Filter {
        if self.mipmap.is_some() {
            filter
        } else {
            Filter::Nearest
        }
    }

    /// The mipmap's side in texels (1 where it has none).
    pub fn size(&self) -> u32 {
        self.mipmap.map_or(1, Mipmap::size)
    }
    /// The texture's squares (or texels) along a side: the heat map's unit.
    pub fn unit(&self) -> f32 {
        match self.nearest {
            Nearest::Checks(c) => c as f32,
            Nearest::Texels(t) => t.width().max(t.height()) as f32,
        }
    }

    /// Its size in texels (the checkerboard: squares a side).
    pub fn texels(&self) -> (u32, u32) {
        match self.nearest {
            Nearest::Checks(c) => (c, c),
            Nearest::Texels(t) => (t.width(), t.height()),
        }
    }

    /// Texture coordinates shaded: the texture read through `filter`
    /// (nearest is `SCENES.md`'s `floor(u checks) + floor(v checks)`;
    /// mipmapped takes its level from each pixel's steps), or the uv image
    /// reduced to 8 bits; rows on every core.
    pub fn shade<T: TexCoord + Sync>(
        &self,
        uv: &Raster<Option<T>>,
        shade: Shade,
        filter: Filter,
    ) -> Raster<[u8; 3]> {
        canvas::parallel::par_bands(uv.width(), uv.height(), |rows| {
            self.shade_rows(uv, rows, shade, filter)
        })
    }

    /// [`Texture::shade`]'s rows `rows` of `uv`, left to right, bottom row
    /// first.
    pub fn shade_rows<T: TexCoord>(
        &self,
        uv: &Raster<Option<T>>,
        rows: Range<u32>,
        shade: Shade,
        filter: Filter,
    ) -> Vec<[u8; 3]> {
        let filter = self.filter(filter);
        let mut pixels = canvas::parallel::band_pixels(rows.len() * uv.width() as usize);
        // The reads four pixels a step where all four are covered (issue
        // 30's notes in BENCHMARKS.md); `each` for the shadings left.
        let each = |pixels: &mut Vec<_>, f: &dyn Fn(T) -> [u8; 3]| {
            for j in rows.clone() {
                let row = uv.row(j).iter();
                pixels.extend(row.map(|t| t.map_or(BACKGROUND, f)));
            }
        };
        match (shade, filter, self.mipmap) {
            (Shade::Checker, Filter::Bilinear, Some(mipmap)) => {
                use canvas::rgb_bytes as bytes;
                each_four_covered(
                    uv,
                    rows,
                    &mut pixels,
                    |[a, b, c, d]: [T; 4]| {
                        let [a, b, c, d] =
                            mipmap.bilinear_lanes(0, [a.uv(), b.uv(), c.uv(), d.uv()]);
                        [bytes(a), bytes(b), bytes(c), bytes(d)]
                    },
                    &|t| bytes(mipmap.bilinear(0, t.uv())),
                )
            }
            // The level of detail from the steps across the pixel's quad.
            (Shade::Checker, Filter::Mipmapped, Some(mipmap)) => {
                let size = mipmap.size();
                each_four_covered(
                    uv,
                    rows,
                    &mut pixels,
                    |[a, b, c, d]: [T; 4]| {
                        let lod = [a.lod(size), b.lod(size), c.lod(size), d.lod(size)];
                        let uv = [a.uv(), b.uv(), c.uv(), d.uv()];
                        let [a, b, c, d] = mipmap.trilinear_lanes(lod, uv);
                        use canvas::rgb_bytes as bytes;
                        [bytes(a), bytes(b), bytes(c), bytes(d)]
                    },
                    &|t| canvas::rgb_bytes(mipmap.trilinear(t.lod(size), t.uv())),
                );
            }
            // The checkerboard's rule or a file's texels, four pixels a
            // step in a vector's lanes.
            (Shade::Checker, _, _) => match self.nearest {
                Nearest::Checks(n) => {
                    let (four, one) = (|p| canvas::checker_four(p, n), |p| canvas::checker(p, n));
                    each_four_read(uv, rows, &mut pixels, four, one)
                }
                Nearest::Texels(texels) => {
                    let four = |p| canvas::nearest_four(texels, p);
                    let one = |p| canvas::sample_nearest(texels, p);
                    each_four_read(uv, rows, &mut pixels, four, one)
                }
            },
            // The uv image, each 16-bit channel's high byte (`SCENES.md`).
            (Shade::Uv, _, _) => {
                for j in rows.clone() {
                    let row = uv.row(j).iter();
                    let row = row.map(|t| t.map_or(UV_BACKGROUND, |t| uv_rgb16(t.uv())));
                    pixels.extend(row.map(|c| c.map(|c| (c >> 8) as u8)));
                }
            }
            // `bumps`' shadings, which these scenes do not have: what
            // [`scenes::comparison::display`] gives them, the light square.
            (Shade::Normal | Shade::Lit, _, _) => {
                each(&mut pixels, &|t| canvas::checker(t.uv(), 0))
            }
        }
        pixels
    }
}

/// [`each_covered`] four pixels at a time: `read_four` where all four of them are covered (a read whose four chains of operations run side by
/// side), else `read` at each covered one.
#[inline(always)]
fn each_four_covered<T: Copy>(
    uv: &Raster<Option<T>>,
    rows: Range<u32>,
    pixels: &mut Vec<[u8; 3]>,
    read_four: impl Fn([T; 4]) -> [[u8; 3]; 4],
    read: &dyn Fn(T) -> [u8; 3],
) {
    let one = |t: &Option<T>| t.map_or(BACKGROUND, read);
    for j in rows {
        let mut fours = uv.row(j).chunks_exact(4);
        for four in &mut fours {
            match *four {
                [Some(a), Some(b), Some(c), Some(d)] => pixels.extend(read_four([a, b, c, d])),
                _ => pixels.extend(four.iter().map(one)),
            }
        }
        pixels.extend(fours.remainder().iter().map(one));
    }
}

/// [`each_four_covered`] of a read at each pixel's `(u, v)`: `four` of
/// the four points where it takes them (`Some`), else `one` at each.
#[inline(always)]
fn each_four_read<T: TexCoord>(
    uv: &Raster<Option<T>>,
    rows: Range<u32>,
    pixels: &mut Vec<[u8; 3]>,
    four: impl Fn([Vec2; 4]) -> Option<[[u8; 3]; 4]>,
    one: impl Fn(Vec2) -> [u8; 3],
) {
    let fours = |[a, b, c, d]: [T; 4]| {
        let uv = [a.uv(), b.uv(), c.uv(), d.uv()];
        four(uv).unwrap_or_else(|| uv.map(&one))
    };
    each_four_covered(uv, rows, pixels, fours, &|t| one(t.uv()));
}

/// What a uv buffer holds at a covered pixel, as [`Texture::shade`]
/// reads it.
pub trait TexCoord: Copy {
    /// The texture coordinates `(u, v)`.
    fn uv(&self) -> Vec2;
    /// The mipmap level on a texture `size` texels a side: from the steps
    /// across the pixel's quad ([`UvSteps`]); 0 for bare coordinates,
    /// which carry no steps.
    fn lod(&self, size: u32) -> f32;
}

impl TexCoord for Vec2 {
    fn uv(&self) -> Vec2 {
        *self
    }
    fn lod(&self, _: u32) -> f32 {
        0.0
    }
}

impl TexCoord for UvLod {
    fn uv(&self) -> Vec2 {
        self.uv
    }
    /// The level the fragment shader took, for the texture it was drawn
    /// for ([`crate::demo::draw_uv_lod`]).
    fn lod(&self, _: u32) -> f32 {
        self.lod
    }
}

impl TexCoord for UvSteps {
    fn uv(&self) -> Vec2 {
        self.uv
    }
    fn lod(&self, size: u32) -> f32 {
        UvSteps::lod(self, size)
    }
}

/// `quad` or `floor` live: its texture coordinates through the pipeline
/// ([`crate::demo::draw_uv`]), then the texture read.
pub struct LiveUv<'a> {
    /// The scene.
    pub scene: Scene,
    /// Checker colours or the uv image.
    pub shade: Shade,
    /// The checkerboard or the student's picture.
    pub texture: Texture<'a>,
}

impl Live for LiveUv<'_> {
    fn viewport(&self) -> Viewport {
        self.scene.viewport
    }

    /// The checker shading: the fragment shader reads the checkerboard
    /// (or the texture) at its `(u, v)`, nearest, rows on every core
    /// ([`crate::demo::draw_textured`]); or the 16-bit uv image of `SCENES.md`.
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError> {
        if self.shade == Shade::Uv {
            let uv = drawing::render(&self.scene, interpolation)?;
            return Ok(Picture::from(&canvas::shade_uv(&uv)));
        }
        let whole = [Pass::whole(self.viewport(), interpolation)];
        let nearest = self.texture.nearest;
        let draw = |fb: &mut Framebuffer<_>, i| {
            drawing::draw_textured(fb, &self.scene, i, |uv| nearest.sample(uv));
            Ok::<_, std::convert::Infallible>(())
        };
        let Ok(panel) = banded(self.viewport(), BACKGROUND, &whole, draw, pixelwise(|p| p));
        Ok(Picture::from(&panel))
    }

    /// Drawn and read in bands on every core ([`banded`]); mipmapped,
    /// each pixel's `(u, v)` with the level its steps across its quad
    /// give ([`crate::demo::draw_uv_lod`]).
    fn frame(&self, passes: &[Pass], filter: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let filter = self.texture.filter(filter);
        Ok(match filter {
            Filter::Mipmapped => {
                let size = self.texture.size();
                let draw = |fb: &mut _, scene: &_, i| drawing::draw_uv_lod(fb, scene, i, size);
                self.banded(passes, filter, draw)
            }
            Filter::Nearest | Filter::Bilinear => self.banded(passes, filter, drawing::draw_uv),
        })
    }

    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError> {
        let draw = |fbs: [&mut Framebuffer<_>; 2]| {
            drawing::draw_uv_both(fbs, &self.scene);
            Ok::<_, std::convert::Infallible>(())
        };
        let unit = self.texture.unit();
        let apart = |p: Vec2, q: Vec2| (p - q).length() * unit;
        let Ok(heat) = banded_heat_map(self.scene.viewport, draw, apart);
        Ok(heat)
    }

    fn uv(&self, interpolation: Interpolation) -> Option<Result<UvBuffer, DrawError>> {
        Some(drawing::render(&self.scene, interpolation).map_err(DrawError::from))
    }

    fn inspect(&self, at: (u32, u32), filter: Filter) -> Result<Inspection, DrawError> {
        let mut inspection = inspect::inspection(&self.scene, self.texture.texels(), at);
        if filter == Filter::Mipmapped {
            for section in &mut inspection.sections {
                let mode = match section.key {
                    "noperspective" => Interpolation::NoPerspective,
                    _ => Interpolation::Smooth,
                };
                if let Some(lines) = &mut section.lines {
                    lines.extend(self.mip_lines(mode, at));
                }
            }
        }
        Ok(inspection)
    }
}

impl LiveUv<'_> {
    /// [`Live::frame`] with `draw` drawing the texture coordinates.
    fn banded<T: TexCoord + Send + Sync + 'static>(
        &self,
        passes: &[Pass],
        filter: Filter,
        draw: impl Fn(&mut Framebuffer<Option<T>>, &Scene, Interpolation) + Sync,
    ) -> Raster<[u8; 3]> {
        let draw = |fb: &mut Framebuffer<_>, i| {
            draw(fb, &self.scene, i);
            Ok::<_, std::convert::Infallible>(())
        };
        let shade = |uv: &Raster<_>, rows| self.texture.shade_rows(uv, rows, self.shade, filter);
        let Ok(frame) = banded(self.scene.viewport, None, passes, draw, shade);
        frame
    }

    /// The mipmap's level at `(i, j)` in `mode`, from the pipeline's
    /// `(u, v)` there and its steps across the pixel's quad (the scene
    /// drawn with the scissor test on that pixel alone, as the mipmapped
    /// filter draws it).
    fn mip_lines(&self, mode: Interpolation, (i, j): (u32, u32)) -> Vec<Line> {
        let vp = self.scene.viewport;
        if i >= vp.width || j >= vp.height {
            return vec![];
        }
        let mut fb = Framebuffer::one_pixel(vp, None, (i, j));
        drawing::draw_uv_steps(&mut fb, &self.scene, mode);
        let Some(steps) = fb.color.get(i, j) else {
            return vec![];
        };
        let size = self.texture.size();
        let step = |v: Vec2| Value::Numbers(vec![v.x.into(), v.y.into()]);
        vec![
            Line::new("uv_dx", "dFdx(uv), across the 2x2 quad", step(steps.dx)),
            Line::new("uv_dy", "dFdy(uv), up the 2x2 quad", step(steps.dy)),
            Line::new(
                "mip_level",
                format!("mip level λ = log2(max(|Δx|, |Δy|) {size})"),
                Value::Number(steps.lod(size).into()),
            ),
        ]
    }
}

/// [`heat_map`] drawn in bands on every core, as [`banded`] draws a
/// frame: each band drawn by `draw` in both modes at once
/// ([`crate::both::draw_both`]: `noperspective` into the first frame
/// buffer, `smooth` into the second, one rasterization for the two), and
/// compared pixel by pixel, the colours of four pixels at a time in a
/// vector's lanes where both panels cover them ([`heat_four`]; the same
/// bytes as drawing the two panels whole).
pub fn banded_heat_map<T: Copy + Send + Sync + 'static, E: Send>(
    viewport: Viewport,
    draw: impl Fn([&mut Framebuffer<Option<T>>; 2]) -> Result<(), E> + Sync,
    apart: impl Fn(T, T) -> f32 + Sync,
) -> Result<Raster<[u8; 3]>, E> {
    canvas::parallel::try_par_bands(viewport.width, viewport.height, |rows| {
        let [mut a, mut c] = [0, 1].map(|_| band(viewport, rows.clone(), None));
        draw([&mut a, &mut c])?;
        let (p, q) = (a.color.pixels(), c.color.pixels());
        let mut heat = canvas::parallel::band_pixels(p.len());
        // Four pixels a step where both panels cover all four (the colours
        // in a vector's lanes, `heat_four`), else a pixel at a time.
        let one = |(&p, &q): (&Option<T>, &Option<T>)| heat_pixel(p, q, &apart);
        let (mut p4, mut q4) = (p.chunks_exact(4), q.chunks_exact(4));
        for (p, q) in (&mut p4).zip(&mut q4) {
            match (p, q) {
                (
                    &[Some(p0), Some(p1), Some(p2), Some(p3)],
                    &[Some(q0), Some(q1), Some(q2), Some(q3)],
                ) => {
                    let x = [apart(p0, q0), apart(p1, q1), apart(p2, q2), apart(p3, q3)];
                    heat.extend(heat_four(x));
                }
                _ => heat.extend(p.iter().zip(q).map(one)),
            }
        }
        heat.extend(p4.remainder().iter().zip(q4.remainder()).map(one));
        keep(a);
        keep(c);
        Ok(heat)
    })
}
