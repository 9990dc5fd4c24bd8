//! `x`: where the picture OpenGL draws from the lecture's GLSL (the
//! `opengl` crate: headless, read back; `o` draws through it,
//! [`crate::frame::prepared`]) differs from the CPU pipeline's, so that
//! what the workspace draws can be seen to be what a GPU draws.

use canvas::{Picture, Raster};

/// Where OpenGL's picture `gl` and the CPU's `cpu` differ: white where
/// equal, black where one covers a pixel the other does not, red growing
/// with the difference elsewhere; and the overlay's line with the count.
pub fn apart(
    gl: &Raster<[u8; 3]>,
    cpu: &Raster<[u8; 3]>,
) -> Result<(Raster<[u8; 3]>, String), String> {
    let (a, map) = opengl::against::apart(
        &Picture::from(gl),
        &Picture::from(cpu),
        canvas::BACKGROUND.map(u16::from),
    )
    .ok_or("the two pictures have different sizes")?;
    let line = format!(
        "x: white where OpenGL = CPU; {} of {} px differ, max {}/255, {} coverage",
        a.differ, a.pixels, a.most, a.coverage
    );
    Ok((map, line))
}
