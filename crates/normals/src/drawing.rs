//! The `bumps` scene: the tilted quad with a tangent-space normal map,
//! through the pipeline, its fragment shader decoding `n = 2 rgb - 1`.

use crate::{TangentFrame, bevelled_tiles, decode, flip_green, read_normal_map, sample_nearest};
use canvas::{Raster, checker};
use clipping::ClipVertex;
use glam::{DVec3, Mat4, Vec2, Vec3};
use pipeline::{FragmentInput, Framebuffer, Seen};
use scenes::inspection::Observer;
use scenes::{Convention, Interpolation, NeedsClipping, Quad, Shade};
use std::sync::{Arc, Mutex};

/// Texels a checker square in the procedural map.
pub const TILE_TEXELS: u32 = 32;
/// The direction to the light, in eye space: up, left, a little towards
/// the eye. Its component along the quad's `B` (0.49 at tilt 40) is what
/// makes a flipped green channel visible.
pub const LIGHT: DVec3 = DVec3::new(-0.45, 0.85, 0.25);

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
    normal_of(sample_nearest(map, uv), frame, convention, decoding)
}

/// Every texel of `map` as [`normal_at`] reads it, rows on every core: the eye-space normal
/// each texel gives, for a shader that then needs only the nearest texel
/// (the same normals, bit for bit, since [`normal_at`] is this of the
/// texel it samples).
pub fn eye_normals(
    map: &Raster<[u8; 3]>,
    frame: &TangentFrame,
    convention: Convention,
    decoding: Decoding,
) -> Raster<DVec3> {
    map.par_map(|_, _, texel| normal_of(texel, frame, convention, decoding))
}

/// A normal map, with what a program drawing frame after frame keeps of
/// it: each texel's tangent-space normal for the convention it was read
/// in (decoded once, whatever the tilt), and each texel's pixel colours
/// for the tangent frame, the convention and the shading they were
/// worked out for (once while those stay, not at every pixel of every
/// frame).
pub struct NormalMap {
    texels: Raster<[u8; 3]>,
    kept: Mutex<Kept>,
}

/// What [`NormalMap`] keeps, and what for.
#[derive(Default)]
struct Kept {
    tangent: Option<(Convention, Arc<Raster<DVec3>>)>,
    colours: Option<KeptColours>,
}

/// [`NormalMap::texel_colours`] and the frame, convention and shading
/// they were worked out for.
struct KeptColours {
    frame: TangentFrame,
    convention: Convention,
    shade: Shade,
    colours: Arc<Raster<[[u8; 3]; 2]>>,
}

impl NormalMap {
    /// `texels`, with nothing worked out yet.
    pub fn new(texels: Raster<[u8; 3]>) -> Self {
        NormalMap {
            texels,
            kept: Mutex::new(Kept::default()),
        }
    }

    /// The tangent-space normal map's texels.
    pub fn texels(&self) -> &Raster<[u8; 3]> {
        &self.texels
    }

    /// Each texel's pixel colours, on a light check and on a dark one,
    /// for `shade` [`Shade::Lit`] or [`Shade::Normal`]:
    /// [`pixel_colour`] of the texel's eye normal ([`eye_normals`],
    /// decoded [`Decoding::Right`]), so that a pixel's colour is the
    /// entry of the texel it samples and of its check. The kept ones
    /// where `frame`, `convention` and `shade` are those they were worked
    /// out for.
    pub fn texel_colours(
        &self,
        frame: &TangentFrame,
        convention: Convention,
        shade: Shade,
    ) -> Arc<Raster<[[u8; 3]; 2]>> {
        let mut kept = self
            .kept
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some(k) = &kept.colours
            && (k.frame, k.convention, k.shade) == (*frame, convention, shade)
        {
            return k.colours.clone();
        }
        let tangent = match &kept.tangent {
            Some((c, tangent)) if *c == convention => tangent.clone(),
            _ => {
                let decoded = self
                    .texels
                    .par_map(|_, _, texel| tangent_normal(texel, convention, Decoding::Right));
                let decoded = Arc::new(decoded);
                kept.tangent = Some((convention, decoded.clone()));
                decoded
            }
        };
        let colours = Arc::new(tangent.par_map(|_, _, n_t| {
            let n = frame.to_frame(n_t).unwrap_or(frame.n);
            match shade {
                Shade::Lit => [lit(n, LIGHT_ALBEDO), lit(n, DARK_ALBEDO)],
                _ => [normal_colour(n); 2],
            }
        }));
        kept.colours = Some(KeptColours {
            frame: *frame,
            convention,
            shade,
            colours: colours.clone(),
        });
        colours
    }
}

/// [`texel_colour`] at four points, `uv[n]` giving lane `n`: the texels
/// and the checks found four at a time ([`canvas::nearest_four`],
/// [`canvas::checker_four`]), the same colours; each alone where either
/// declines.
#[inline]
pub fn texel_colours_four(
    colours: &Raster<[[u8; 3]; 2]>,
    uv: [Vec2; 4],
    checks: u32,
) -> [[u8; 3]; 4] {
    match (
        canvas::nearest_four(colours, uv),
        canvas::checker_four(uv, checks),
    ) {
        (Some(texels), Some(checks)) => {
            let pick = |n: usize| match checks[n] == canvas::LIGHT {
                true => texels[n][0],
                false => texels[n][1],
            };
            [pick(0), pick(1), pick(2), pick(3)]
        }
        _ => uv.map(|uv| texel_colour(colours, uv, checks)),
    }
}

/// [`NormalMap::texel_colours`]' colour at texture coordinates `uv`: the
/// entry of the texel [`canvas::sample_nearest`] reads, on the check
/// [`checker`] finds there.
#[inline]
pub fn texel_colour(colours: &Raster<[[u8; 3]; 2]>, uv: Vec2, checks: u32) -> [u8; 3] {
    let [light, dark] = canvas::sample_nearest(colours, uv);
    if checker(uv, checks) == canvas::LIGHT {
        light
    } else {
        dark
    }
}

/// One texel decoded and out of tangent space ([`normal_at`]).
fn normal_of(
    texel: [u8; 3],
    frame: &TangentFrame,
    convention: Convention,
    decoding: Decoding,
) -> DVec3 {
    let n_t = tangent_normal(texel, convention, decoding);
    frame.to_frame(n_t).unwrap_or(frame.n)
}

/// One texel decoded as `decoding` says, in tangent space: `n_t = 2 c -
/// 1` (or a mistake's), green negated where the map's convention and the
/// reading differ.
fn tangent_normal(texel: [u8; 3], convention: Convention, decoding: Decoding) -> DVec3 {
    let n_t = match decoding {
        Decoding::Without2cMinus1 => DVec3::from_array(texel.map(|c| c as f64 / 255.0)),
        _ => decode(texel.map(u32::from), 255).unwrap_or(DVec3::Z),
    };
    let dx = convention == Convention::Dx;
    match dx != (decoding == Decoding::GreenFlipped) {
        true => flip_green(n_t),
        false => n_t,
    }
}

/// The eye-space normal at every pixel of the quad (`None` off it), the
/// texture coordinates interpolated as `mode` says; and the coordinates.
pub fn render(
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    decoding: Decoding,
    mode: Interpolation,
) -> Result<Raster<Option<(DVec3, Vec2)>>, NeedsClipping> {
    let mut fb = Framebuffer::new(quad.scene().viewport, None);
    draw_normals(&mut fb, quad, map, convention, decoding, mode, None)?;
    Ok(fb.color)
}

/// [`render`] into `fb` (its scissor rectangle, its depth test); `observe`,
/// if given, is handed what the pipeline holds at each fragment it
/// writes (the pixel inspector's source).
pub fn draw_normals(
    fb: &mut Framebuffer<Option<(DVec3, Vec2)>>,
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    decoding: Decoding,
    mode: Interpolation,
    observe: Option<Observer<'_, Seen<2>>>,
) -> Result<(), NeedsClipping> {
    let frame = quad_frame(quad);
    let shader = |uv: Vec2| Some((normal_at(map, &frame, uv, convention, decoding), uv));
    draw_bumps(fb, quad, mode, shader, observe)
}

/// The bumps' pipeline: the quad's vertex shader (`gl_Position = P M p`,
/// the texture coordinates as the varying), and `shader` of the
/// interpolated `(u, v)` making each pixel.
pub(crate) fn draw_bumps<P: Copy>(
    fb: &mut Framebuffer<Option<P>>,
    quad: &Quad,
    mode: Interpolation,
    shader: impl Fn(Vec2) -> Option<P>,
    observe: Option<Observer<'_, Seen<2>>>,
) -> Result<(), NeedsClipping> {
    let scene = quad.scene();
    scene.ensure_unclipped()?; // defined only in front of the near plane
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<(Vec3, Vec2)> = scene
        .positions
        .iter()
        .copied()
        .zip(scene.tex_coords.iter().copied())
        .collect();
    pipeline::draw(
        fb,
        mode,
        &vertices,
        &scene.triangles,
        |&(p, uv)| ClipVertex {
            clip: pm * p.as_dvec3().extend(1.0),
            varyings: uv.as_dvec2().to_array(),
        },
        |varying_uv: &FragmentInput<2>| Some(shader(Vec2::from_array(varying_uv.value))),
        observe,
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
        LIGHT_ALBEDO
    } else {
        DARK_ALBEDO
    };
    lit(n, albedo)
}

/// The diffuse colour of a light check.
const LIGHT_ALBEDO: [f64; 3] = [235.0, 225.0, 200.0];
/// The diffuse colour of a dark check.
const DARK_ALBEDO: [f64; 3] = [150.0, 70.0, 60.0];

/// `albedo (0.25 + 0.75 max(0, n · l))`, each channel rounded to a byte.
fn lit(n: DVec3, albedo: [f64; 3]) -> [u8; 3] {
    let diffuse = 0.25 + 0.75 * n.dot(LIGHT.normalize()).max(0.0);
    albedo.map(|a| canvas::round_byte_f64(a * diffuse))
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

/// `bumps`' normals and texture coordinates coloured by `shade`: lit, the
/// normal image, the checkerboard of `checks` squares, or the uv image in
/// 8 bits.
pub fn colour(
    normals: &Raster<Option<(DVec3, Vec2)>>,
    shade: Shade,
    checks: u32,
) -> Raster<[u8; 3]> {
    normals.map(|p| pixel_colour(p, shade, checks))
}

/// One pixel of [`colour`].
#[inline]
pub fn pixel_colour(p: Option<(DVec3, Vec2)>, shade: Shade, checks: u32) -> [u8; 3] {
    match p {
        None => canvas::BACKGROUND,
        Some((n, uv)) => match shade {
            Shade::Normal => normal_colour(n),
            Shade::Checker => checker(uv, checks),
            Shade::Uv => canvas::uv_rgb16(uv).map(|c| (c >> 8) as u8),
            Shade::Lit => lit_colour(n, uv, checks),
        },
    }
}
