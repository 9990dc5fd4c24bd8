//! The `quad` and `floor` scenes through the whole pipeline, with two
//! shaders as short as the slides': the vertex shader `gl_Position =
//! P M p` passing the texture coordinates on as a varying, and a fragment
//! shader that outputs them.
use crate::{FragmentInput, Framebuffer};
use canvas::Raster;
use canvas::{UvBuffer, UvLod, UvSteps};
use clipping::ClipVertex;
use glam::Vec2;
use scenes::inspection::Observer;
use scenes::{Interpolation, NeedsClipping, Scene};

/// The texture coordinates seen at every pixel, through the pipeline.
pub fn render(scene: &Scene, mode: Interpolation) -> Result<UvBuffer, NeedsClipping> {
    let mut framebuffer = Framebuffer::new(scene.viewport, None);
    draw_uv(&mut framebuffer, scene, mode);
    Ok(framebuffer.color)
}

/// [`render`] into `framebuffer` (its scissor rectangle, its depth test).
pub fn draw_uv(framebuffer: &mut Framebuffer<Option<Vec2>>, scene: &Scene, mode: Interpolation) {
    draw_uv_with(framebuffer, scene, mode, None);
}

/// [`draw_uv`], calling `observe` at each fragment it writes
/// ([`crate::draw`]'s observer; the pixel inspector's source).
pub fn draw_uv_observed(
    framebuffer: &mut Framebuffer<Option<Vec2>>,
    scene: &Scene,
    mode: Interpolation,
    observe: &mut dyn FnMut(&crate::Seen<2>),
) {
    draw_uv_with(framebuffer, scene, mode, Some(observe));
}

/// The scene through the pipeline into `framebuffer`, the fragment
/// shader reading the texture at its varying: `gl_FragColor =
/// texture(uv)`, with `texture` the nearest texel (`SCENES.md`).
pub fn draw_textured(
    framebuffer: &mut Framebuffer<[u8; 3]>,
    scene: &Scene,
    mode: Interpolation,
    texture: impl Fn(Vec2) -> [u8; 3],
) {
    let fragment_shader =
        |varying_uv: &FragmentInput<2>| Some(texture(Vec2::from_array(varying_uv.value)));
    draw_scene(framebuffer, scene, mode, fragment_shader, None);
}

/// The scene's texture coordinates through the pipeline, the fragment
/// shader writing its varying `uv` as it gets it.
fn draw_uv_with(
    framebuffer: &mut Framebuffer<Option<Vec2>>,
    scene: &Scene,
    mode: Interpolation,
    observe: Option<Observer<'_, crate::Seen<2>>>,
) {
    let fragment_shader =
        |varying_uv: &FragmentInput<2>| Some(Some(Vec2::from_array(varying_uv.value)));
    draw_scene(framebuffer, scene, mode, fragment_shader, observe);
}

/// The texture coordinates at every pixel with their steps across and up
/// the pixel's 2 x 2 quad, as the mipmap's level of detail needs them:
/// the fragment shader's `dFdx(uv)` and `dFdy(uv)` ([`crate::FragmentInput`]).
pub fn render_steps(
    scene: &Scene,
    mode: Interpolation,
) -> Result<Raster<Option<UvSteps>>, NeedsClipping> {
    let mut framebuffer = Framebuffer::new(scene.viewport, None);
    draw_uv_steps(&mut framebuffer, scene, mode);
    Ok(framebuffer.color)
}

/// [`render_steps`] into `framebuffer` (its scissor rectangle, its depth test).
pub fn draw_uv_steps(
    framebuffer: &mut Framebuffer<Option<UvSteps>>,
    scene: &Scene,
    mode: Interpolation,
) {
    draw_uv_derivatives(framebuffer, scene, mode, |uv, dx, dy| UvSteps {
        uv,
        dx,
        dy,
    });
}

/// [`draw_uv_steps`], with each pixel's steps turned into its mipmap level
/// for a texture `size` texels a side in the fragment shader, as a GPU's
/// `texture()` does: what the mipmapped filter reads.
pub fn draw_uv_lod(
    framebuffer: &mut Framebuffer<Option<UvLod>>,
    scene: &Scene,
    mode: Interpolation,
    size: u32,
) {
    draw_uv_derivatives(framebuffer, scene, mode, |uv, dx, dy| UvLod {
        uv,
        lod: canvas::level_of_detail(dx, dy, size),
    });
}

/// The scene's texture coordinates through [`crate::draw_with_derivatives`],
/// the fragment shader writing `colour(uv, dFdx(uv), dFdy(uv))`.
fn draw_uv_derivatives<P: Copy>(
    framebuffer: &mut Framebuffer<Option<P>>,
    scene: &Scene,
    mode: Interpolation,
    colour: impl Fn(Vec2, Vec2, Vec2) -> P,
) {
    let fragment_shader = |varying_uv: &FragmentInput<2>| {
        let [uv, dx, dy] =
            [varying_uv.value, varying_uv.dfdx(), varying_uv.dfdy()].map(Vec2::from_array);
        Some(Some(colour(uv, dx, dy)))
    };
    let (vertices, vertex_shader) = uv_vertices(scene);
    let triangles = &scene.triangles;
    crate::draw_with_derivatives(
        framebuffer,
        mode,
        &vertices,
        triangles,
        vertex_shader,
        fragment_shader,
    );
}

/// The scene through [`crate::draw`]: its vertex shader ([`uv_vertices`]),
/// then `fragment_shader` at each fragment, `observe` handed each one written.
fn draw_scene<P: Copy>(
    framebuffer: &mut Framebuffer<P>,
    scene: &Scene,
    mode: Interpolation,
    fragment_shader: impl FnMut(&FragmentInput<2>) -> Option<P>,
    observe: Option<Observer<'_, crate::Seen<2>>>,
) {
    let (vertices, vertex_shader) = uv_vertices(scene);
    let triangles = &scene.triangles;
    crate::draw(
        framebuffer,
        mode,
        &vertices,
        triangles,
        vertex_shader,
        fragment_shader,
        observe,
    );
}

/// [`draw_uv`] in both modes at once, `noperspective` into
/// `framebuffers[0]` and `smooth` into `framebuffers[1]`
/// ([`crate::both::draw_both`]: the heat map's pass).
pub fn draw_uv_both(framebuffers: [&mut Framebuffer<Option<Vec2>>; 2], scene: &Scene) {
    let (vertices, vertex_shader) = uv_vertices(scene);
    let fragment_shader = |_, varying_uv: [f32; 2]| Some(Some(Vec2::from_array(varying_uv)));
    crate::both::draw_both(
        framebuffers,
        &vertices,
        &scene.triangles,
        vertex_shader,
        fragment_shader,
    );
}

/// The scene's vertices (position, texture coordinates) and the vertex
/// shader: `gl_Position = P M p`, the texture coordinates passed on.
#[allow(clippy::type_complexity)]
fn uv_vertices(
    scene: &Scene,
) -> (
    Vec<(glam::Vec3, Vec2)>,
    impl Fn(&(glam::Vec3, Vec2)) -> ClipVertex<2> + use<>,
) {
    let pm = scene.clip_from_object().as_dmat4();
    let vertices = scene
        .positions
        .iter()
        .copied()
        .zip(scene.tex_coords.iter().copied())
        .collect();
    let vertex_shader = move |&(position, uv): &(glam::Vec3, Vec2)| ClipVertex {
        clip: pm * position.as_dvec3().extend(1.0), // gl_Position = P M p
        varyings: uv.as_dvec2().to_array(),         // varying_uv = uv
    };
    (vertices, vertex_shader)
}

/// The two panels' labels: the wrong one, then the right one.
pub const LABELS: [&str; 2] = ["noperspective (wrong)", "smooth (correct)"];
