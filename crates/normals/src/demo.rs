//! What `cargo run -p normals` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    Decoding, LIGHT, NormalMap, TILE_TEXELS, colour, draw_normals, eye_normals, lit_colour,
    map_for, normal_at, normal_colour, pixel_colour, quad_frame, render, texel_colour,
    texel_colours_four,
};

use crate::drawing::draw_bumps;
use canvas::{Picture, Raster, UvBuffer, shade_uv};
use glam::{DVec3, Vec2};
use pipeline::Framebuffer;
use pipeline::live::{Live, Pass, banded, banded_heat_map, pixelwise, pixelwise_fours};
use scenes::{
    Comparison, Convention, DrawError, Filter, Interpolation, Memory, NeedsClipping, Offer, Quad,
    SceneName, SceneRequest, Shade, View, Viewport,
};

/// What `cargo run -p normals` draws: the `bumps` scene, through
/// [`render`], shaded as the view says.
pub struct BumpsComparison;

/// The crate's comparison.
pub const COMPARISON: BumpsComparison = BumpsComparison;

/// A `bumps` view read: the quad, its normal map (read now), its convention.
struct Bumps<'a> {
    quad: &'a Quad,
    map: NormalMap,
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
            map: NormalMap::new(map),
            convention: *convention,
            shade: view.shade,
        })
    }

    /// The view prepared: its normal map read, ready to draw.
    fn live(&self) -> LiveBumps<'_> {
        LiveBumps {
            quad: self.quad,
            map: &self.map,
            convention: self.convention,
            shade: self.shade,
        }
    }

    fn normals(
        &self,
        interpolation: Interpolation,
        decoding: Decoding,
    ) -> Result<Raster<Option<(DVec3, Vec2)>>, DrawError> {
        Ok(render(
            self.quad,
            self.map.texels(),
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
        bumps.live().panel(interpolation)
    }

    fn inspect(
        &self,
        view: &View,
        at: (u32, u32),
    ) -> Option<Result<scenes::inspection::Inspection, DrawError>> {
        Some(Bumps::of(view).and_then(|b| {
            crate::inspect::inspection(b.quad, b.map.texels(), b.convention, b.shade, at)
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

/// `bumps` live: [`draw_normals`] into one frame buffer, pass after pass,
/// then [`colour`].
pub struct LiveBumps<'a> {
    /// The quad's geometry, camera and checks.
    pub quad: &'a Quad,
    /// The tangent-space normal map, with its texels' colours kept from
    /// frame to frame ([`NormalMap::texel_colours`]).
    pub map: &'a NormalMap,
    /// How the map stores `y`.
    pub convention: Convention,
    /// Lit, the normal image, the checkerboard or the uv image.
    pub shade: Shade,
}

impl Live for LiveBumps<'_> {
    fn viewport(&self) -> Viewport {
        self.quad.scene().viewport
    }

    /// `--shade normal` as `SCENES.md` defines it, `lit`, `checker` or the
    /// 16-bit `uv` image: the fragment shader decodes the normal map
    /// ([`render`]), then the pixel is shaded ([`colour`]).
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError> {
        if self.shade == Shade::Uv {
            return Ok(Picture::from(&shade_uv(&self.uvs(interpolation)?)));
        }
        let (quad, map, convention) = (self.quad, self.map.texels(), self.convention);
        let normals = render(quad, map, convention, Decoding::Right, interpolation)?;
        Ok(Picture::from(&colour(&normals, self.shade, quad.checks)))
    }

    /// The normal map is read nearest whatever `filter` says (it is a map
    /// of directions: blending them would need renormalising).
    ///
    /// Deferred: the passes leave each pixel's `(u, v)`, then the fragment
    /// shader (the normal map's texel, `n = 2c - 1` out of tangent space,
    /// the shading) runs once a pixel, rows on both cores: the same bytes
    /// as shading in the pipeline, since the shader is a pure function of
    /// `(u, v)` and never discards. Lit and normal, the shader's colour is
    /// a function of the texel it reads and of the check it is on, so each
    /// texel's two colours are worked out once
    /// ([`NormalMap::texel_colours`]: a texel a few pixels wide, decoded
    /// and lit once instead of at each of them), and kept for the frames
    /// that follow while the tilt, the convention and the shading stay.
    fn frame(&self, passes: &[Pass], _: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let draw = |fb: &mut Framebuffer<_>, i| draw_bumps(fb, self.quad, i, Some, None);
        let (shade, checks) = (self.shade, self.quad.checks);
        let frame = match shade {
            Shade::Lit | Shade::Normal => {
                let (tangent, convention) = (quad_frame(self.quad), self.convention);
                let colours = self.map.texel_colours(&tangent, convention, shade);
                let colour = pixelwise_fours(
                    |uv: Option<Vec2>| {
                        uv.map_or(canvas::BACKGROUND, |uv| texel_colour(&colours, uv, checks))
                    },
                    |four| match four {
                        [Some(a), Some(b), Some(c), Some(d)] => {
                            Some(texel_colours_four(&colours, [a, b, c, d], checks))
                        }
                        _ => None,
                    },
                );
                banded(self.viewport(), None, passes, draw, colour)?
            }
            // The checkerboard, the uv image: shadings of `(u, v)` alone,
            // which read no normal (`pixel_colour` is handed a placeholder).
            Shade::Checker | Shade::Uv => {
                let colour = pixelwise(|uv: Option<Vec2>| {
                    pixel_colour(uv.map(|uv| (DVec3::Z, uv)), shade, checks)
                });
                banded(self.viewport(), None, passes, draw, colour)?
            }
        };
        Ok(frame)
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
        crate::inspect::inspection(
            self.quad,
            self.map.texels(),
            self.convention,
            self.shade,
            at,
        )
        .map_err(DrawError::from)
    }
}

impl LiveBumps<'_> {
    /// The texture coordinates alone: the pipeline without the normal map.
    fn uvs(&self, interpolation: Interpolation) -> Result<UvBuffer, DrawError> {
        let mut fb = Framebuffer::new(self.viewport(), None);
        draw_bumps(&mut fb, self.quad, interpolation, Some, None)?;
        Ok(fb.color)
    }
}
