//! The `skybox` scene: the eye at the centre of the cube `[-1, 1]³`,
//! each fragment coloured by the cube map in the direction of its
//! object-space position `p`, the varying.

use crate::{CubeMap, Face};
use canvas::{BACKGROUND, Raster};
use clipping::ClipVertex;
use glam::{DMat4, DVec3, Vec3};
use pipeline::{FragmentInput, Framebuffer, Seen};
use scenes::inspection::Observer;
use scenes::{Filter, Interpolation, Skybox, Viewport, perspective};

/// The side of the procedural cube map's faces.
pub const PROCEDURAL_SIZE: u32 = 256;

/// The cube `[-1, 1]³`: its eight corners and its twelve triangles, two a face.
pub fn cube() -> ([DVec3; 8], [[usize; 3]; 12]) {
    let corners = std::array::from_fn(|k| {
        let bit = |b: usize| if k >> b & 1 == 1 { 1.0 } else { -1.0 };
        DVec3::new(bit(0), bit(1), bit(2))
    });
    // Corner k has x = bit 0, y = bit 1, z = bit 2.
    let faces = [
        [1, 3, 7, 5],
        [0, 4, 6, 2],
        [2, 6, 7, 3],
        [0, 1, 5, 4],
        [4, 5, 7, 6],
        [0, 2, 3, 1],
    ];
    let mut triangles = [[0; 3]; 12];
    for (k, [a, b, c, d]) in faces.into_iter().enumerate() {
        triangles[2 * k] = [a, b, c];
        triangles[2 * k + 1] = [a, c, d];
    }
    (corners, triangles)
}

/// `P V`: eye at the origin, `V = rotation_x(pitch) · rotation_y(yaw)`.
pub fn clip_from_world(sky: &Skybox) -> DMat4 {
    let vp = Viewport {
        width: sky.width,
        height: sky.height,
    };
    (perspective(sky.fov_deg, vp.aspect()) * sky.view()).as_dmat4()
}

/// What the eye sees looking around inside `map`: the cube through the
/// pipeline, `p` interpolated as `mode` says, `textureCube(map, p)` per
/// fragment (nearest); background where nothing is drawn.
pub fn render(sky: &Skybox, map: &CubeMap, mode: Interpolation) -> Raster<[u8; 3]> {
    render_with(sky, map, mode, CubeMap::sample_nearest)
}

/// [`render`] with the cube map read by `sample`: [`CubeMap::sample_nearest`]
/// (`SCENES.md`) or [`CubeMap::sample_bilinear`].
pub fn render_with(
    sky: &Skybox,
    map: &CubeMap,
    mode: Interpolation,
    sample: impl Fn(&CubeMap, DVec3) -> Option<[u8; 3]>,
) -> Raster<[u8; 3]> {
    let viewport = Viewport {
        width: sky.width,
        height: sky.height,
    };
    let mut fb = Framebuffer::new(viewport, BACKGROUND);
    draw_with(&mut fb, sky, map, mode, sample, None);
    fb.color
}

/// [`render_with`] into `fb` (its scissor rectangle, its depth test).
/// `sample` is the fragment shader's texture read, and makes the pixel:
/// a colour, or anything else of the direction (the viewer keeps the
/// direction itself, to compare two panels' lookups); `observe`, if
/// given, is handed what the pipeline holds at each fragment it writes
/// (the pixel inspector's source).
pub fn draw_with<P: Copy>(
    fb: &mut Framebuffer<P>,
    sky: &Skybox,
    map: &CubeMap,
    mode: Interpolation,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P>,
    observe: Option<Observer<'_, Seen<3>>>,
) {
    let (corners, triangles) = cube();
    pipeline::draw(
        fb,
        mode,
        &corners,
        &triangles,
        vertex_shader(sky),
        |direction: &FragmentInput<3>| {
            sample(map, DVec3::from_array(direction.value.map(f64::from)))
        },
        observe,
    );
}

/// [`draw_with`] in both modes at once, `noperspective` into
/// `framebuffers[0]` and `smooth` into `framebuffers[1]`
/// ([`pipeline::both::draw_both`]: the heat map's pass).
pub fn draw_both_with<P: Copy>(
    framebuffers: [&mut Framebuffer<P>; 2],
    sky: &Skybox,
    map: &CubeMap,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P>,
) {
    let (corners, triangles) = cube();
    pipeline::both::draw_both(
        framebuffers,
        &corners,
        &triangles,
        vertex_shader(sky),
        |_, p| sample(map, DVec3::from_array(p.map(f64::from))),
    );
}

/// [`draw_both_with`] of [`direction`], the heat map's pass: the unit
/// direction each fragment looks up, in both modes, the fragment shader
/// four fragments at a time in a vector's lanes
/// ([`crate::lanes::Direction`]; the same pixels, bit for bit).
pub fn draw_both_directions(framebuffers: [&mut Framebuffer<Option<Vec3>>; 2], sky: &Skybox) {
    let (corners, triangles) = cube();
    let shader = crate::lanes::Direction;
    pipeline::both::draw_both_lanes(
        framebuffers,
        &corners,
        &triangles,
        vertex_shader(sky),
        &shader,
    );
}

/// The cube's vertex shader: `gl_Position = P V p`, and the corner
/// itself as the varying, the direction to look the map up in.
fn vertex_shader(sky: &Skybox) -> impl Fn(&DVec3) -> ClipVertex<3> + use<> {
    let pv = clip_from_world(sky);
    move |&p| ClipVertex {
        clip: pv * p.extend(1.0),
        varyings: p.to_array(),
    }
}

/// The cube map a request names (`--cubemap DIR`, or `DIR` naming a
/// horizontal-cross PNG), or the procedural one.
pub fn map_for(path: Option<&std::path::Path>) -> Result<CubeMap, crate::CubeMapError> {
    map_for_exposed(path, 0.0)
}

/// [`map_for`], an HDR cross or faces exposed by `2^ev` before the tone
/// map ([`canvas::tone_map`]); `ev` other than 0 needs an HDR file.
pub fn map_for_exposed(
    path: Option<&std::path::Path>,
    ev: f32,
) -> Result<CubeMap, crate::CubeMapError> {
    match path {
        None if ev != 0.0 => Err(crate::CubeMapError(format!(
            "--exposure {ev}: the procedural cube map has no high dynamic range"
        ))),
        None => Ok(CubeMap::procedural(PROCEDURAL_SIZE)),
        Some(p) if p.is_file() => CubeMap::from_cross(&crate::read_image_exposed(p, ev)?),
        Some(p) => CubeMap::read_folder_exposed(p, ev),
    }
}

/// The cube map read through `filter`: bilinear (seamless) where asked
/// for, else nearest (`SCENES.md`; a cube map has no mipmap here).
pub fn sampler(filter: Filter) -> fn(&CubeMap, DVec3) -> Option<[u8; 3]> {
    match filter {
        Filter::Bilinear => CubeMap::sample_bilinear,
        Filter::Nearest | Filter::Mipmapped => CubeMap::sample_nearest,
    }
}

/// The direction a fragment would look up and its face, kept as they
/// are for a lookup later (deferred, [`CubeMap::nearest_on`]), where the
/// lookup reads a texel: every lookup reads one unless [`crate::face`]
/// has no face for the direction.
#[inline]
pub fn kept(_: &CubeMap, d: DVec3) -> Option<Option<(DVec3, Face)>> {
    crate::face(d).map(|f| Some((d, f)))
}

/// [`kept`] for the skybox, whose direction is the varying `p` itself:
/// kept as the `f32` the fragment shader was handed (which it widens to
/// `f64` exactly), half the bytes a pixel.
#[inline]
pub fn kept_varying(_: &CubeMap, d: DVec3) -> Option<Option<(Vec3, Face)>> {
    crate::face(d).map(|f| Some((d.as_vec3(), f)))
}

/// The unit direction a fragment looks up, kept instead of the texel (a
/// zero direction reads nothing). Normalized in `f32`, the varying's own
/// type, which keeps the angle to 1e-5 degrees: in `f64` the square root
/// and the divide, twice a pixel, were a tenth of the heat map's time.
pub fn direction(_: &CubeMap, d: DVec3) -> Option<Option<Vec3>> {
    d.as_vec3().try_normalize().map(Some)
}

/// How far apart two unit directions are, in degrees, as their chord
/// `|a - b|` (within 1% of the angle below 20 degrees).
pub fn degrees_apart(a: Vec3, b: Vec3) -> f32 {
    (a - b).length().to_degrees()
}
