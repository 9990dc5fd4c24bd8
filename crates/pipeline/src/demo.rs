//! The `quad` and `floor` scenes through the whole pipeline, with two
//! shaders as short as the slides': the vertex shader `gl_Position =
//! P M p` passing the texture coordinates on as a varying, and a fragment
//! shader that outputs them.

use crate::{Framebuffer, draw};
use canvas::{Picture, UvBuffer};
use clipping::ClipVertex;
use glam::Vec2;
use scenes::cli::{Panel, Request};
pub use scenes::comparison::{DrawError, Mode};
use scenes::comparison::{
    Labels, Surface, display_on, draw as draw_comparison, quad_title, uv_scene,
};
use scenes::{NeedsClipping, Scene};

/// The texture coordinates seen at every pixel, through the pipeline.
pub fn render(scene: &Scene, mode: Mode) -> Result<UvBuffer, NeedsClipping> {
    let mut framebuffer = Framebuffer::new(scene.viewport, None);
    draw_uv(&mut framebuffer, scene, mode);
    Ok(framebuffer.color)
}

/// [`render`] into `framebuffer` (its scissor rectangle, its depth test).
pub fn draw_uv(framebuffer: &mut Framebuffer<Option<Vec2>>, scene: &Scene, mode: Mode) {
    let pm = scene.clip_from_object().as_dmat4();
    let vertices: Vec<(glam::Vec3, Vec2)> = scene
        .positions
        .iter()
        .copied()
        .zip(scene.tex_coords.iter().copied())
        .collect();
    let vertex_shader = |&(position, uv): &(glam::Vec3, Vec2)| ClipVertex {
        clip: pm * position.as_dvec3().extend(1.0), // gl_Position = P M p
        varyings: uv.as_dvec2().to_array(),         // varying_uv = uv
    };
    let fragment_shader = |varying_uv: [f32; 2]| Some(Some(Vec2::from_array(varying_uv)));
    let interpolation = rational::demo::interpolation(mode);
    draw(
        framebuffer,
        interpolation,
        &vertices,
        &scene.triangles,
        vertex_shader,
        fragment_shader,
    );
}

/// The picture a request asks for: one raw panel, or the figure that walks
/// the stages.
pub fn comparison(request: &Request) -> Result<Picture, DrawError> {
    let labels = Labels {
        affine: "noperspective (wrong)",
        correct: "smooth (correct)",
    };
    let title = quad_title(request, "the pipeline");
    if request.panel != Panel::Both {
        return draw_comparison(request, render, labels, &title);
    }
    let scene = uv_scene(request)?;
    let surface = Surface::for_request(request, &scene)?;
    let [eye, ndc, window] = crate::stages_figure::stages(&scene);
    let affine = display_on(&render(&scene, Mode::Affine)?, request.shade, &surface);
    let correct = display_on(&render(&scene, Mode::Correct)?, request.shade, &surface);
    let panels = [
        (
            "1. eye space from above: the view volume, the triangles, and what clipping keeps",
            &eye,
        ),
        ("2. NDC, after clipping and the divide", &ndc),
        ("3. window: the pieces the rasterizer fills", &window),
        (labels.affine, &affine),
        (labels.correct, &correct),
    ];
    Ok(Picture::Rgb8(canvas::figure(&title, &panels)))
}
