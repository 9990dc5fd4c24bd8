//! `o` and `x`: the view drawn by OpenGL from the lecture's GLSL (the
//! `opengl` crate: headless, read back), and where that picture differs
//! from the CPU pipeline's, so that what the workspace draws can be seen
//! to be what a GPU draws.

use crate::state::{Panel, State};
use canvas::{Mipmap, Raster};
use scenes::{Filter, Interpolation};

/// `state`'s view prepared for GL: for `quad` and `floor` with a filter
/// on, `mipmap` (their 2D texture's, as the viewer holds it) read through
/// it; a cube map through its filter.
pub fn prepared(state: &State, mipmap: &Mipmap) -> Result<opengl::draw::Prepared, String> {
    let view = state.view();
    let filtered = view.has_texture()
        && state.filter() != Filter::Nearest
        && state.shade() == Some(scenes::Shade::Checker);
    let prepared = if filtered {
        opengl::draw::prepare_filtered(view, mipmap, state.filter())
    } else {
        opengl::draw::prepare(view).map(|p| p.with_cube_filter(state.filter()))
    };
    prepared.map_err(|e| e.to_string())
}

/// One raw panel by GL, as the `opengl` binary writes it (16-bit for
/// the uv shading).
pub fn picture(
    state: &State,
    mipmap: &Mipmap,
    mode: Interpolation,
) -> Result<canvas::Picture, String> {
    opengl::draw::panel(prepared(state, mipmap)?, mode).map_err(|e| e.to_string())
}

/// One panel by GL, in 8 bits for the window.
fn panel(state: &State, mipmap: &Mipmap, mode: Interpolation) -> Result<Raster<[u8; 3]>, String> {
    picture(state, mipmap, mode).map(|p| opengl::eight_bit(&p))
}

/// The picture for `state` drawn by OpenGL: a panel, or the split's two
/// halves (the left of the affine panel, the right of the correct one).
/// The heat map is the CPU's alone.
pub fn render(state: &State, mipmap: &Mipmap) -> Result<Raster<[u8; 3]>, String> {
    match state.panel {
        Panel::Affine => panel(state, mipmap, Interpolation::NoPerspective),
        Panel::Correct => panel(state, mipmap, Interpolation::Smooth),
        Panel::Split => {
            let mut left = panel(state, mipmap, Interpolation::NoPerspective)?;
            let right = panel(state, mipmap, Interpolation::Smooth)?;
            let half = left.width() / 2;
            for j in 0..left.height() {
                for i in half..left.width() {
                    left.set(i, j, right.get(i, j));
                }
            }
            Ok(left)
        }
        Panel::Difference => Err(
            "OpenGL draws the panels (a, c, b); the heat map d is the CPU pipeline's: press o to go back".to_string(),
        ),
    }
}

/// Where OpenGL's picture and the CPU's (`cpu`) differ: white where equal,
/// black where one covers a pixel the other does not, red growing with
/// the difference elsewhere; and the overlay's line with the count.
pub fn apart(
    state: &State,
    mipmap: &Mipmap,
    cpu: &Raster<[u8; 3]>,
) -> Result<(Raster<[u8; 3]>, String), String> {
    let gl = render(state, mipmap)?;
    let (a, map) = opengl::against::apart(
        &canvas::Picture::from(&gl),
        &canvas::Picture::from(cpu),
        canvas::BACKGROUND.map(u16::from),
    )
    .ok_or("the two pictures have different sizes")?;
    let line = format!(
        "x: white where OpenGL = CPU; {} of {} px differ, max {}/255, {} coverage",
        a.differ, a.pixels, a.most, a.coverage
    );
    Ok((map, line))
}
