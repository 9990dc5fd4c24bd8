//! The affine-versus-correct comparison that every concept crate draws:
//! its render function in, the panel or figure a request asks for out.

use crate::cli::{Panel, Request, SceneRequest, Shade};
use crate::{NeedsClipping, Scene};
use canvas::{Picture, Raster, UvBuffer, shade_checker, shade_uv};
use std::fmt;

/// The two panels of a comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Varyings interpolated linearly in window coordinates: wrong.
    Affine,
    /// Varyings affine in object coordinates: correct.
    Correct,
}

/// Why a comparison could not be drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum DrawError {
    /// A vertex lies outside the near or far plane and the binary does not clip.
    NeedsClipping(NeedsClipping),
    /// The binary does not draw the scene asked for.
    Unsupported(&'static str),
    /// The `--texture` file could not be read (the one-line reason).
    Texture(String),
}

impl fmt::Display for DrawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DrawError::NeedsClipping(e) => e.fmt(f),
            DrawError::Unsupported(what) => write!(f, "this binary does not draw {what}"),
            DrawError::Texture(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for DrawError {}

impl From<NeedsClipping> for DrawError {
    fn from(e: NeedsClipping) -> Self {
        DrawError::NeedsClipping(e)
    }
}

/// A function that renders a scene's texture coordinates in one mode.
pub type Render = fn(&Scene, Mode) -> Result<UvBuffer, NeedsClipping>;

/// The labels of a figure's two panels.
#[derive(Clone, Copy, Debug)]
pub struct Labels {
    /// Over the affine panel.
    pub affine: &'static str,
    /// Over the correct panel.
    pub correct: &'static str,
}

/// The scene of a `quad` or `floor` request.
pub fn uv_scene(request: &Request) -> Result<Scene, DrawError> {
    match &request.scene {
        SceneRequest::Quad(q) => Ok(q.scene()),
        SceneRequest::Floor(f) => Ok(f.scene()),
        _ => Err(DrawError::Unsupported("that scene")),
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
    /// The surface `request` asks for on `scene`: its `--texture`, read
    /// now, or the scene's checkerboard.
    pub fn for_request(request: &Request, scene: &Scene) -> Result<Self, DrawError> {
        match &request.texture {
            Some(path) => canvas::read_texture(path, "texture")
                .map(Surface::Texture)
                .map_err(DrawError::Texture),
            None => Ok(Surface::Checks(scene.checks)),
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

/// What `request` asks for, drawn by `render`: a raw panel (8-bit checker
/// colours, or the texture's, or the 16-bit uv image of `SCENES.md`), or
/// the labelled figure.
pub fn draw(
    request: &Request,
    render: Render,
    labels: Labels,
    title: &str,
) -> Result<Picture, DrawError> {
    let scene = uv_scene(request)?;
    let surface = Surface::for_request(request, &scene)?;
    match request.panel {
        Panel::Affine => Ok(raw_on(
            &render(&scene, Mode::Affine)?,
            request.shade,
            &surface,
        )),
        Panel::Correct => Ok(raw_on(
            &render(&scene, Mode::Correct)?,
            request.shade,
            &surface,
        )),
        Panel::Both => {
            let affine = display_on(&render(&scene, Mode::Affine)?, request.shade, &surface);
            let correct = display_on(&render(&scene, Mode::Correct)?, request.shade, &surface);
            let panels = [(labels.affine, &affine), (labels.correct, &correct)];
            Ok(Picture::Rgb8(canvas::figure(title, &panels)))
        }
    }
}

/// A raw panel: the uv buffer shaded as `SCENES.md` says.
pub fn raw(uv: &UvBuffer, shade: Shade, checks: u32) -> Picture {
    raw_on(uv, shade, &Surface::Checks(checks))
}

/// [`raw`] on `surface`.
pub fn raw_on(uv: &UvBuffer, shade: Shade, surface: &Surface) -> Picture {
    match shade {
        Shade::Uv => Picture::from(&shade_uv(uv)),
        _ => Picture::from(&surface.shade(uv)),
    }
}

/// The uv buffer shaded for a figure (the uv image reduced to 8 bits).
pub fn display(uv: &UvBuffer, shade: Shade, checks: u32) -> Raster<[u8; 3]> {
    display_on(uv, shade, &Surface::Checks(checks))
}

/// [`display`] on `surface`.
pub fn display_on(uv: &UvBuffer, shade: Shade, surface: &Surface) -> Raster<[u8; 3]> {
    match shade {
        Shade::Uv => shade_uv(uv).map(|p| p.map(|c| (c >> 8) as u8)),
        _ => surface.shade(uv),
    }
}

/// The title of a figure of the `quad` scene.
pub fn quad_title(request: &Request, what: &str) -> String {
    match &request.scene {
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
