//! The picture: a pure function of the [`State`] and the textures. The
//! view shown is prepared once a frame ([`prepared`]: its crate's
//! [`pipeline::live::Live`], or OpenGL's under `o`), the same object whose
//! panel the matching comparison binary writes, so a state shows exactly
//! what that binary writes; [`live`] is the one choice by scene.

use crate::state::{DrawnBy, Panel, State};
use canvas::{Mipmap, Picture, Raster};
use cubemap::CubeMap;
use cubemap::demo::LiveSkybox;
use normals::demo::LiveBumps;
use opengl::live::LiveGl;
pub use pipeline::live::{HEAT_DECADES, ONE_PANEL_ONLY, decades, heat};
use pipeline::live::{Live, LiveUv, Nearest, Pass, Texture};
use reflection::demo::LiveMirror;
use scenes::inspection::{Inspection, Line, Value};
use scenes::{Filter, Interpolation, SceneName, SceneRequest, View};
use std::path::PathBuf;

/// The textures the view shown reads, loaded once for as long as it
/// reads the same ones ([`Assets::source`]).
pub struct Assets {
    /// What they were read for: the view's scene, files, exposure and
    /// checks. When the view shown asks for others, they are read again.
    pub source: Source,
    /// `skybox`'s and `mirror`'s environment.
    pub cube: Option<CubeMap>,
    /// `bumps`' tangent-space normal map.
    pub normal_map: Option<normals::demo::NormalMap>,
    /// The view's checkerboard as a mipmapped texture.
    pub checker: Mipmap,
    /// `--texture`: the file's texels (for nearest, as the binaries read
    /// them) and its mipmap (for the filters), in place of the checkerboard.
    pub texture: Option<(Raster<[u8; 3]>, Mipmap)>,
}

/// What a view's textures are read from: the scene, its files, its
/// exposure and its checks (the procedural textures' size).
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    scene: SceneName,
    files: [Option<PathBuf>; 3],
    exposure: f32,
    checks: u32,
}

impl Source {
    /// What `view` reads.
    pub fn of(view: &View) -> Source {
        Source {
            scene: view.scene.name(),
            files: [
                view.texture.clone(),
                view.environment().map(PathBuf::from),
                view.normal_map().map(PathBuf::from),
            ],
            exposure: view.exposure,
            checks: view.checks(),
        }
    }
}

/// Texels a checker square in the mipmapped checkerboards (at most).
pub const TEXELS_PER_CHECK: u32 = 8;
/// The largest side of a mipmapped checkerboard.
pub const MAX_CHECKER_TEXTURE: u32 = 2048;

impl Assets {
    /// The mipmap the view's filters read: its texture's, or its checkerboard's.
    pub fn mipmap(&self) -> &Mipmap {
        self.texture.as_ref().map_or(&self.checker, |(_, m)| m)
    }

    /// The textures the view `state` shows names: its files, or the
    /// procedural ones; a one-line error if a file cannot be read.
    pub fn load(state: &State) -> Result<Assets, String> {
        let view = state.view();
        let source = Source::of(view);
        let cube = match view.has_environment() {
            true => Some(
                cubemap::demo::map_for_exposed(view.environment(), view.exposure)
                    .map_err(|e| e.to_string())?,
            ),
            false => None,
        };
        let normal_map = match (&view.scene, view.normal_map()) {
            (SceneRequest::Bumps(quad, ..), path) => Some(normals::demo::NormalMap::new(
                normals::demo::map_for(quad, path).map_err(|e| e.to_string())?,
            )),
            _ => None,
        };
        let texture = match (&view.texture, view.has_texture()) {
            (Some(path), true) => {
                let t = canvas::read_texture(path, "texture")?;
                let mip = Mipmap::from_texture(&t);
                Some((t, mip))
            }
            _ => None,
        };
        Ok(Assets {
            checker: checker_texture(source.checks.max(1)),
            source,
            cube,
            normal_map,
            texture,
        })
    }

    /// Whether these are the textures `state`'s view reads.
    pub fn serve(&self, state: &State) -> bool {
        self.source == Source::of(state.view())
    }
}

/// The checkerboard of `checks` squares as a square power-of-two texture
/// of about [`TEXELS_PER_CHECK`] texels a square, with its mipmap.
pub fn checker_texture(checks: u32) -> Mipmap {
    let size = (checks.saturating_mul(TEXELS_PER_CHECK))
        .next_power_of_two()
        .clamp(64, MAX_CHECKER_TEXTURE);
    Mipmap::checkerboard(size, checks)
}

/// The view `state` shows, as the crate that draws it offers it live
/// ([`pipeline::live::Live`]): the one place the viewer chooses by scene.
pub fn live<'a>(state: &'a State, assets: &'a Assets) -> Result<Box<dyn Live + 'a>, String> {
    let missing = || "the textures of this view are not loaded".to_string();
    let view = state.view();
    Ok(match &view.scene {
        SceneRequest::Quad(q) => Box::new(LiveUv {
            scene: q.scene(),
            shade: view.shade,
            texture: texture(view, assets),
        }),
        SceneRequest::Floor(f) => Box::new(LiveUv {
            scene: f.scene(),
            shade: view.shade,
            texture: texture(view, assets),
        }),
        SceneRequest::Skybox(sky, _) => Box::new(LiveSkybox {
            sky,
            map: assets.cube.as_ref().ok_or_else(missing)?,
        }),
        SceneRequest::Mirror(quad, material, eta, _) => Box::new(LiveMirror {
            quad,
            env: assets.cube.as_ref().ok_or_else(missing)?,
            material: *material,
            eta: *eta as f64,
        }),
        SceneRequest::Bumps(quad, _, convention) => Box::new(LiveBumps {
            quad,
            map: assets.normal_map.as_ref().ok_or_else(missing)?,
            convention: *convention,
            shade: view.shade,
        }),
    })
}

/// The 2D texture of `quad` and `floor`: the `--texture` file's texels and
/// mipmap, or the view's checkerboard.
pub fn texture<'a>(view: &View, assets: &'a Assets) -> Texture<'a> {
    match &assets.texture {
        Some((texels, mipmap)) => Texture {
            nearest: Nearest::Texels(texels),
            mipmap: Some(mipmap),
        },
        None => Texture {
            nearest: Nearest::Checks(Source::of(view).checks),
            mipmap: Some(&assets.checker),
        },
    }
}

/// The view `state` shows, prepared for who draws it: the CPU
/// pipeline's crate ([`live`]), or OpenGL (`o`: [`opengl::live::LiveGl`]).
pub fn prepared<'a>(state: &'a State, assets: &'a Assets) -> Result<Box<dyn Live + 'a>, String> {
    match state.drawn_by {
        DrawnBy::OpenGl => Ok(Box::new(LiveGl {
            view: state.view(),
            mipmap: assets.mipmap(),
        })),
        DrawnBy::Cpu | DrawnBy::Apart => live(state, assets),
    }
}

/// The picture for `state`, in window coordinates (row 0 at the bottom):
/// drawn by the CPU pipeline, by OpenGL, or both, shown where they differ.
pub fn render(state: &State, assets: &Assets) -> Result<Raster<[u8; 3]>, String> {
    render_noted(state, assets).0
}

/// [`render`], and the overlay's line for it where OpenGL draws: who
/// renders, or how many pixels differ.
pub fn render_noted(
    state: &State,
    assets: &Assets,
) -> (Result<Raster<[u8; 3]>, String>, Option<String>) {
    match state.drawn_by {
        DrawnBy::Cpu => (drawn(state, assets), None),
        DrawnBy::OpenGl => {
            let who = opengl::draw::renderer().map(|r| format!("o: drawn by OpenGL, {r}"));
            (drawn(state, assets), who.ok())
        }
        DrawnBy::Apart => {
            let by_gl = State {
                drawn_by: DrawnBy::OpenGl,
                ..state.clone()
            };
            let both = drawn(state, assets).and_then(|cpu| Ok((cpu, drawn(&by_gl, assets)?)));
            match both.and_then(|(cpu, gl)| crate::gl::apart(&gl, &cpu)) {
                Ok((map, line)) => (Ok(map), Some(line)),
                Err(e) => (Err(e), None),
            }
        }
    }
}

/// The picture for `state` drawn by the view prepared ([`prepared`]).
pub fn drawn(state: &State, assets: &Assets) -> Result<Raster<[u8; 3]>, String> {
    let live = prepared(state, assets)?;
    let vp = live.viewport();
    let frame = |passes: &[Pass]| live.frame(passes, state.filter()).map_err(message);
    match state.panel {
        Panel::Affine => frame(&[Pass::whole(vp, Interpolation::NoPerspective)]),
        Panel::Correct => frame(&[Pass::whole(vp, Interpolation::Smooth)]),
        // Drawn as OpenGL draws two passes into one frame buffer: the
        // scissor on the left half for the affine pass, on the right half
        // for the correct one. Each pixel is the one its own panel has (the
        // scissored rasterizer steps across the cut, bit for bit); only
        // the mipmapped filter's level of detail, taken across each
        // pixel's 2 x 2 quad, mixes the two along the seam.
        Panel::Split => frame(&Pass::split(vp)),
        Panel::Difference => live.difference().map_err(message),
    }
}

/// The picture as the PNG the S key saves: a raw panel as its comparison
/// binary (or the `opengl` binary) writes it, the 16-bit uv image for the
/// uv shading; else the picture on screen.
pub fn picture(state: &State, assets: &Assets) -> Result<Picture, String> {
    let mode = match state.panel {
        Panel::Affine => Some(Interpolation::NoPerspective),
        Panel::Correct => Some(Interpolation::Smooth),
        _ => None,
    };
    match mode {
        Some(mode) if state.filter() == Filter::Nearest => {
            prepared(state, assets)?.panel(mode).map_err(message)
        }
        _ => Ok(Picture::from(&render(state, assets)?)),
    }
}

/// An error's one-line message.
fn message(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The inspector at the pinned pixel: the scene's own inspection (what
/// its comparison binary's `--inspect` prints, with the mipmap's level
/// where that filter is on), each colour line replaced by the colour the
/// pixel has in `picture`, the frame on screen. `None`: nothing pinned.
pub fn inspect(
    state: &State,
    assets: &Assets,
    picture: Option<&Raster<[u8; 3]>>,
) -> Option<Result<Inspection, String>> {
    let at = state.pinned?;
    let inspection = match live(state, assets) {
        Ok(live) => live.inspect(at, state.filter()).map_err(message),
        Err(e) => Err(e),
    };
    Some(inspection.map(|mut inspection| {
        let on_screen = picture.map(|p| p.get(at.0, at.1));
        for lines in inspection.sections.iter_mut().flat_map(|s| &mut s.lines) {
            lines.retain(|l| l.key != "colour");
            if let Some(c) = on_screen {
                lines.push(Line::new(
                    "colour",
                    "colour on screen (r, g, b)",
                    Value::Address(c.map(u64::from).to_vec()),
                ));
            }
        }
        inspection
    }))
}

/// The sections the inspector's panel shows at `(i, j)`: the mode the
/// picture shows there (the split's half), both for the heat map.
pub fn inspected_sections(state: &State, (i, _): (u32, u32)) -> &'static [&'static str] {
    match state.panel {
        Panel::Affine => &["noperspective"],
        Panel::Correct => &["smooth"],
        Panel::Split if i < state.size().0 / 2 => &["noperspective"],
        Panel::Split => &["smooth"],
        Panel::Difference => &["noperspective", "smooth"],
    }
}
