//! The `bumps` scene: the tilted quad with a tangent-space normal map,
//! through the pipeline, its fragment shader decoding `n = 2 rgb - 1`.

use crate::{TangentFrame, bevelled_tiles, decode, flip_green, read_normal_map, sample_nearest};
use canvas::{Picture, Raster, UvBuffer, checker, shade_uv};
use clipping::ClipVertex;
use glam::{DVec3, Mat4, Vec2, Vec3};
use pipeline::live::{Live, Pass, banded, banded_heat_map, pixelwise};
use pipeline::{Framebuffer, Seen, draw_observed};
use scenes::{
    Comparison, Convention, DrawError, Filter, Interpolation, Memory, NeedsClipping, Offer, Quad,
    SceneName, SceneRequest, Shade, View, Viewport,
};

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
    mode: Interpolation,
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
    mode: Interpolation,
) -> Result<(), NeedsClipping> {
    draw_normals_observed(fb, quad, map, convention, decoding, mode, |_| {})
}

/// [`draw_normals`], handing `observe` what the pipeline holds at each
/// fragment it writes ([`pipeline::draw_observed`]; the pixel inspector's
/// source).
pub fn draw_normals_observed(
    fb: &mut Framebuffer<Option<(DVec3, Vec2)>>,
    quad: &Quad,
    map: &Raster<[u8; 3]>,
    convention: Convention,
    decoding: Decoding,
    mode: Interpolation,
    observe: impl FnMut(&Seen<2>),
) -> Result<(), NeedsClipping> {
    let frame = quad_frame(quad);
    let shader = |uv: Vec2| Some((normal_at(map, &frame, uv, convention, decoding), uv));
    draw_bumps(fb, quad, mode, shader, observe)
}

/// The bumps' pipeline: the quad's vertex shader (`gl_Position = P M p`,
/// the texture coordinates as the varying), and `shader` of the
/// interpolated `(u, v)` making each pixel.
fn draw_bumps<P: Copy>(
    fb: &mut Framebuffer<Option<P>>,
    quad: &Quad,
    mode: Interpolation,
    shader: impl Fn(Vec2) -> Option<P>,
    observe: impl FnMut(&Seen<2>),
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
    draw_observed(
        fb,
        mode,
        &vertices,
        &scene.triangles,
        |&(p, uv)| ClipVertex {
            clip: pm * p.as_dvec3().extend(1.0),
            varyings: uv.as_dvec2().to_array(),
        },
        |varying_uv| Some(shader(Vec2::from_array(varying_uv))),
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

/// What `cargo run -p normals` draws: the `bumps` scene, through
/// [`render`], shaded as the view says.
pub struct BumpsComparison;

/// The crate's comparison.
pub const COMPARISON: BumpsComparison = BumpsComparison;

/// A `bumps` view read: the quad, its normal map (read now), its convention.
struct Bumps<'a> {
    quad: &'a Quad,
    map: Raster<[u8; 3]>,
    convention: Convention,
    shade: Shade,
}

impl<'a> Bumps<'a> {
    fn of(view: &'a View) -> Result<Self, DrawError> {
        let SceneRequest::Bumps(quad, path, convention) = &view.scene else {
            return Err(DrawError::Unsupported(view.scene.name()));
        };
        let map = map_for(quad, path.as_deref()).map_err(|e| DrawError::Refused(e.to_string()))?;
        Ok(Bumps {
            quad,
            map,
            convention: *convention,
            shade: view.shade,
        })
    }

    fn normals(
        &self,
        interpolation: Interpolation,
        decoding: Decoding,
    ) -> Result<Raster<Option<(DVec3, Vec2)>>, DrawError> {
        Ok(render(
            self.quad,
            &self.map,
            self.convention,
            decoding,
            interpolation,
        )?)
    }

    /// Each pixel coloured as the view's shading says.
    fn colour(&self, normals: &Raster<Option<(DVec3, Vec2)>>) -> Raster<[u8; 3]> {
        colour(normals, self.shade, self.quad.checks)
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

impl Comparison for BumpsComparison {
    fn offer(&self) -> Offer {
        Offer {
            binary: "normals",
            about: "The tilted quad with a normal map: n = 2 rgb - 1, in the quad's tangent frame, lit",
            scenes: &[SceneName::Bumps],
            memory: Memory {
                panel: 54,
                figure: 64,
            },
            inspects: true,
        }
    }

    /// `--shade normal` as `SCENES.md` defines it, `lit`, `checker` or the
    /// 16-bit `uv` image.
    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        let bumps = Bumps::of(view)?;
        let normals = bumps.normals(interpolation, Decoding::Right)?;
        Ok(match bumps.shade {
            Shade::Uv => Picture::from(&shade_uv(&uvs(&normals))),
            _ => Picture::from(&bumps.colour(&normals)),
        })
    }

    fn inspect(
        &self,
        view: &View,
        at: (u32, u32),
    ) -> Option<Result<scenes::inspection::Inspection, DrawError>> {
        Some(Bumps::of(view).and_then(|b| {
            crate::inspect::inspection(b.quad, &b.map, b.convention, b.shade, at)
                .map_err(DrawError::from)
        }))
    }

    /// The two interpolation modes, and beside them the two mistakes.
    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        let bumps = Bumps::of(view)?;
        let panel = |i, d| bumps.normals(i, d).map(|n| bumps.colour(&n));
        let panels = [
            (
                "uv noperspective (wrong)",
                panel(Interpolation::NoPerspective, Decoding::Right)?,
            ),
            (
                "uv smooth (correct)",
                panel(Interpolation::Smooth, Decoding::Right)?,
            ),
            (
                "decoded without 2 rgb - 1",
                panel(Interpolation::Smooth, Decoding::Without2cMinus1)?,
            ),
            (
                "green read the wrong way (DirectX map read as OpenGL)",
                panel(Interpolation::Smooth, Decoding::GreenFlipped)?,
            ),
        ];
        let labelled: Vec<(&str, &Raster<[u8; 3]>)> = panels.iter().map(|(l, r)| (*l, r)).collect();
        let title = format!(
            "bumps: a normal map on the quad, tilt {} deg, fov {} deg",
            bumps.quad.tilt_deg, bumps.quad.fov_deg
        );
        Ok(Picture::Rgb8(canvas::figure(&title, &labelled)))
    }
}

fn uvs(panel: &Raster<Option<(DVec3, Vec2)>>) -> UvBuffer {
    panel.map(|p| p.map(|(_, uv)| uv))
}

/// `bumps` live: [`draw_normals`] into one frame buffer, pass after pass,
/// then [`colour`].
pub struct LiveBumps<'a> {
    /// The quad's geometry, camera and checks.
    pub quad: &'a Quad,
    /// The tangent-space normal map.
    pub map: &'a Raster<[u8; 3]>,
    /// How the map stores `y`.
    pub convention: Convention,
    /// Lit, the normal image, the checkerboard or the uv image.
    pub shade: Shade,
}

impl Live for LiveBumps<'_> {
    fn viewport(&self) -> Viewport {
        self.quad.scene().viewport
    }

    /// The normal map is read nearest whatever `filter` says (it is a map
    /// of directions: blending them would need renormalising).
    ///
    /// Deferred: the passes leave each pixel's `(u, v)`, then the fragment
    /// shader (the normal map's texel, `n = 2c - 1` out of tangent space,
    /// the shading) runs once a pixel, rows on both cores: the same bytes
    /// as shading in the pipeline, since the shader is a pure function of
    /// `(u, v)` and never discards.
    fn frame(&self, passes: &[Pass], _: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let draw = |fb: &mut Framebuffer<_>, i| draw_bumps(fb, self.quad, i, Some, |_| {});
        let frame = quad_frame(self.quad);
        let (map, convention, shade, checks) =
            (self.map, self.convention, self.shade, self.quad.checks);
        let colour = pixelwise(|uv: Option<Vec2>| {
            let normal = |uv| (normal_at(map, &frame, uv, convention, Decoding::Right), uv);
            pixel_colour(uv.map(normal), shade, checks)
        });
        Ok(banded(self.viewport(), None, passes, draw, colour)?)
    }

    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError> {
        // What `draw_bumps` draws with the shader `Some`: the texture
        // coordinates, as `pipeline::demo` draws them.
        let scene = self.quad.scene();
        scene.ensure_unclipped()?;
        let draw = |fbs: [&mut Framebuffer<_>; 2]| {
            pipeline::demo::draw_uv_both(fbs, &scene);
            Ok::<_, NeedsClipping>(())
        };
        let checks = self.quad.checks as f32;
        let apart = |p: Vec2, q: Vec2| (p - q).length() * checks;
        Ok(banded_heat_map(self.viewport(), draw, apart)?)
    }

    fn uv(&self, interpolation: Interpolation) -> Option<Result<UvBuffer, DrawError>> {
        Some(self.uvs(interpolation))
    }

    fn inspect(
        &self,
        at: (u32, u32),
        _: Filter,
    ) -> Result<scenes::inspection::Inspection, DrawError> {
        crate::inspect::inspection(self.quad, self.map, self.convention, self.shade, at)
            .map_err(DrawError::from)
    }
}

impl LiveBumps<'_> {
    /// The texture coordinates alone: the pipeline without the normal map.
    fn uvs(&self, interpolation: Interpolation) -> Result<UvBuffer, DrawError> {
        let mut fb = Framebuffer::new(self.viewport(), None);
        draw_bumps(&mut fb, self.quad, interpolation, Some, |_| {})?;
        Ok(fb.color)
    }
}
