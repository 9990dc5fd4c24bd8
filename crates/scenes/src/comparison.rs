//! The one seam between a concept crate and the programs that show its
//! comparison: a [`Comparison`] says what it draws ([`Offer`]: its name
//! and scenes, from which the command line knows its flags), draws one
//! raw panel of a [`View`] with one [`Interpolation`], and draws the
//! labelled figure. Each concept crate's `demo::COMPARISON` is one; its
//! `main.rs`, `ch15`'s figure list and the tests all go through it.
//!
//! The crates that render texture coordinates (`quad`, `floor`) share
//! [`UvComparison`]: their render function in, `SCENES.md`'s panels out.

use crate::inspection::{Inspection, Line, Observer, UvPanelAt, Value, colour_line, two_panels};
use crate::{
    NeedsClipping, Scene, SceneName, SceneRequest, Shade, View, vocabulary::Interpolation,
};
use canvas::{Picture, Raster, UvBuffer, shade_checker, shade_uv};
use std::fmt;

/// What a comparison draws: its name, which scenes (the first is its
/// default), and one line saying what it shows.
#[derive(Clone, Copy, Debug)]
pub struct Offer {
    /// The binary's name, used in messages and in default output names.
    pub binary: &'static str,
    /// One line for `--help`.
    pub about: &'static str,
    /// The scenes it draws; the first is the default.
    pub scenes: &'static [SceneName],
    /// What drawing one takes, a pixel of a panel.
    pub memory: Memory,
    /// Whether it has a pixel inspector (`--inspect X,Y`).
    pub inspects: bool,
}

/// The peak memory a comparison takes, in bytes a pixel of one panel
/// (its buffers, the figure around it and the PNG encoder; measured with
/// `/usr/bin/time` at 1024, 2048 and 4096 pixels a side and rounded up),
/// so that a request too large is refused before anything is allocated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Memory {
    /// One raw panel.
    pub panel: u32,
    /// The labelled figure.
    pub figure: u32,
}

impl Offer {
    /// The offer of the binary `binary`, its `about` line, its `scenes`
    /// and the `memory` a drawing takes; without an inspector until one is
    /// given ([`UvComparison::inspected`]).
    pub const fn new(
        binary: &'static str,
        about: &'static str,
        scenes: &'static [SceneName],
        memory: Memory,
    ) -> Offer {
        Offer {
            binary,
            about,
            scenes,
            memory,
            inspects: false,
        }
    }

    /// The same offer, with a pixel inspector (`--inspect X,Y`).
    pub const fn inspected(self) -> Offer {
        Offer {
            inspects: true,
            ..self
        }
    }
}

impl Memory {
    /// `panel` bytes a pixel for one raw panel, `figure` for the figure.
    pub const fn new(panel: u32, figure: u32) -> Memory {
        Memory { panel, figure }
    }
}

/// Why a view cannot be drawn: the one error of every comparison.
#[derive(Clone, Debug, PartialEq)]
pub enum DrawError {
    /// A vertex lies outside the near or far plane and the crate does not clip.
    NeedsClipping(NeedsClipping),
    /// The comparison does not draw this scene.
    Unsupported(SceneName),
    /// A file or a parameter of the view cannot be used (the one-line reason).
    Refused(String),
}

impl fmt::Display for DrawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DrawError::NeedsClipping(e) => e.fmt(f),
            DrawError::Unsupported(scene) => {
                write!(f, "this binary does not draw the {} scene", scene.name())
            }
            DrawError::Refused(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for DrawError {}

impl From<NeedsClipping> for DrawError {
    fn from(e: NeedsClipping) -> Self {
        DrawError::NeedsClipping(e)
    }
}

/// A concept crate's comparison, as every program uses it.
pub trait Comparison: Sync {
    /// What it draws.
    fn offer(&self) -> Offer;
    /// One raw panel of `view` as `SCENES.md` defines it, its varyings
    /// interpolated as `interpolation` says.
    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError>;
    /// The labelled figure: the wrong panel, the right one, and whatever
    /// else the crate's lesson shows beside them.
    fn figure(&self, view: &View) -> Result<Picture, DrawError>;
    /// The lecture's variables at pixel `(i, j)` of both panels, as the
    /// code that draws them holds them there; `None` where this comparison
    /// has no inspector.
    fn inspect(&self, _view: &View, _pixel: (u32, u32)) -> Option<Result<Inspection, DrawError>> {
        None
    }
}

/// A function that renders a scene's texture coordinates in one mode.
pub type Render = fn(&Scene, Interpolation) -> Result<UvBuffer, NeedsClipping>;

/// A uv panel's pixel inspector: what the panel of a scene drawn in a
/// mode holds at a pixel, in a texture of the given size (in texels): the
/// lecture's variables there and the `(u, v)` written; `None` where
/// nothing covers the pixel.
pub trait Inspect: Sync {
    /// The panel of `scene` drawn in `mode`, at pixel `at`, in a texture
    /// `texels` in size.
    fn panel(
        &self,
        scene: &Scene,
        mode: Interpolation,
        at: (u32, u32),
        texels: (u32, u32),
    ) -> Result<UvPanelAt, NeedsClipping>;
}

/// Where a fragment of a uv drawing was written, `(i, j)`, and the
/// `(u, v)` it wrote there.
pub type Written<S> = fn(&S) -> ((u32, u32), [f32; 2]);

/// A crate's pixel inspector, from its observed drawing and the lines it
/// lays one fragment out in: the fragment the drawing writes last at the
/// pixel ([`Inspector::seen`]), its lines and its `(u, v)`. Every crate
/// below the pipeline, and the pipeline's `quad` and `floor`, has one.
pub struct Inspector<S> {
    /// The observed drawing: the scene drawn in a mode, each fragment it
    /// writes handed to the observer.
    pub draw: fn(&Scene, Interpolation, Observer<'_, S>) -> Result<(), NeedsClipping>,
    /// One panel's lines at a fragment, in a texture of the given size.
    pub lines: fn(Interpolation, &S, (u32, u32)) -> Vec<Line>,
    /// Where a fragment was written, `(i, j)`, and the `(u, v)` it wrote.
    pub written: Written<S>,
}

impl<S: Copy> Inspector<S> {
    /// The inspector of `draw`'s fragments, laid out by `lines`, found
    /// and read by `written`.
    pub const fn new(
        draw: fn(&Scene, Interpolation, Observer<'_, S>) -> Result<(), NeedsClipping>,
        lines: fn(Interpolation, &S, (u32, u32)) -> Vec<Line>,
        written: Written<S>,
    ) -> Self {
        Inspector {
            draw,
            lines,
            written,
        }
    }

    /// The fragment [`Inspector::draw`] writes last at `at` in `mode`
    /// (the one the panel shows), or `None`.
    pub fn seen(
        &self,
        scene: &Scene,
        mode: Interpolation,
        at: (u32, u32),
    ) -> Result<Option<S>, NeedsClipping> {
        let mut last = None;
        (self.draw)(scene, mode, &mut |s: &S| {
            if (self.written)(s).0 == at {
                last = Some(*s);
            }
        })?;
        Ok(last)
    }
}

impl<S: Copy> Inspect for Inspector<S> {
    fn panel(
        &self,
        scene: &Scene,
        mode: Interpolation,
        at: (u32, u32),
        texels: (u32, u32),
    ) -> Result<UvPanelAt, NeedsClipping> {
        let seen = self.seen(scene, mode, at)?;
        Ok(seen.map(|s| ((self.lines)(mode, &s, texels), (self.written)(&s).1)))
    }
}

/// Panels a figure shows before its two: each with its label, drawn from
/// the scene, coloured by the view's [`Shading`] where they show uv.
pub type Before = fn(&Scene, &Shading) -> Vec<(&'static str, Raster<[u8; 3]>)>;

/// The comparison of a crate that renders texture coordinates: the
/// `quad` and `floor` scenes, coloured as `SCENES.md` says.
#[derive(Clone, Copy)]
pub struct UvComparison {
    /// What it draws.
    pub offer: Offer,
    /// The crate's own step: a scene's texture coordinates at every pixel.
    pub render: Render,
    /// The start of the figure's title.
    pub what: &'static str,
    /// The labels of the wrong and the right panel.
    pub labels: [&'static str; 2],
    /// Panels the figure shows first (the lesson's earlier steps).
    pub before: Option<Before>,
    /// Its pixel inspector, where it has one.
    pub inspect: Option<&'static dyn Inspect>,
}

impl UvComparison {
    /// The comparison that `offer`s `render`'s panels, under figures
    /// titled `what` and panels labelled `labels` (the wrong one first);
    /// no panels before them, no inspector.
    pub const fn new(
        offer: Offer,
        render: Render,
        what: &'static str,
        labels: [&'static str; 2],
    ) -> UvComparison {
        UvComparison {
            offer,
            render,
            what,
            labels,
            before: None,
            inspect: None,
        }
    }

    /// The same, its figure showing `before`'s panels first.
    pub const fn before(self, before: Before) -> UvComparison {
        UvComparison {
            before: Some(before),
            ..self
        }
    }

    /// The same, with the pixel inspector `inspect` (`--inspect X,Y`).
    pub const fn inspected(self, inspect: &'static dyn Inspect) -> UvComparison {
        UvComparison {
            offer: self.offer.inspected(),
            inspect: Some(inspect),
            ..self
        }
    }
}

impl Comparison for UvComparison {
    fn offer(&self) -> Offer {
        self.offer
    }

    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        let scene = uv_scene(view)?;
        let shading = Shading::for_view(view, &scene)?;
        Ok(shading.raw(&(self.render)(&scene, interpolation)?))
    }

    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        let scene = uv_scene(view)?;
        let shading = Shading::for_view(view, &scene)?;
        let mut panels = self.before.map_or(Vec::new(), |b| b(&scene, &shading));
        for (label, interpolation) in self.labels.into_iter().zip(Interpolation::BOTH) {
            panels.push((
                label,
                shading.display(&(self.render)(&scene, interpolation)?),
            ));
        }
        let labelled: Vec<_> = panels.iter().map(|(l, r)| (*l, r)).collect();
        Ok(Picture::Rgb8(canvas::figure(
            &quad_title(view, self.what),
            &labelled,
        )))
    }

    fn inspect(&self, view: &View, pixel: (u32, u32)) -> Option<Result<Inspection, DrawError>> {
        let inspect = self.inspect?;
        Some(uv_scene(view).and_then(|scene| {
            let shading = Shading::for_view(view, &scene)?;
            let texels = shading.surface.texels();
            let mut inspection = two_panels(pixel, self.labels, texels, |mode| {
                inspect.panel(&scene, mode, pixel, texels)
            })?;
            for lines in inspection.sections.iter_mut().flat_map(|s| &mut s.lines) {
                let uv = lines.iter().find_map(|l| match (&*l.key, &l.value) {
                    ("uv", Value::Numbers(uv)) => Some([uv[0] as f32, uv[1] as f32]),
                    _ => None,
                });
                if let Some(uv) = uv {
                    lines.push(colour_line(shading.colour(uv)));
                }
            }
            Ok(inspection)
        }))
    }
}

/// The scene of a `quad` or `floor` view.
pub fn uv_scene(view: &View) -> Result<Scene, DrawError> {
    match &view.scene {
        SceneRequest::Quad(q) => Ok(q.scene()),
        SceneRequest::Floor(f) => Ok(f.scene()),
        other => Err(DrawError::Unsupported(other.name())),
    }
}

/// What the checker shading of a `quad` or `floor` panel shows:
/// `SCENES.md`'s checkerboard, or the `--texture` file sampled as a 2D
/// texture (nearest texel, row 0 at the file's bottom).
#[derive(Clone, Debug, PartialEq)]
pub enum Surface {
    /// The procedural checkerboard with this many squares a side.
    Checks(u32),
    /// A texture read from a file.
    Texture(Raster<[u8; 3]>),
}

impl Surface {
    /// Its size in texels (the checkerboard: its squares a side), the
    /// unit of a texel's address.
    pub fn texels(&self) -> (u32, u32) {
        match self {
            Surface::Checks(c) => (*c, *c),
            Surface::Texture(t) => (t.width(), t.height()),
        }
    }

    /// Each covered pixel of `uv` coloured by the surface there, the rest
    /// [`canvas::BACKGROUND`].
    pub fn shade(&self, uv: &UvBuffer) -> Raster<[u8; 3]> {
        match self {
            Surface::Checks(checks) => shade_checker(uv, *checks),
            Surface::Texture(texture) => canvas::shade_texture(uv, texture),
        }
    }
}

/// How a view colours texture coordinates: its [`Shade`] on its [`Surface`].
#[derive(Clone, Debug, PartialEq)]
pub struct Shading {
    /// Checker (the surface's colours) or the uv image.
    pub shade: Shade,
    /// The checkerboard or the view's texture.
    pub surface: Surface,
}

impl Shading {
    /// The shading `view` asks for on `scene`: its `--texture`, read now,
    /// or the scene's checkerboard.
    pub fn for_view(view: &View, scene: &Scene) -> Result<Self, DrawError> {
        let surface = match &view.texture {
            Some(path) => canvas::read_texture(path, "texture")
                .map(Surface::Texture)
                .map_err(DrawError::Refused)?,
            None => Surface::Checks(scene.checks),
        };
        Ok(Shading {
            shade: view.shade,
            surface,
        })
    }

    /// A raw panel: 8-bit colours, or the 16-bit uv image of `SCENES.md`.
    pub fn raw(&self, uv: &UvBuffer) -> Picture {
        match self.shade {
            Shade::Uv => Picture::from(&shade_uv(uv)),
            _ => Picture::from(&self.surface.shade(uv)),
        }
    }

    /// The colour [`Shading::raw`] gives a pixel whose texture
    /// coordinates are `uv` (what the pixel inspector reports).
    pub fn colour(&self, uv: [f32; 2]) -> [u16; 3] {
        let mut one = UvBuffer::new(1, 1, None);
        one.set(0, 0, Some(glam::Vec2::from_array(uv)));
        self.raw(&one).channels(0, 0).expect("a 1 x 1 picture")
    }

    /// A panel for a figure (the uv image reduced to 8 bits).
    pub fn display(&self, uv: &UvBuffer) -> Raster<[u8; 3]> {
        match self.shade {
            Shade::Uv => shade_uv(uv).map(|p| p.map(|c| (c >> 8) as u8)),
            _ => self.surface.shade(uv),
        }
    }
}

/// A raw panel of the checkerboard of `checks` squares: [`Shading::raw`].
pub fn raw(uv: &UvBuffer, shade: Shade, checks: u32) -> Picture {
    Shading {
        shade,
        surface: Surface::Checks(checks),
    }
    .raw(uv)
}

/// A figure's panel of the checkerboard of `checks` squares: [`Shading::display`].
pub fn display(uv: &UvBuffer, shade: Shade, checks: u32) -> Raster<[u8; 3]> {
    Shading {
        shade,
        surface: Surface::Checks(checks),
    }
    .display(uv)
}

/// The title of a figure of the `quad` or `floor` scene.
pub fn quad_title(view: &View, what: &str) -> String {
    match &view.scene {
        SceneRequest::Quad(q) => format!(
            "{what}: tilt {} deg, fov {} deg, distance {}",
            q.tilt_deg, q.fov_deg, q.distance
        ),
        SceneRequest::Floor(f) => format!(
            "{what}: floor, pitch {} deg, fov {} deg",
            f.pitch_deg, f.fov_deg
        ),
        _ => what.to_string(),
    }
}
