//! The `bumps` scene: the tilted quad with a tangent-space normal map,
//! through the pipeline, its fragment shader decoding `n = 2 rgb - 1`.

use crate::{TangentFrame, bevelled_tiles, decode, flip_green, read_normal_map, sample_nearest};
use canvas::{Picture, Raster, UvBuffer, checker, shade_uv};
use clipping::ClipVertex;
use glam::{DVec3, Mat4, Vec2, Vec3};
use pipeline::{Framebuffer, draw};
use scenes::cli::{Convention, Panel, Request, SceneRequest, Shade};
pub use scenes::comparison::{DrawError, Mode};
use scenes::{NeedsClipping, Quad};
use std::fmt;

/// Texels a checker square in the procedural map.
pub const TILE_TEXELS: u32 = 32;
/// The direction to the light, in eye space (up, left, towards the eye).
pub const LIGHT: DVec3 = DVec3::new(-0.45, 0.55, 0.70);

/// How the fragment shader turns a texel into a normal: right, or one of
/// the two mistakes students make.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decoding {
    /// `n_t = 2 c - 1` in the map's own convention.
    Right,
    /// `n_t = c`: the `2 c - 1` forgotten, every normal tipped to `+x +y`.
    Without2cMinus1,
    /// The green channel read in the other convention (a DirectX map read as OpenGL).
    GreenFlipped,
}

/// Why the `bumps` scene could not be drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum BumpsError {
    /// The quad reaches the near or far plane (this scene needs it in front).
    NeedsClipping(NeedsClipping),
    /// The normal map could not be read.
    Map(crate::MapError),
    /// Not the bumps scene.
    Unsupported,
}

impl fmt::Display for BumpsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BumpsError::NeedsClipping(e) => e.fmt(f),
            BumpsError::Map(e) => e.fmt(f),
            BumpsError::Unsupported => f.write_str("this binary draws only the bumps scene"),
        }
    }
}

impl std::error::Error for BumpsError {}

/// The `bumps` scene's tangent frame, the same at every point of the quad
/// (`SCENES.md`): `T = R (1,0,0)`, `B = R (0,1,0)`, `N = R (0,0,1)` with
/// `R = rotation_x(-tilt)`, in eye space.
pub fn quad_frame(quad: &Quad) -> TangentFrame {
    let r = Mat4::from_rotation_x(-quad.tilt_deg.to_radians());
    let axis = |v: Vec3| r.transform_vector3(v).as_dvec3();
    TangentFrame {
        t: axis(Vec3::X),
        b: axis(Vec3::Y),
        n: axis(Vec3::Z),
        mirrored: false,
    }
}

/// The eye-space normal at texture coordinates `uv`: the texel, decoded
/// as `decoding` says (`convention` is the map's), out of tangent space.
pub fn normal_at(
    map: &Raster<[u8; 3]>,
    frame: &TangentFrame,
    uv: Vec2,
    convention: Convention,
    decoding: Decoding,
) -> DVec3 {
    let texel = sample_nearest(map, uv);
    let mut n_t = match decoding {
        Decoding::Without2cMinus1 => DVec3::from_array(texel.map(|c| c as f64 / 255.0)),
        _ => decode(texel.map(u32::from), 255).unwrap_or(DVec3::Z),
    };
    let dx = convention == Convention::Dx;
    if dx != (decoding == Decoding::GreenFlipped) {
        n_t = flip_green(n_t);
    }
    frame.to_frame(n_t).unwrap_or(frame.n)
}

/// The eye-space normal at every pixel of the quad (`None` off it), the
/// texture coordinates interpolated as `mode` says; and the coordinates.
pub fn render(
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    decoding: Decoding,
    mode: Mode,
) -> Result<Raster<Option<(DVec3, Vec2)>>, NeedsClipping> {
    let mut fb = Framebuffer::new(quad.scene().viewport, None);
    draw_normals(&mut fb, quad, map, convention, decoding, mode)?;
    Ok(fb.color)
}

/// [`render`] into `fb` (its scissor rectangle, its depth test).
pub fn draw_normals(
    fb: &mut Framebuffer<Option<(DVec3, Vec2)>>,
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    decoding: Decoding,
    mode: Mode,
) -> Result<(), NeedsClipping> {
    let scene = quad.scene();
    for &tri in &scene.triangles {
        scene.project_unclipped(tri)?; // the scene is defined only in front of the near plane
    }
    let pm = scene.clip_from_object().as_dmat4();
    let frame = quad_frame(quad);
    let vertices: Vec<(Vec3, Vec2)> = scene
        .positions
        .iter()
        .copied()
        .zip(scene.tex_coords.iter().copied())
        .collect();
    draw(
        fb,
        rational::demo::interpolation(mode),
        &vertices,
        &scene.triangles,
        |&(p, uv)| ClipVertex {
            clip: pm * p.as_dvec3().extend(1.0),
            varyings: uv.as_dvec2().to_array(),
        },
        |varying_uv| {
            let uv = Vec2::from_array(varying_uv);
            Some(Some((normal_at(map, &frame, uv, convention, decoding), uv)))
        },
    );
    Ok(())
}

/// `round((n / 2 + 0.5) 255)` per channel (`--shade normal`).
pub fn normal_colour(n: DVec3) -> [u8; 3] {
    (n / 2.0 + 0.5)
        .to_array()
        .map(|c| (c * 255.0).round().clamp(0.0, 255.0) as u8)
}

/// The lit colour: the checkerboard as diffuse colour, `albedo (0.25 +
/// 0.75 max(0, n · l))` with the directional light [`LIGHT`].
pub fn lit_colour(n: DVec3, uv: Vec2, checks: u32) -> [u8; 3] {
    let albedo = if checker(uv, checks) == canvas::LIGHT {
        [235.0, 225.0, 200.0]
    } else {
        [150.0, 70.0, 60.0]
    };
    let diffuse = 0.25 + 0.75 * n.dot(LIGHT.normalize()).max(0.0);
    albedo.map(|a| (a * diffuse).round().clamp(0.0, 255.0) as u8)
}

/// The normal map a request names, or the procedural one: `checks` tiles
/// a side of [`TILE_TEXELS`] texels each, fewer where that would pass
/// [`crate::MAX_SIDE`] texels a side (more than 256 checks), and refused,
/// before anything is allocated, where a tile would have fewer than 4.
pub fn map_for(
    quad: &Quad,
    path: Option<&std::path::Path>,
) -> Result<Raster<[u8; 3]>, crate::MapError> {
    match path {
        Some(p) => read_normal_map(p),
        None => {
            let texels = TILE_TEXELS.min(crate::MAX_SIDE / quad.checks.max(1));
            if texels < 4 {
                return Err(crate::MapError(format!(
                    "--checks {}: the procedural normal map needs 4 texels a tile, {} x {} texels in all; at most {} a side: lower --checks to {} or less",
                    quad.checks,
                    4 * quad.checks as u64,
                    4 * quad.checks as u64,
                    crate::MAX_SIDE,
                    crate::MAX_SIDE / 4
                )));
            }
            Ok(bevelled_tiles(quad.checks, texels))
        }
    }
}

/// The picture a request asks for: a raw panel (`--shade normal` as
/// `SCENES.md` defines it, `lit`, `checker` or `uv`), or the figure with
/// the two mistakes beside the two interpolation modes.
pub fn comparison(request: &Request) -> Result<Picture, BumpsError> {
    let SceneRequest::Bumps(quad, map_path, convention) = &request.scene else {
        return Err(BumpsError::Unsupported);
    };
    let map = map_for(quad, map_path.as_deref()).map_err(BumpsError::Map)?;
    let draw_panel =
        |mode: Mode, decoding: Decoding| -> Result<Raster<Option<(DVec3, Vec2)>>, BumpsError> {
            render(quad, &map, *convention, decoding, mode).map_err(BumpsError::NeedsClipping)
        };
    let colour = |panel: &Raster<Option<(DVec3, Vec2)>>| -> Raster<[u8; 3]> {
        panel.map(|p| match p {
            None => canvas::BACKGROUND,
            Some((n, uv)) => match request.shade {
                Shade::Normal => normal_colour(n),
                Shade::Checker => checker(uv, quad.checks),
                Shade::Uv => canvas::uv_rgb16(uv).map(|c| (c >> 8) as u8),
                Shade::Lit => lit_colour(n, uv, quad.checks),
            },
        })
    };
    let raw = |mode: Mode| -> Result<Picture, BumpsError> {
        let panel = draw_panel(mode, Decoding::Right)?;
        Ok(match request.shade {
            Shade::Uv => Picture::from(&shade_uv(&uvs(&panel))),
            _ => Picture::from(&colour(&panel)),
        })
    };
    match request.panel {
        Panel::Affine => raw(Mode::Affine),
        Panel::Correct => raw(Mode::Correct),
        Panel::Both => {
            let panels = [
                (
                    "uv noperspective (wrong)",
                    colour(&draw_panel(Mode::Affine, Decoding::Right)?),
                ),
                (
                    "uv smooth (correct)",
                    colour(&draw_panel(Mode::Correct, Decoding::Right)?),
                ),
                (
                    "decoded without 2 rgb - 1",
                    colour(&draw_panel(Mode::Correct, Decoding::Without2cMinus1)?),
                ),
                (
                    "green read the wrong way (DirectX map read as OpenGL)",
                    colour(&draw_panel(Mode::Correct, Decoding::GreenFlipped)?),
                ),
            ];
            let labelled: Vec<(&str, &Raster<[u8; 3]>)> =
                panels.iter().map(|(l, r)| (*l, r)).collect();
            let title = format!(
                "bumps: a normal map on the quad, tilt {} deg, fov {} deg",
                quad.tilt_deg, quad.fov_deg
            );
            Ok(Picture::Rgb8(canvas::figure(&title, &labelled)))
        }
    }
}

fn uvs(panel: &Raster<Option<(DVec3, Vec2)>>) -> UvBuffer {
    panel.map(|p| p.map(|(_, uv)| uv))
}
