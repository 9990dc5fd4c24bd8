//! The picture: a pure function of the [`State`] and the textures. Each
//! scene is drawn by its crate's own render function, through the
//! workspace's pipeline, so a state shows exactly what the matching
//! comparison binary writes.

use crate::state::{Filter, Panel, State};
use canvas::{BACKGROUND, Mipmap, Picture, Raster, UvBuffer, lod};
use cubemap::CubeMap;
use glam::{DVec3, Vec2, Vec3};
use normals::demo::Decoding;
use pipeline::{Framebuffer, Scissor};
use scenes::Interpolation;
use scenes::Viewport;
use scenes::comparison::{display, raw};
use scenes::{SceneName, Shade};

/// The textures the scenes read, loaded once.
pub struct Assets {
    /// `skybox`'s and `mirror`'s environment.
    pub cube: CubeMap,
    /// `bumps`' tangent-space normal map.
    pub normal_map: Raster<[u8; 3]>,
    /// The checkerboard of `quad` (and `bumps`) as a mipmapped texture.
    pub quad_checker: Mipmap,
    /// The checkerboard of `floor` as a mipmapped texture.
    pub floor_checker: Mipmap,
    /// `--texture`: the file's texels (for nearest, as the binaries read
    /// them) and its mipmap (for the filters), in place of both checkerboards.
    pub texture: Option<(Raster<[u8; 3]>, Mipmap)>,
    /// The exposure the environment was tone-mapped with.
    pub exposure: f32,
}

/// Texels a checker square in the mipmapped checkerboards (at most).
pub const TEXELS_PER_CHECK: u32 = 8;
/// The largest side of a mipmapped checkerboard.
pub const MAX_CHECKER_TEXTURE: u32 = 2048;

impl Assets {
    /// The textures `state` names: its cube map and normal map files, or
    /// the procedural ones; a one-line error if a file cannot be read.
    pub fn load(state: &State) -> Result<Assets, String> {
        let cube = cubemap::demo::map_for_exposed(state.cubemap.as_deref(), state.exposure)
            .map_err(|e| e.to_string())?;
        let normal_map = normals::demo::map_for(&state.quad, state.normal_map.as_deref())
            .map_err(|e| e.to_string())?;
        let texture = match &state.texture {
            Some(path) => {
                let t = canvas::read_texture(path, "texture")?;
                let mip = Mipmap::from_texture(&t);
                Some((t, mip))
            }
            None => None,
        };
        Ok(Assets {
            cube,
            normal_map,
            quad_checker: checker_texture(state.quad.checks),
            floor_checker: checker_texture(state.floor.checks),
            texture,
            exposure: state.exposure,
        })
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

/// The heat map's scale, one decade a colour: black up to 1/100 apart, red
/// at 1/10, yellow at 1, white from 10 up; in checks for texture
/// coordinates (the quad parts by about a check, the floor by tens), in
/// degrees for directions (a texel of the procedural cube map is about a
/// third of a degree).
pub const HEAT_DECADES: [f32; 4] = [0.01, 0.1, 1.0, 10.0];
/// A pixel covered in one panel and not in the other.
pub const ONE_PANEL_ONLY: [u8; 3] = [220, 0, 220];

/// The picture for `state`, in window coordinates (row 0 at the bottom).
pub fn render(state: &State, assets: &Assets) -> Result<Raster<[u8; 3]>, String> {
    match state.panel {
        Panel::Affine => colour(state, assets, Interpolation::NoPerspective),
        Panel::Correct => colour(state, assets, Interpolation::Smooth),
        Panel::Split => split(state, assets),
        Panel::Difference => difference(state, assets),
    }
}

/// The picture as the PNG the S key saves: the 16-bit uv image of
/// `SCENES.md` for a raw uv panel (as the binaries write it), else the
/// picture on screen.
pub fn picture(state: &State, assets: &Assets) -> Result<Picture, String> {
    let mode = match state.panel {
        Panel::Affine => Some(Interpolation::NoPerspective),
        Panel::Correct => Some(Interpolation::Smooth),
        _ => None,
    };
    match (mode, state.shade()) {
        (Some(mode), Some(Shade::Uv)) => Ok(raw(&uv(state, assets, mode)?, Shade::Uv, 0)),
        _ => Ok(Picture::from(&render(state, assets)?)),
    }
}

/// One panel in colour: the scene in `mode`, shaded and filtered as `state` says.
pub fn colour(
    state: &State,
    assets: &Assets,
    mode: Interpolation,
) -> Result<Raster<[u8; 3]>, String> {
    let sampler = cube_sampler(state);
    match state.scene {
        SceneName::Quad | SceneName::Floor => {
            let (surface, texture) = checker(state, assets);
            Ok(shade(
                &uv(state, assets, mode)?,
                state.shade,
                state.filter(),
                surface,
                texture,
            ))
        }
        SceneName::Skybox => Ok(cubemap::demo::render_with(
            &state.skybox,
            &assets.cube,
            mode,
            sampler,
        )),
        SceneName::Mirror => {
            let (q, env, m, eta) = (&state.quad, &assets.cube, state.material, state.eta as f64);
            reflection::demo::render_with(q, env, m, eta, mode, sampler).map_err(message)
        }
        SceneName::Bumps => Ok(bumps_colour(state, &bumps(state, assets, mode)?)),
    }
}

/// The split view, drawn as OpenGL draws two passes into one frame
/// buffer: the scissor on the left half for the affine pass, on the right
/// half for the correct one. Each pixel is the one its own panel has (the
/// scissored rasterizer steps across the cut, bit for bit); only the
/// mipmapped filter's level of detail, taken from neighbouring pixels,
/// mixes the two along the seam.
pub fn split(state: &State, assets: &Assets) -> Result<Raster<[u8; 3]>, String> {
    let (width, height) = state.size();
    let viewport = Viewport { width, height };
    let half = width / 2;
    let passes = [
        (
            Scissor {
                x: 0,
                y: 0,
                width: half,
                height,
            },
            Interpolation::NoPerspective,
        ),
        (
            Scissor {
                x: half,
                y: 0,
                width: width - half,
                height,
            },
            Interpolation::Smooth,
        ),
    ];
    let sampler = cube_sampler(state);
    match state.scene {
        SceneName::Quad | SceneName::Floor => {
            let scene = match state.scene {
                SceneName::Floor => state.floor.scene(),
                _ => state.quad.scene(),
            };
            let mut fb = Framebuffer::new(viewport, None);
            for (scissor, mode) in passes {
                fb.scissor = scissor;
                pipeline::demo::draw_uv(&mut fb, &scene, mode);
            }
            let (surface, texture) = checker(state, assets);
            Ok(shade(
                &fb.color,
                state.shade,
                state.filter(),
                surface,
                texture,
            ))
        }
        SceneName::Skybox => {
            let mut fb = Framebuffer::new(viewport, BACKGROUND);
            for (scissor, mode) in passes {
                fb.scissor = scissor;
                cubemap::demo::draw_with(&mut fb, &state.skybox, &assets.cube, mode, sampler);
            }
            Ok(fb.color)
        }
        SceneName::Mirror => {
            let mut fb = Framebuffer::new(viewport, BACKGROUND);
            let (q, env, m, eta) = (&state.quad, &assets.cube, state.material, state.eta as f64);
            for (scissor, mode) in passes {
                fb.scissor = scissor;
                reflection::demo::draw_with(&mut fb, q, env, m, eta, mode, sampler)
                    .map_err(message)?;
            }
            Ok(fb.color)
        }
        SceneName::Bumps => {
            let mut fb = Framebuffer::new(viewport, None);
            for (scissor, mode) in passes {
                fb.scissor = scissor;
                let (map, convention) = (&assets.normal_map, state.convention);
                normals::demo::draw_normals(
                    &mut fb,
                    &state.quad,
                    map,
                    convention,
                    Decoding::Right,
                    mode,
                )
                .map_err(message)?;
            }
            Ok(bumps_colour(state, &fb.color))
        }
    }
}

/// `bumps`' normals and texture coordinates coloured as `state` says:
/// lit, the normal image, the checkerboard or the uv image.
fn bumps_colour(state: &State, normals: &Raster<Option<(DVec3, Vec2)>>) -> Raster<[u8; 3]> {
    let checks = state.quad.checks;
    normals.map(|p| match p {
        None => BACKGROUND,
        Some((n, uv)) => match state.bumps_shade {
            Shade::Normal => normals::demo::normal_colour(n),
            Shade::Checker => canvas::checker(uv, checks),
            Shade::Uv => canvas::uv_rgb16(uv).map(|c| (c >> 8) as u8),
            Shade::Lit => normals::demo::lit_colour(n, uv, checks),
        },
    })
}

/// The texture coordinates at every pixel (`quad`, `floor`, `bumps`),
/// through the pipeline; the cube-map scenes have none.
pub fn uv(state: &State, assets: &Assets, mode: Interpolation) -> Result<UvBuffer, String> {
    match state.scene {
        SceneName::Quad => Ok(pipeline::demo::render(&state.quad.scene(), mode).map_err(message)?),
        SceneName::Floor => {
            Ok(pipeline::demo::render(&state.floor.scene(), mode).map_err(message)?)
        }
        SceneName::Bumps => Ok(bumps(state, assets, mode)?.map(|p| p.map(|(_, uv)| uv))),
        SceneName::Skybox | SceneName::Mirror => {
            Err("this scene has no texture coordinates".into())
        }
    }
}

/// How the cube-map scenes read their map: bilinear where `state` asks
/// for it, else nearest (`SCENES.md`; a cube map has no mipmap here).
fn cube_sampler(state: &State) -> fn(&CubeMap, DVec3) -> Option<[u8; 3]> {
    match state.filter() {
        Filter::Bilinear => CubeMap::sample_bilinear,
        Filter::Nearest | Filter::Mipmapped => CubeMap::sample_nearest,
    }
}

/// An error's one-line message.
fn message(e: impl std::fmt::Display) -> String {
    e.to_string()
}

fn bumps(
    state: &State,
    assets: &Assets,
    mode: Interpolation,
) -> Result<Raster<Option<(DVec3, Vec2)>>, String> {
    normals::demo::render(
        &state.quad,
        &assets.normal_map,
        state.convention,
        Decoding::Right,
        mode,
    )
    .map_err(message)
}

fn checker<'a>(state: &State, assets: &'a Assets) -> (Surface<'a>, &'a Mipmap) {
    match (&assets.texture, state.scene) {
        (Some((t, mip)), SceneName::Quad | SceneName::Floor) => (Surface::Texture(t), mip),
        (_, SceneName::Floor) => (Surface::Checks(state.floor.checks), &assets.floor_checker),
        _ => (Surface::Checks(state.quad.checks), &assets.quad_checker),
    }
}

/// What nearest sampling reads: the checkerboard's rule, or the file's texels.
#[derive(Clone, Copy)]
pub enum Surface<'a> {
    /// `SCENES.md`'s checkerboard of this many squares.
    Checks(u32),
    /// A texture read from a file (row 0 at the bottom).
    Texture(&'a Raster<[u8; 3]>),
}

/// The texture coordinates shaded: the checkerboard read through
/// `filter` (nearest is `SCENES.md`'s `floor(u checks) + floor(v checks)`),
/// or the uv image reduced to 8 bits.
pub fn shade(
    uv: &UvBuffer,
    shade: Shade,
    filter: Filter,
    surface: Surface,
    texture: &Mipmap,
) -> Raster<[u8; 3]> {
    // Rounded by adding a half and truncating: the channels are >= 0 (no libm call per pixel).
    let texel = |[r, g, b]: [f32; 3]| [r, g, b].map(|x| (x.clamp(0.0, 255.0) + 0.5) as u8);
    match (shade, filter) {
        (Shade::Checker, Filter::Bilinear) => uv.map(|t| match t {
            Some(t) => texel(texture.bilinear(0, t)),
            None => BACKGROUND,
        }),
        (Shade::Checker, Filter::Mipmapped) => {
            let mut out = Raster::new(uv.width(), uv.height(), BACKGROUND);
            for j in 0..uv.height() {
                for i in 0..uv.width() {
                    if let (Some(t), Some(level)) = (uv.get(i, j), lod(uv, i, j, texture.size())) {
                        out.set(i, j, texel(texture.trilinear(level, t)));
                    }
                }
            }
            out
        }
        (Shade::Checker, Filter::Nearest) => match surface {
            Surface::Checks(checks) => display(uv, shade, checks),
            Surface::Texture(t) => canvas::shade_texture(uv, t),
        },
        _ => display(uv, shade, 0),
    }
}

/// The heat map: how far apart the affine and the correct panel look
/// their texture up at each pixel, on the decades of [`HEAT_DECADES`]:
/// `|uv_affine - uv_correct|` in checks, or for the cube-map scenes the
/// angle between the two directions, in degrees (as the chord
/// `|d_affine - d_correct|` of unit directions, within 1% of the angle
/// below 20 degrees).
pub fn difference(state: &State, assets: &Assets) -> Result<Raster<[u8; 3]>, String> {
    let (width, height) = state.size();
    let mut out = Raster::new(width, height, BACKGROUND);
    match state.scene {
        SceneName::Skybox | SceneName::Mirror => {
            let a = directions(state, assets, Interpolation::NoPerspective)?;
            let c = directions(state, assets, Interpolation::Smooth)?;
            for j in 0..height {
                let row = a.row(j).iter().zip(c.row(j));
                for (pixel, (p, q)) in out.row_mut(j).iter_mut().zip(row) {
                    *pixel = match (p, q) {
                        (Some(p), Some(q)) => heat(decades((*p - *q).length().to_degrees())),
                        (None, None) => continue,
                        _ => ONE_PANEL_ONLY,
                    };
                }
            }
        }
        _ => {
            // In checks of the checkerboard, or in texels of a texture.
            let checks = match checker(state, assets).0 {
                Surface::Checks(c) => c as f32,
                Surface::Texture(t) => t.width().max(t.height()) as f32,
            };
            let a = uv(state, assets, Interpolation::NoPerspective)?;
            let c = uv(state, assets, Interpolation::Smooth)?;
            for j in 0..height {
                let row = a.row(j).iter().zip(c.row(j));
                for (pixel, (p, q)) in out.row_mut(j).iter_mut().zip(row) {
                    *pixel = match (p, q) {
                        (Some(p), Some(q)) => heat(decades((*p - *q).length() * checks)),
                        (None, None) => continue,
                        _ => ONE_PANEL_ONLY,
                    };
                }
            }
        }
    }
    Ok(out)
}

/// The unit direction each pixel of a cube-map scene looks the cube map
/// up in (world coordinates), in `mode`: the fragment shader's texture
/// read kept instead of the texel.
pub fn directions(
    state: &State,
    assets: &Assets,
    mode: Interpolation,
) -> Result<Raster<Option<Vec3>>, String> {
    let (width, height) = state.size();
    let mut fb = Framebuffer::new(Viewport { width, height }, None);
    // A zero direction reads nothing; f32 keeps the angle to 1e-5 degrees.
    let keep = |_: &CubeMap, d: DVec3| d.try_normalize().map(|d| Some(d.as_vec3()));
    match state.scene {
        SceneName::Skybox => {
            cubemap::demo::draw_with(&mut fb, &state.skybox, &assets.cube, mode, keep)
        }
        SceneName::Mirror => {
            let (q, env, m, eta) = (&state.quad, &assets.cube, state.material, state.eta as f64);
            reflection::demo::draw_with(&mut fb, q, env, m, eta, mode, keep).map_err(message)?
        }
        _ => return Err("this scene reads no cube map".into()),
    }
    Ok(fb.color)
}

/// Where `x` falls on the heat map's scale: 0 up to the first of
/// [`HEAT_DECADES`], 1 from the last on, a third a decade, linear within
/// each (no logarithm per pixel).
pub fn decades(x: f32) -> f32 {
    for k in 0..3 {
        let (lo, hi) = (HEAT_DECADES[k], HEAT_DECADES[k + 1]);
        if x < hi {
            return (k as f32 + ((x - lo) / (hi - lo)).max(0.0)) / 3.0;
        }
    }
    1.0
}

/// The heat map's colour for `t` (0: black, then red, yellow, and white from 1 up).
pub fn heat(t: f32) -> [u8; 3] {
    const STOPS: [[f32; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [190.0, 20.0, 30.0],
        [255.0, 200.0, 0.0],
        [255.0, 255.0, 255.0],
    ];
    let x = t.clamp(0.0, 1.0) * 3.0;
    let k = (x as usize).min(2);
    let f = x - k as f32;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    [0, 1, 2].map(|c| (a[c] + f * (b[c] - a[c])).round() as u8)
}
