//! What `cargo run -p cubemap` draws: [`COMPARISON`], the panels of
//! this crate's drawing (its functions, re-exported here) labelled and
//! inspected as the comparison binaries show them.

pub use crate::drawing::{
    PROCEDURAL_SIZE, clip_from_world, cube, degrees_apart, direction, draw_both_directions,
    draw_both_with, draw_with, kept, kept_varying, map_for, map_for_exposed, render, render_with,
    sampler,
};

use crate::{CubeMap, Face};
use canvas::{Picture, Raster};
use glam::Vec3;
use pipeline::Framebuffer;
use pipeline::live::{Live, Pass, banded, banded_heat_map};
use scenes::{
    Comparison, DrawError, Filter, Interpolation, Memory, Offer, SceneName, SceneRequest, Skybox,
    View, Viewport,
};
use std::ops::Range;

/// What `cargo run -p cubemap` draws: the `skybox` scene, through
/// [`render`].
pub struct SkyboxComparison;

/// The crate's comparison.
pub const COMPARISON: SkyboxComparison = SkyboxComparison;

impl SkyboxComparison {
    /// The view's camera and its cube map, read now.
    fn skybox(view: &View) -> Result<(&Skybox, CubeMap), DrawError> {
        let SceneRequest::Skybox(sky, path) = &view.scene else {
            return Err(DrawError::Unsupported(view.scene.name()));
        };
        let map = map_for_exposed(path.as_deref(), view.exposure)
            .map_err(|e| DrawError::Refused(e.to_string()))?;
        Ok((sky, map))
    }
}

impl Comparison for SkyboxComparison {
    fn offer(&self) -> Offer {
        Offer {
            binary: "cubemap",
            about: "The skybox: the eye inside a cube map, the direction varying noperspective (wrong) or smooth (correct)",
            scenes: &[SceneName::Skybox],
            memory: Memory {
                panel: 14,
                figure: 27,
            },
            inspects: true,
        }
    }

    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        let (sky, map) = Self::skybox(view)?;
        LiveSkybox { sky, map: &map }.panel(interpolation)
    }

    fn inspect(
        &self,
        view: &View,
        at: (u32, u32),
    ) -> Option<Result<scenes::inspection::Inspection, DrawError>> {
        Some(Self::skybox(view).map(|(sky, map)| crate::inspect::inspection(sky, &map, at)))
    }

    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        let (sky, map) = Self::skybox(view)?;
        let title = format!(
            "skybox: yaw {} deg, pitch {} deg, fov {} deg",
            sky.yaw_deg, sky.pitch_deg, sky.fov_deg
        );
        let labels = [
            "direction noperspective (wrong)",
            "direction smooth (correct)",
        ];
        pipeline::live::figure(&LiveSkybox { sky, map: &map }, &title, labels)
    }
}

impl LiveSkybox<'_> {
    /// [`Live::frame`] with the deferred lookups `shade` (of each band's
    /// kept directions and faces).
    fn deferred(
        &self,
        passes: &[Pass],
        shade: impl Fn(&Raster<Option<(Vec3, Face)>>, Range<u32>) -> Vec<[u8; 3]> + Sync,
    ) -> Result<Raster<[u8; 3]>, DrawError> {
        let draw = |fb: &mut Framebuffer<_>, i| {
            draw_with(fb, self.sky, self.map, i, kept_varying, None);
            Ok::<_, DrawError>(())
        };
        banded(self.viewport(), None, passes, draw, shade)
    }
}

/// `skybox` live: [`draw_with`] into one frame buffer, pass after pass.
pub struct LiveSkybox<'a> {
    /// The camera.
    pub sky: &'a Skybox,
    /// The environment.
    pub map: &'a CubeMap,
}

impl Live for LiveSkybox<'_> {
    /// The fragment shader reads the cube map, nearest ([`render`]).
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError> {
        Ok(Picture::from(&render(self.sky, self.map, interpolation)))
    }

    fn viewport(&self) -> Viewport {
        Viewport {
            width: self.sky.width,
            height: self.sky.height,
        }
    }

    /// Deferred, as GPUs' deferred renderers do: the passes leave each
    /// pixel's direction and its face (where the lookup would not discard
    /// it), then the lookups run once a pixel, rows on both cores, four
    /// neighbouring pixels side by side where they are on one face
    /// (in a vector's lanes, [`crate::lanes::look_up_rows`]): the
    /// same bytes as looking up in the fragment shader, which is a pure
    /// function of the direction.
    fn frame(&self, passes: &[Pass], filter: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let bilinear = filter == Filter::Bilinear;
        self.deferred(passes, |kept: &Raster<_>, rows| {
            crate::lanes::look_up_rows(self.map, kept, rows, bilinear)
        })
    }

    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError> {
        let lookups = |fbs: [&mut Framebuffer<_>; 2]| {
            draw_both_directions(fbs, self.sky);
            Ok::<_, DrawError>(())
        };
        banded_heat_map(self.viewport(), lookups, degrees_apart)
    }

    fn inspect(
        &self,
        at: (u32, u32),
        _: Filter,
    ) -> Result<scenes::inspection::Inspection, DrawError> {
        Ok(crate::inspect::inspection(self.sky, self.map, at))
    }
}
