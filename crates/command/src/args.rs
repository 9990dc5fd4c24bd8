//! The inverse of [`crate::parse`]: the flags of `SCENES.md` that give a
//! [`View`] again, every one written out (defaults too), so that a
//! picture's command line says all that decides it.

use scenes::{SceneRequest, Shade, View};

/// The flags that parse back to `view`: `--scene`, its size, its
/// camera, its files and shading, each flag that applies to the scene
/// and no other. (`--texture` is left out under the uv shading, which
/// shows no texture: the command line refuses the two together.)
pub fn args(view: &View) -> Vec<String> {
    let mut args = Vec::new();
    let mut flag = |name: &str, value: String| {
        args.push(format!("--{name}"));
        args.push(value);
    };
    let scene = view.scene.name();
    flag("scene", scene.name().into());
    let (width, height) = view.size();
    flag("width", width.to_string());
    flag("height", height.to_string());
    let path = |p: &std::path::Path| p.display().to_string();
    match &view.scene {
        SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
            flag("tilt", q.tilt_deg.to_string());
            flag("distance", q.distance.to_string());
            flag("fov", q.fov_deg.to_string());
            if !matches!(view.scene, SceneRequest::Mirror(..)) {
                flag("checks", q.checks.to_string());
            }
        }
        SceneRequest::Floor(f) => {
            flag("pitch", f.pitch_deg.to_string());
            flag("extent", f.extent.to_string());
            flag("fov", f.fov_deg.to_string());
            flag("checks", f.checks.to_string());
        }
        SceneRequest::Skybox(s, _) => {
            flag("yaw", s.yaw_deg.to_string());
            flag("pitch", s.pitch_deg.to_string());
            flag("fov", s.fov_deg.to_string());
        }
    }
    match &view.scene {
        SceneRequest::Mirror(_, material, eta, _) => {
            flag("material", material.name().into());
            flag("eta", eta.to_string());
        }
        SceneRequest::Bumps(_, normal_map, convention) => {
            flag("convention", convention.name().into());
            if let Some(p) = normal_map {
                flag("normal-map", path(p));
            }
        }
        _ => {}
    }
    if let SceneRequest::Skybox(_, Some(p)) | SceneRequest::Mirror(.., Some(p)) = &view.scene {
        flag("cubemap", path(p));
    }
    if view.has_environment() && view.exposure != 0.0 {
        flag("exposure", view.exposure.to_string());
    }
    if !view.shades().is_empty() {
        flag("shade", view.shade.name().into());
    }
    if let Some(p) = &view.texture
        && view.has_texture()
        && view.shade != Shade::Uv
    {
        flag("texture", path(p));
    }
    args
}
