//! A view prepared for OpenGL, drawn through the same interface as the
//! CPU pipeline's prepared scenes ([`pipeline::live::Live`]): a raw panel
//! is one whole-window draw, a frame is its passes, each drawn whole and
//! kept within its scissor rectangle (`glScissor`). The viewer's `o`
//! draws every frame through it.

use crate::draw::{Prepared, panel, prepare, prepare_filtered};
use canvas::{BACKGROUND, Mipmap, Picture, Raster};
use pipeline::live::{Live, Pass};
use scenes::inspection::Inspection;
use scenes::{DrawError, Filter, Interpolation, Shade, View, Viewport};

/// `view` for OpenGL; `mipmap` is its 2D texture's (the checkerboard's
/// or the file's), which the filters read as the CPU's do.
pub struct LiveGl<'a> {
    /// The view.
    pub view: &'a View,
    /// Its 2D texture's mipmap.
    pub mipmap: &'a Mipmap,
}

impl LiveGl<'_> {
    /// The view prepared with its texture read through `filter`: a 2D
    /// texture's mipmap for the filters of the checker shading, a cube
    /// map's faces through its own.
    pub fn prepared(&self, filter: Filter) -> Result<Prepared, DrawError> {
        let view = self.view;
        if view.has_texture() && filter != Filter::Nearest && view.shade == Shade::Checker {
            prepare_filtered(view, self.mipmap, filter)
        } else {
            prepare(view).map(|p| p.with_cube_filter(filter))
        }
    }
}

impl Live for LiveGl<'_> {
    fn viewport(&self) -> Viewport {
        let (width, height) = self.view.size();
        Viewport { width, height }
    }

    /// What the `opengl` binary writes (16-bit for the uv shading).
    fn panel(&self, interpolation: Interpolation) -> Result<Picture, DrawError> {
        panel(self.prepared(Filter::Nearest)?, interpolation)
    }

    /// Each pass drawn whole by GL, its pixels kept where its scissor
    /// rectangle lies.
    fn frame(&self, passes: &[Pass], filter: Filter) -> Result<Raster<[u8; 3]>, DrawError> {
        let prepared = self.prepared(filter)?;
        let vp = self.viewport();
        let mut frame = Raster::new(vp.width, vp.height, BACKGROUND);
        for pass in passes {
            let drawn = panel(prepared.clone(), pass.interpolation)?.eight_bit();
            let s = pass.scissor;
            for j in s.y..(s.y + s.height).min(vp.height) {
                for i in s.x..(s.x + s.width).min(vp.width) {
                    frame.set(i, j, drawn.get(i, j));
                }
            }
        }
        Ok(frame)
    }

    fn difference(&self) -> Result<Raster<[u8; 3]>, DrawError> {
        Err(DrawError::Refused(
            "OpenGL draws the panels (a, c, b); the heat map d is the CPU pipeline's: press o to go back".into(),
        ))
    }

    fn inspect(&self, _: (u32, u32), _: Filter) -> Result<Inspection, DrawError> {
        Err(DrawError::Refused(
            "the inspector reads the CPU pipeline's values".into(),
        ))
    }
}
