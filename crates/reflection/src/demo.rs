//! What `cargo run -p reflection` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    LiveMirror, draw_both_looked, draw_both_with, draw_bounced, draw_with, environment_direction,
    quad_normal, render, render_viewed, render_with, shade, shade_with, sphere, world_from_eye,
};

use canvas::{BACKGROUND, Picture, Raster};
use pipeline::Framebuffer;
use pipeline::live::{Live, Pass, banded, banded_heat_map, pixelwise};
use scenes::{
    Comparison, DrawError, Filter, Interpolation, Material, Memory, Offer, SceneName, SceneRequest,
    View, Viewport,
};

/// What `cargo run -p reflection` draws: the `mirror` scene, through
/// [`render`].
pub struct MirrorComparison;

/// The crate's comparison.
pub const COMPARISON: MirrorComparison = MirrorComparison;

impl MirrorComparison {
    /// `draw` of the view prepared: its quad, material and `eta`, and its
    /// cube map, read now.
    fn prepared<R>(
        view: &View,
        draw: impl FnOnce(&LiveMirror) -> Result<R, DrawError>,
    ) -> Result<R, DrawError> {
        let SceneRequest::Mirror(quad, material, eta, path) = &view.scene else {
            return Err(DrawError::Unsupported(view.scene.name()));
        };
        let env = cubemap::demo::map_for_exposed(path.as_deref(), view.exposure)
            .map_err(|e| DrawError::Refused(e.to_string()))?;
        draw(&LiveMirror {
            quad,
            env: &env,
            material: *material,
            eta: *eta as f64,
        })
    }
}

/// Its one line of `--help`.
const ABOUT: &str = "The quad as a mirror or glass in a cube map: B(w) = 2 (w . n) n - w, or refract(-w, n, eta). `reflection probe PHOTO --out DIR` turns a photograph of a mirror ball into a cube map (`reflection probe --help`)";

impl Comparison for MirrorComparison {
    fn offer(&self) -> Offer {
        let memory = Memory::new(14, 27);
        Offer::new("reflection", ABOUT, &[SceneName::Mirror], memory).inspected()
    }

    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        Self::prepared(view, |mirror| mirror.panel(interpolation))
    }

    fn inspect(
        &self,
        view: &View,
        at: (u32, u32),
    ) -> Option<Result<scenes::inspection::Inspection, DrawError>> {
        Some(Self::prepared(view, |mirror| {
            crate::inspect::inspection(mirror, at).map_err(DrawError::from)
        }))
    }

    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        let SceneRequest::Mirror(quad, material, eta, _) = &view.scene else {
            return Err(DrawError::Unsupported(view.scene.name()));
        };
        let what = match material {
            Material::Mirror => "a mirror".to_string(),
            Material::Glass => format!("glass, eta {eta}"),
        };
        let title = format!(
            "the quad as {what}: tilt {} deg, fov {} deg",
            quad.tilt_deg, quad.fov_deg
        );
        let labels = [
            "position noperspective (wrong)",
            "position smooth (correct)",
        ];
        Self::prepared(view, |mirror| {
            pipeline::live::figure(mirror, &title, labels)
        })
    }
}

/// `mirror` live: [`draw_with`] into one frame buffer, pass after pass.
impl Live for LiveMirror<'_> {
    /// The fragment shader bounces (or refracts) and reads the cube map,
    /// nearest ([`render`]).
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError> {
        Ok(Picture::from(&render(self, interpolation)?))
    }

    fn viewport(&self) -> Viewport {
        self.quad.scene().viewport
    }

    /// The whole fragment shader in the pass, four fragments at a time
    /// in a vector's lanes ([`draw_bounced`]), rows on every core: the
    /// same bytes as [`render_with`] with either filter's lookup. (It
    /// once left each pixel's direction and face for lookups after the
    /// pass; 40 bytes a pixel cleared, written and read again cost more
    /// than the lookups, as the quad has no fragment drawn twice.)
    fn frame(&self, passes: &[Pass], filter: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let bilinear = filter == Filter::Bilinear;
        let draw = |fb: &mut Framebuffer<_>, i| draw_bounced(fb, self, i, bilinear);
        Ok(banded(
            self.viewport(),
            BACKGROUND,
            passes,
            draw,
            pixelwise(|p| p),
        )?)
    }

    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError> {
        let lookups = |fbs: [&mut Framebuffer<_>; 2]| draw_both_looked(fbs, self);
        Ok(banded_heat_map(
            self.viewport(),
            lookups,
            cubemap::demo::degrees_apart,
        )?)
    }

    fn inspect(
        &self,
        at: (u32, u32),
        _: Filter,
    ) -> Result<scenes::inspection::Inspection, DrawError> {
        crate::inspect::inspection(self, at).map_err(DrawError::from)
    }
}
