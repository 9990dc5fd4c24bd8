//! A parsed command line checked against the scene it names: [`Request`]
//! (the view to draw, the panel, the file), or the one-line reason why not.

use crate::grammar::{Flags, Number, Panel, applies};

use scenes::{
    Convention, Floor, GLASS_ETA, Material, Offer, Quad, SceneName, SceneRequest, Shade, Skybox,
    View,
};
use std::path::PathBuf;

/// Largest panel side accepted, in pixels.
pub const MAX_SIZE: u32 = 8192;

/// Largest number of checker squares along a side.
pub const MAX_CHECKS: u32 = 4096;

/// A parsed, validated command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// What to draw.
    pub view: View,
    /// Which panel.
    pub panel: Panel,
    /// Where the PNG goes.
    pub out: PathBuf,
    /// Whether `out` is the binary's own default (under `out/`, which may be created).
    pub default_out: bool,
    /// `--inspect X,Y`: the pixel to inspect, instead of drawing.
    pub inspect: Option<(u32, u32)>,
    /// `--json`: the inspection as JSON.
    pub json: bool,
}

pub(crate) fn request(offer: &Offer, f: &Flags) -> Result<Request, String> {
    let scene = f.scene.unwrap_or(offer.scenes[0]);
    if !offer.scenes.contains(&scene) {
        let names: Vec<_> = offer.scenes.iter().map(|s| name(*s)).collect();
        return Err(format!(
            "--scene {}: this binary draws {}",
            name(scene),
            names.join(", ")
        ));
    }
    let given = [
        ("tilt", f.tilt.is_some()),
        ("distance", f.distance.is_some()),
        ("pitch", f.pitch.is_some()),
        ("extent", f.extent.is_some()),
        ("checks", f.checks.is_some()),
        ("yaw", f.yaw.is_some()),
        ("cubemap", f.cubemap.is_some()),
        ("material", f.material.is_some()),
        ("eta", f.eta.is_some()),
        ("normal-map", f.normal_map.is_some()),
        ("convention", f.convention.is_some()),
        ("texture", f.texture.is_some()),
        ("exposure", f.exposure.is_some()),
        ("shade", f.shade.is_some()),
    ];
    if let Some((flag, _)) = given.iter().find(|(flag, g)| *g && !applies(flag, scene)) {
        return Err(format!(
            "--{flag} does not apply to the {} scene",
            name(scene)
        ));
    }

    let width = size("width", f.width)?;
    let height = size("height", f.height)?;
    let (q, fl, sky) = (Quad::default(), Floor::default(), Skybox::default());
    let fov_default = match scene {
        SceneName::Skybox => sky.fov_deg,
        SceneName::Floor => fl.fov_deg,
        _ => q.fov_deg,
    };
    let fov = ranged(
        "fov",
        &f.fov,
        fov_default,
        // A tiny positive field of view underflows: 1e-45 degrees is 0 in
        // f32 radians, 1/tan(fov/2) is infinite and nothing is drawn.
        // 0.01 degrees is far below any view a lesson needs.
        |x| (0.01..180.0).contains(&x),
        "lie in [0.01, 180) degrees",
    )?;
    let tilt = ranged(
        "tilt",
        &f.tilt,
        q.tilt_deg,
        |x| x.abs() < 90.0,
        "lie strictly between -90 and 90 degrees",
    )?;
    let distance = ranged(
        "distance",
        &f.distance,
        q.distance,
        |x| x > 0.0 && x <= 1000.0,
        "lie in (0, 1000]",
    )?;
    let pitch = ranged(
        "pitch",
        &f.pitch,
        if scene == SceneName::Skybox {
            sky.pitch_deg
        } else {
            fl.pitch_deg
        },
        |x| x.abs() <= 90.0,
        "lie in [-90, 90] degrees",
    )?;
    let extent = ranged(
        "extent",
        &f.extent,
        fl.extent,
        |x| x > 0.0 && x <= 1e6,
        "lie in (0, 1e6]",
    )?;
    let yaw = ranged(
        "yaw",
        &f.yaw,
        sky.yaw_deg,
        |x| x.abs() <= 3600.0,
        "lie in [-3600, 3600] degrees",
    )?;
    let eta = ranged(
        "eta",
        &f.eta,
        GLASS_ETA,
        |x| x > 0.0 && x <= 10.0,
        "lie in (0, 10]",
    )?;
    let exposure = ranged(
        "exposure",
        &f.exposure,
        0.0,
        |x| x.abs() <= 20.0,
        "lie in [-20, 20] stops",
    )?;
    let checks_default = if scene == SceneName::Floor {
        fl.checks
    } else {
        q.checks
    };
    let checks = f.checks.unwrap_or(checks_default);
    if checks == 0 || checks > MAX_CHECKS {
        return Err(format!("--checks {checks}: must lie in 1..={MAX_CHECKS}"));
    }
    let shade = f.shade.unwrap_or(Shade::default_for(scene));
    if f.texture.is_some() && shade == Shade::Uv {
        return Err("--texture: the uv shading shows no texture (use --shade checker)".into());
    }
    if matches!(shade, Shade::Normal | Shade::Lit) && scene != SceneName::Bumps {
        return Err(format!(
            "--shade {}: only the bumps scene offers it",
            shade_name(shade)
        ));
    }

    let quad = Quad {
        width,
        height,
        tilt_deg: tilt,
        fov_deg: fov,
        distance,
        checks,
    };
    let scene_request = match scene {
        SceneName::Quad => SceneRequest::Quad(quad),
        SceneName::Floor => SceneRequest::Floor(Floor {
            width,
            height,
            pitch_deg: pitch,
            extent,
            fov_deg: fov,
            checks,
        }),
        SceneName::Skybox => SceneRequest::Skybox(
            Skybox {
                width,
                height,
                fov_deg: fov,
                yaw_deg: yaw,
                pitch_deg: pitch,
            },
            f.cubemap.clone(),
        ),
        SceneName::Mirror => SceneRequest::Mirror(
            quad,
            f.material.unwrap_or(Material::Mirror),
            eta,
            f.cubemap.clone(),
        ),
        SceneName::Bumps => SceneRequest::Bumps(
            quad,
            f.normal_map.clone(),
            f.convention.unwrap_or(Convention::Gl),
        ),
    };
    let panel = f.panel.unwrap_or(Panel::Both);
    if let Some(out) = &f.out
        && out.to_string_lossy().contains(['\n', '\r'])
    {
        return Err(format!(
            "--out {}: a path with a line break cannot be printed one a line",
            canvas::quoted(out)
        ));
    }
    let inspect = pixel(f.inspect.as_deref(), width, height)?;
    if f.json && inspect.is_none() {
        return Err("--json: only with --inspect X,Y".into());
    }
    let (out, default_out) = match &f.out {
        Some(p) => (p.clone(), false),
        None => (default_out_path(offer, scene, panel, shade), true),
    };
    Ok(Request {
        view: View {
            scene: scene_request,
            shade,
            texture: f.texture.clone(),
            exposure,
        },
        panel,
        out,
        default_out,
        inspect,
        json: f.json,
    })
}

/// `--inspect X,Y`: a pixel of the `width x height` panel.
pub(crate) fn pixel(
    value: Option<&str>,
    width: u32,
    height: u32,
) -> Result<Option<(u32, u32)>, String> {
    let Some(value) = value else {
        return Ok(None);
    };
    let at = value
        .split_once(',')
        .and_then(|(x, y)| Some((x.trim().parse::<u32>().ok()?, y.trim().parse::<u32>().ok()?)));
    match at {
        Some((x, y)) if x < width && y < height => Ok(Some((x, y))),
        Some((x, y)) => Err(format!(
            "--inspect {x},{y}: the panel is {width} x {height} pixels (columns 0 to {}, rows 0 to {})",
            width - 1,
            height - 1
        )),
        None => Err(format!(
            "--inspect {value:?}: give a pixel as X,Y (column from the left, row from the bottom)"
        )),
    }
}

pub(crate) fn default_out_path(
    offer: &Offer,
    scene: SceneName,
    panel: Panel,
    shade: Shade,
) -> PathBuf {
    let mut stem = offer.binary.to_string();
    if scene != offer.scenes[0] {
        stem = format!("{stem}-{}", name(scene));
    }
    if panel != Panel::Both {
        let p = if panel == Panel::Affine {
            "affine"
        } else {
            "correct"
        };
        stem = format!("{stem}-{p}-{}", shade_name(shade));
    } else if shade != Shade::Checker && shade != Shade::Lit {
        stem = format!("{stem}-{}", shade_name(shade));
    }
    PathBuf::from("out").join(format!("{stem}.png"))
}

pub(crate) fn size(flag: &str, value: Option<u32>) -> Result<u32, String> {
    let v = value.unwrap_or(Quad::default().width);
    if v == 0 || v > MAX_SIZE {
        return Err(format!("--{flag} {v}: must lie in 1..={MAX_SIZE} pixels"));
    }
    Ok(v)
}

/// The value of `--flag` (`default` when not given), if `ok` takes it;
/// else a message that quotes it as typed.
pub(crate) fn ranged(
    flag: &str,
    given: &Option<Number>,
    default: f32,
    ok: impl Fn(f32) -> bool,
    what: &str,
) -> Result<f32, String> {
    let v = given.as_ref().map_or(default, |n| n.value);
    if v.is_finite() && ok(v) {
        return Ok(v);
    }
    let typed = given
        .as_ref()
        .map_or_else(|| v.to_string(), |n| n.typed.clone());
    Err(format!("--{flag} {typed}: must {what}"))
}

pub(crate) fn name(s: SceneName) -> &'static str {
    s.name()
}

pub(crate) fn shade_name(s: Shade) -> &'static str {
    s.name()
}
