//! The `mirror` scene: the tilted quad as a mirror or as glass in a cube
//! map's environment, through the pipeline, with the fragment shader of
//! slide 41; and a sphere, for the lecture's figures.

use crate::{bounce, refract, through_ball};
use canvas::{BACKGROUND, Raster};
use clipping::ClipVertex;
use cubemap::CubeMap;
use glam::{DMat3, DMat4, DVec3, Mat4, Vec3};
use pipeline::{FragmentInput, Framebuffer, LaneShader, Seen, draw};
use scenes::inspection::Observer;
use scenes::{Interpolation, Material, NeedsClipping, Quad, Viewport, perspective};

/// The direction the fragment shader looks the environment up in, in eye
/// space, for the unit direction `w` from the surface to the eye and the
/// unit normal `n`: the bounce `B(w)` for a mirror; for glass, GLSL's
/// `refract(-w, n, eta)`, or `B(w)` where refraction is impossible.
pub fn environment_direction(w: DVec3, n: DVec3, material: Material, eta: f64) -> DVec3 {
    match material {
        Material::Mirror => bounce(w, n),
        Material::Glass => refract(-w, n, eta).unwrap_or_else(|| bounce(w, n)),
    }
}

/// Slide 42's frame change: shaders compute in eye coordinates, the cube
/// map is indexed in world coordinates, so a direction goes through the
/// inverse of the view rotation, `V⁻¹ d`. (In the `mirror` scene eye space
/// *is* world space, `V = I`, but the step stays in the code.)
pub fn world_from_eye(view: DMat3, d: DVec3) -> DVec3 {
    view.transpose() * d
}

/// The slide-41 fragment shader, whole: `textureCube(env, V⁻¹ d)` with
/// `d` from [`environment_direction`] at the eye-space position `q`.
pub fn shade(
    env: &CubeMap,
    view: DMat3,
    q: DVec3,
    n: DVec3,
    material: Material,
    eta: f64,
) -> Option<[u8; 3]> {
    shade_with(env, CubeMap::sample_nearest, view, q, n, material, eta)
}

/// [`shade`] with the cube map read by `sample`: [`CubeMap::sample_nearest`]
/// (`SCENES.md`) or [`CubeMap::sample_bilinear`].
#[inline]
pub fn shade_with<P>(
    env: &CubeMap,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P>,
    view: DMat3,
    q: DVec3,
    n: DVec3,
    material: Material,
    eta: f64,
) -> Option<P> {
    shade_with_unit(env, sample, view, q, n.try_normalize()?, material, eta)
}

/// [`shade_with`] once `n` is normalized (`n_hat = n.try_normalize()`):
/// the pipeline's fragment shader, whose normal is the same at every
/// fragment, normalizes it once a draw instead of once a fragment (the
/// same bits).
#[inline]
pub(crate) fn shade_with_unit<P>(
    env: &CubeMap,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P>,
    view: DMat3,
    q: DVec3,
    n_hat: DVec3,
    material: Material,
    eta: f64,
) -> Option<P> {
    let w = (-q).try_normalize()?;
    sample(
        env,
        world_from_eye(view, environment_direction(w, n_hat, material, eta)),
    )
}

/// A `mirror` view prepared: the quad, the environment it reflects (or
/// refracts), and what it is made of. Every drawing of the scene takes one.
#[derive(Clone, Copy)]
pub struct LiveMirror<'a> {
    /// The quad's geometry and camera.
    pub quad: &'a Quad,
    /// The environment.
    pub env: &'a CubeMap,
    /// Mirror or glass.
    pub material: Material,
    /// Glass's ratio of refractive indices.
    pub eta: f64,
}

/// The `mirror` scene: the quad's eye-space position `q` as the varying,
/// interpolated as `mode` says; the constant normal `n = R (0, 0, 1)`.
pub fn render(mirror: &LiveMirror, mode: Interpolation) -> Result<Raster<[u8; 3]>, NeedsClipping> {
    render_with(mirror, mode, CubeMap::sample_nearest)
}

/// [`render`] with the cube map read by `sample`.
pub fn render_with(
    mirror: &LiveMirror,
    mode: Interpolation,
    sample: impl Fn(&CubeMap, DVec3) -> Option<[u8; 3]> + Copy,
) -> Result<Raster<[u8; 3]>, NeedsClipping> {
    let mut fb = Framebuffer::new(mirror.quad.scene().viewport, BACKGROUND);
    draw_with(&mut fb, mirror, mode, sample, None)?;
    Ok(fb.color)
}

/// [`render_with`] into `fb` (its scissor rectangle, its depth test).
/// `sample` is the texture read in world coordinates, and makes the
/// pixel: a colour, or anything else of the direction (the viewer keeps
/// the direction itself, to compare two panels' lookups); `observe`, if
/// given, is handed what the pipeline holds at each fragment it writes
/// (the pixel inspector's source).
pub fn draw_with<P: Copy>(
    fb: &mut Framebuffer<P>,
    mirror: &LiveMirror,
    mode: Interpolation,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P> + Copy,
    observe: Option<Observer<'_, Seen<3>>>,
) -> Result<(), NeedsClipping> {
    draw_viewed(fb, mirror, mode, DMat3::IDENTITY, sample, observe)
}

/// The constant normal of the `mirror` scene's quad, `n = R (0, 0, 1)`
/// with `R = rotation_x(-tilt)`, in eye space.
pub fn quad_normal(quad: &Quad) -> DVec3 {
    Mat4::from_rotation_x(-quad.tilt_deg.to_radians())
        .transform_vector3(Vec3::Z)
        .as_dvec3()
}

/// The `mirror` scene seen by a camera turned by the rotation `view`
/// (`V`, world to eye): the quad is where the `mirror` scene has it in
/// *eye* space, so the picture of the quad is the same, but the world it
/// reflects turns, and the shader's direction goes through `V⁻¹` before
/// the lookup (slide 42). `view = I` is the `mirror` scene itself.
pub fn render_viewed(mirror: &LiveMirror, view: DMat3) -> Result<Raster<[u8; 3]>, NeedsClipping> {
    let mut fb = Framebuffer::new(mirror.quad.scene().viewport, BACKGROUND);
    let (mode, nearest) = (Interpolation::Smooth, CubeMap::sample_nearest);
    draw_viewed(&mut fb, mirror, mode, view, nearest, None)?;
    Ok(fb.color)
}

fn draw_viewed<P: Copy>(
    fb: &mut Framebuffer<P>,
    mirror: &LiveMirror,
    mode: Interpolation,
    view: DMat3,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P> + Copy,
    observe: Option<Observer<'_, Seen<3>>>,
) -> Result<(), NeedsClipping> {
    let (quad, env, material, eta) = (mirror.quad, mirror.env, mirror.material, mirror.eta);
    let scene = quad.scene();
    scene.ensure_unclipped()?; // defined only in front of the near plane
    let Some(n_hat) = quad_normal(quad).try_normalize() else {
        return Ok(()); // every fragment would be discarded
    };
    pipeline::draw(
        fb,
        mode,
        &scene.positions,
        &scene.triangles,
        vertex_shader(&scene),
        |position: &FragmentInput<3>| {
            let q = DVec3::from_array(position.value.map(f64::from));
            shade_with_unit(env, sample, view, q, n_hat, material, eta)
        },
        observe,
    );
    Ok(())
}

/// [`render_with`] into `fb` (its scissor rectangle, its depth test), the
/// cube map read nearest or, with `bilinear`, bilinear: the viewer's
/// pass, the whole fragment shader four fragments at a time in a
/// vector's lanes ([`crate::lanes::Bounced`]; the same pixels, bit for
/// bit).
pub fn draw_bounced(
    fb: &mut Framebuffer<[u8; 3]>,
    mirror: &LiveMirror,
    mode: Interpolation,
    bilinear: bool,
) -> Result<(), NeedsClipping> {
    draw_in_lanes(fb, mirror, mode, |kept| crate::lanes::Bounced {
        kept,
        bilinear,
    })
}

/// The mirror drawn into `fb` with the fragment shader `shader` makes of
/// its bounce ([`crate::lanes::KeptBounce`]), in the lanes
/// ([`pipeline::draw_lanes`]).
fn draw_in_lanes<'a, F: LaneShader<3>>(
    fb: &mut Framebuffer<F::Output>,
    mirror: &LiveMirror<'a>,
    mode: Interpolation,
    shader: impl FnOnce(crate::lanes::KeptBounce<'a>) -> F,
) -> Result<(), NeedsClipping> {
    let Some((scene, kept)) = bounce_in_lanes(mirror)? else {
        return Ok(()); // every fragment would be discarded
    };
    let (positions, triangles) = (&scene.positions, &scene.triangles);
    let (vertex_shader, shader) = (vertex_shader(&scene), shader(kept));
    pipeline::draw_lanes(fb, mode, positions, triangles, vertex_shader, &shader);
    Ok(())
}

/// The mirror's scene and its bounce for a shader in the lanes
/// ([`crate::lanes::KeptBounce`], the camera `V = I`); `None` where the
/// quad has no normal (every fragment would be discarded).
fn bounce_in_lanes<'a>(
    mirror: &LiveMirror<'a>,
) -> Result<Option<(scenes::Scene, crate::lanes::KeptBounce<'a>)>, NeedsClipping> {
    let (quad, env, material, eta) = (mirror.quad, mirror.env, mirror.material, mirror.eta);
    let scene = quad.scene();
    scene.ensure_unclipped()?; // defined only in front of the near plane
    let Some(n_hat) = quad_normal(quad).try_normalize() else {
        return Ok(None);
    };
    let view = DMat3::IDENTITY;
    let kept = crate::lanes::KeptBounce {
        env,
        view,
        n_hat,
        material,
        eta,
    };
    Ok(Some((scene, kept)))
}

/// [`draw_with`] in both modes at once, `noperspective` into
/// `framebuffers[0]` and `smooth` into `framebuffers[1]`
/// ([`pipeline::both::draw_both`]: the heat map's pass).
pub fn draw_both_with<P: Copy>(
    framebuffers: [&mut Framebuffer<P>; 2],
    mirror: &LiveMirror,
    sample: impl Fn(&CubeMap, DVec3) -> Option<P> + Copy,
) -> Result<(), NeedsClipping> {
    let (quad, env, material, eta) = (mirror.quad, mirror.env, mirror.material, mirror.eta);
    let scene = quad.scene();
    scene.ensure_unclipped()?; // defined only in front of the near plane
    let Some(n_hat) = quad_normal(quad).try_normalize() else {
        return Ok(()); // every fragment would be discarded
    };
    let identity = DMat3::IDENTITY;
    pipeline::both::draw_both(
        framebuffers,
        &scene.positions,
        &scene.triangles,
        vertex_shader(&scene),
        |_, q| {
            let q = DVec3::from_array(q.map(f64::from));
            shade_with_unit(env, sample, identity, q, n_hat, material, eta)
        },
    );
    Ok(())
}

/// [`draw_both_with`] of [`cubemap::demo::direction`], the heat map's
/// pass: the unit direction each fragment looks up, in both modes, the
/// fragment shader four fragments at a time in a vector's lanes
/// ([`crate::lanes::Looked`]; the same pixels, bit for bit).
pub fn draw_both_looked(
    framebuffers: [&mut Framebuffer<Option<Vec3>>; 2],
    mirror: &LiveMirror,
) -> Result<(), NeedsClipping> {
    let Some((scene, kept)) = bounce_in_lanes(mirror)? else {
        return Ok(()); // every fragment would be discarded
    };
    let (positions, triangles) = (&scene.positions, &scene.triangles);
    let (vertex_shader, shader) = (vertex_shader(&scene), crate::lanes::Looked(kept));
    pipeline::both::draw_both_lanes(framebuffers, positions, triangles, vertex_shader, &shader);
    Ok(())
}

/// The quad's vertex shader: `gl_Position = P M p`, and the eye-space
/// position `M p` as the varyings.
fn vertex_shader(scene: &scenes::Scene) -> impl Fn(&Vec3) -> ClipVertex<3> + use<> {
    let m = scene.model_view.as_dmat4();
    let pm = scene.clip_from_object().as_dmat4();
    move |p| {
        let p = p.as_dvec3().extend(1.0);
        ClipVertex {
            clip: pm * p,
            varyings: (m * p).truncate().to_array(),
        }
    }
}

/// A sphere of radius 1 at distance 3, its eye-space position and smooth
/// per-vertex normal as varyings (6 of them), as a mirror (one bounce) or
/// a ball of glass (in through the front, out through the back:
/// [`through_ball`]).
pub fn sphere(
    env: &CubeMap,
    material: Material,
    eta: f64,
    width: u32,
    height: u32,
) -> Raster<[u8; 3]> {
    let (rings, segments) = (32usize, 64usize);
    let mut vertices = Vec::new();
    for r in 0..=rings {
        let theta = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..=segments {
            let phi = std::f64::consts::TAU * s as f64 / segments as f64;
            vertices.push(DVec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            ));
        }
    }
    let mut triangles = Vec::new();
    let at = |r: usize, s: usize| r * (segments + 1) + s;
    for r in 0..rings {
        for s in 0..segments {
            triangles.push([at(r, s), at(r + 1, s), at(r + 1, s + 1)]);
            triangles.push([at(r, s), at(r + 1, s + 1), at(r, s + 1)]);
        }
    }
    let vp = Viewport { width, height };
    let centre = DVec3::new(0.0, 0.0, -3.0);
    let model = DMat4::from_translation(centre);
    let pm = perspective(40.0, vp.aspect()).as_dmat4() * model;
    let mut fb = Framebuffer::new(vp, BACKGROUND);
    draw(
        &mut fb,
        rational::Interpolation::Smooth,
        &vertices,
        &triangles,
        |&p| {
            let q = model.transform_point3(p);
            ClipVertex {
                clip: pm * p.extend(1.0),
                varyings: [q.x, q.y, q.z, p.x, p.y, p.z],
            }
        },
        |varyings: &FragmentInput<6>| {
            let v = varyings.value.map(f64::from);
            let (q, n) = (DVec3::new(v[0], v[1], v[2]), DVec3::new(v[3], v[4], v[5]));
            match material {
                Material::Mirror => shade(env, DMat3::IDENTITY, q, n, material, eta),
                Material::Glass => env.sample_nearest(through_ball(q, n, centre, eta)?),
            }
        },
        None,
    );
    fb.color
}
