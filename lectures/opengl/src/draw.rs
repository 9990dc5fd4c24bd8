//! A canonical scene drawn by OpenGL: the view prepared on the caller's
//! thread ([`prepare`]), then drawn on the GL thread into a framebuffer
//! object of the panel's size and read back.

use crate::context::{Gl, Unavailable, error, with_gl};
use crate::resident::Resident;
use canvas::Picture;
use glow::HasContext;
use scenes::{DrawError, Filter, Interpolation, Shade, View};

pub use crate::prepare::{Prepared, prepare, prepare_filtered};

/// The raw panel of `prepared`, its varyings qualified by
/// `interpolation`, drawn by GL; `Err` where GL cannot be had (or refuses
/// a shader).
pub fn panel(prepared: Prepared, interpolation: Interpolation) -> Result<Picture, DrawError> {
    with_gl(move |gl| draw(gl, &prepared, interpolation))
        .map_err(|Unavailable(why)| DrawError::Refused(why))?
        .map_err(DrawError::Refused)
}

/// [`prepare_filtered`]'s panel, drawn by GL (the viewer's filters, `F`).
pub fn filtered_panel(
    view: &View,
    interpolation: Interpolation,
    mipmap: &canvas::Mipmap,
    filter: Filter,
) -> Result<Picture, DrawError> {
    panel(prepare_filtered(view, mipmap, filter)?, interpolation)
}

/// [`filtered_panel`] drawn by the CPU pipeline: its texture coordinates
/// with their steps across each pixel's quad, read as the viewer reads
/// them ([`pipeline::live::Texture::shade`]).
pub fn cpu_filtered_panel(
    view: &View,
    interpolation: Interpolation,
    mipmap: &canvas::Mipmap,
    filter: Filter,
) -> Result<Picture, DrawError> {
    let scene = scenes::comparison::uv_scene(view)?;
    let steps = pipeline::demo::render_steps(&scene, interpolation)?;
    let texture = pipeline::live::Texture {
        nearest: pipeline::live::Nearest::Checks(scene.checks),
        mipmap: Some(mipmap),
    };
    Ok(Picture::from(&texture.shade(
        &steps,
        Shade::Checker,
        filter,
    )))
}

/// The name of the renderer, or why there is none.
pub fn renderer() -> Result<String, Unavailable> {
    crate::context::available()
}

/// Draws on the GL thread: program, buffers, textures, framebuffer,
/// `glDrawElements`, `glReadPixels`; everything made is deleted again.
fn draw(gl: &Gl, prepared: &Prepared, interpolation: Interpolation) -> Result<Picture, String> {
    let gl = &gl.gl;
    // SAFETY: the GL thread's current context; every object is made here.
    unsafe {
        let resident = Resident::upload(gl, prepared, &[(interpolation, None)])?;
        resident.frame(gl);
        let picture = resident.read_back(gl);
        let failed = error(gl);
        resident.delete(gl);
        match failed {
            Some(e) => Err(format!("drawing failed: {e}")),
            None => Ok(picture),
        }
    }
}

/// How long each of `frames` frames of `prepared` takes on the GL thread
/// (after three unmeasured ones), its scene resident: the passes drawn,
/// then `glFinish`, and `glReadPixels` too when `read_back` (the frame in
/// memory, as the viewer needs it). `split`: the affine pass on the left
/// half and the correct one on the right, as the viewer's `b` draws them.
pub fn time_frames(
    prepared: Prepared,
    passes: Passes,
    frames: usize,
    read_back: bool,
) -> Result<Vec<std::time::Duration>, DrawError> {
    let run = move |gl: &Gl| -> Result<Vec<std::time::Duration>, String> {
        let gl = &gl.gl;
        let (w, h) = prepared.mesh.size;
        let half = (w / 2) as i32;
        let passes: Vec<(Interpolation, Option<[i32; 4]>)> = match passes {
            Passes::Whole(mode) => vec![(mode, None)],
            Passes::Split => vec![
                (Interpolation::NoPerspective, Some([0, 0, half, h as i32])),
                (
                    Interpolation::Smooth,
                    Some([half, 0, w as i32 - half, h as i32]),
                ),
            ],
        };
        // SAFETY: the GL thread's current context; every object made here.
        unsafe {
            let resident = Resident::upload(gl, &prepared, &passes)?;
            let mut times = Vec::with_capacity(frames);
            for k in 0..frames + 3 {
                let start = std::time::Instant::now();
                resident.frame(gl);
                if read_back {
                    std::hint::black_box(resident.read_back(gl));
                } else {
                    gl.finish();
                }
                if k >= 3 {
                    times.push(start.elapsed());
                }
            }
            let failed = error(gl);
            resident.delete(gl);
            match failed {
                Some(e) => Err(format!("drawing failed: {e}")),
                None => Ok(times),
            }
        }
    };
    with_gl(run)
        .map_err(|Unavailable(why)| DrawError::Refused(why))?
        .map_err(DrawError::Refused)
}

/// The passes of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Passes {
    /// One pass over the whole window.
    Whole(Interpolation),
    /// The split view: noperspective on the left half, smooth on the right.
    Split,
}
