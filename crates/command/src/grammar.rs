//! The flags of `SCENES.md`'s table as clap reads them ([`Flags`]), each
//! flag's help cut to the scenes a binary offers, and numbers read as typed.

use clap::{Parser, ValueEnum};
use scenes::{
    Convention, Floor, GLASS_ETA, Interpolation, Material, Quad, SceneName, Shade, Skybox,
};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(disable_version_flag = true)]
pub(crate) struct Flags {
    /// Which scene
    #[arg(long, value_enum)]
    pub(crate) scene: Option<SceneName>,
    /// Width of one panel in pixels
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) width: Option<u32>,
    /// Height of one panel in pixels
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) height: Option<u32>,
    /// quad, mirror, bumps: degrees the top edge tips away, in (-90, 90)
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) tilt: Option<Number>,
    /// quad, mirror, bumps: distance from the eye to the quad's centre
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) distance: Option<Number>,
    /// floor, skybox: degrees the view looks down, in [-90, 90]
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) pitch: Option<Number>,
    /// floor: half the side of the floor
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) extent: Option<Number>,
    /// Vertical field of view in degrees, in [0.01, 180)
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) fov: Option<Number>,
    /// quad, floor, bumps: squares along each side of the texture
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) checks: Option<u32>,
    /// skybox: degrees the view turns right
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) yaw: Option<Number>,
    /// skybox, mirror: a folder with px.png nx.png py.png ny.png pz.png nz.png (or .hdr, .exr faces), or one horizontal-cross image [default: procedural]
    #[arg(long)]
    pub(crate) cubemap: Option<PathBuf>,
    /// mirror: what the quad is made of [default: mirror]
    #[arg(long, value_enum)]
    pub(crate) material: Option<Material>,
    /// mirror: ratio of refractive indices for glass
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) eta: Option<Number>,
    /// bumps: a tangent-space normal map (PNG, JPEG, GIF, .hdr or .exr; 8 bits a channel after conversion) [default: procedural]
    #[arg(long)]
    pub(crate) normal_map: Option<PathBuf>,
    /// quad, floor: a 2D texture (PNG, JPEG, GIF, Radiance .hdr or OpenEXR .exr) in place of the checkerboard [default: the checkerboard]
    #[arg(long)]
    pub(crate) texture: Option<PathBuf>,
    /// skybox, mirror: an HDR cube map's (Radiance .hdr, OpenEXR .exr) light times 2^EV, then Reinhard's x / (1 + x) and sRGB [default: 0]
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub(crate) exposure: Option<Number>,
    /// bumps: how the normal map stores y [default: gl]
    #[arg(long, value_enum)]
    pub(crate) convention: Option<Convention>,
    /// One raw panel, or the labelled side-by-side figure [default: both]
    #[arg(long, value_enum)]
    pub(crate) panel: Option<Panel>,
    /// Checker colours or the 16-bit uv image; bumps also normal or lit [default: checker; bumps: lit]
    #[arg(long, value_enum)]
    pub(crate) shade: Option<Shade>,
    /// Where the PNG goes [default: out/<binary>.png]
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// Print the lecture's variables at pixel X,Y (column from the left, row from the bottom) in both panels, instead of drawing
    #[arg(long, value_name = "X,Y")]
    pub(crate) inspect: Option<String>,
    /// With --inspect: one line of JSON
    #[arg(long)]
    pub(crate) json: bool,
}

/// Which flags each scene uses (besides `--scene`, the sizes, `--panel` and `--out`).
pub(crate) fn applies(flag: &str, scene: SceneName) -> bool {
    use SceneName::*;
    match flag {
        "inspect" | "json" => false, // only where the offer inspects (parse)
        "tilt" | "distance" => matches!(scene, Quad | Mirror | Bumps),
        "pitch" => matches!(scene, Floor | Skybox),
        "extent" => scene == Floor,
        "checks" => matches!(scene, Quad | Floor | Bumps),
        "yaw" => scene == Skybox,
        "cubemap" => matches!(scene, Skybox | Mirror),
        "material" | "eta" => scene == Mirror,
        "normal-map" | "convention" => scene == Bumps,
        "texture" => matches!(scene, Quad | Floor),
        "exposure" => matches!(scene, Skybox | Mirror),
        "shade" => matches!(scene, Quad | Floor | Bumps),
        _ => true,
    }
}

/// Each flag's default as its help states it, from the scenes' own
/// `Default` values (the one source of every default).
pub(crate) fn defaults(offered: &[SceneName]) -> Vec<(&'static str, String)> {
    let (q, f, sky) = (Quad::default(), Floor::default(), Skybox::default());
    // `a`, or `a; scene: b` where that scene is offered and its default differs.
    let either = |a: String, scene: SceneName, b: String| {
        if a == b || !offered.contains(&scene) {
            a
        } else {
            format!("{a}; {}: {b}", scene.name())
        }
    };
    vec![
        ("width", q.width.to_string()),
        ("height", q.height.to_string()),
        ("tilt", q.tilt_deg.to_string()),
        ("distance", q.distance.to_string()),
        (
            "pitch",
            either(
                f.pitch_deg.to_string(),
                SceneName::Skybox,
                sky.pitch_deg.to_string(),
            ),
        ),
        ("extent", f.extent.to_string()),
        (
            "fov",
            either(
                q.fov_deg.to_string(),
                SceneName::Skybox,
                sky.fov_deg.to_string(),
            ),
        ),
        (
            "checks",
            either(q.checks.to_string(), SceneName::Floor, f.checks.to_string()),
        ),
        ("yaw", sky.yaw_deg.to_string()),
        ("eta", GLASS_ETA.to_string()),
    ]
}

/// A flag's help with its leading list of scenes (`quad, mirror, bumps:
/// ...`) cut to the scenes of `offered`, and dropped where the binary
/// draws one scene only.
pub(crate) fn for_scenes(help: &str, offered: &[SceneName]) -> String {
    let Some((head, rest)) = help.split_once(": ") else {
        return help.to_string();
    };
    let named: Vec<&str> = head.split(", ").collect();
    let scenes: Option<Vec<SceneName>> = named
        .iter()
        .map(|n| SceneName::from_str(n, false).ok())
        .collect();
    let Some(scenes) = scenes else {
        return help.to_string(); // not a list of scenes
    };
    let kept: Vec<&str> = scenes
        .iter()
        .filter(|s| offered.contains(s))
        .map(|s| s.name())
        .collect();
    if offered.len() < 2 || kept.is_empty() {
        rest.to_string()
    } else {
        format!("{}: {rest}", kept.join(", "))
    }
}

/// The first line of clap's message, and the values it lists, if any.
pub(crate) fn first_line(text: &str) -> String {
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let line = lines.next().unwrap_or("bad arguments");
    let line = line.trim_start_matches("error: ").to_string();
    match lines.find(|l| l.starts_with("[possible values:")) {
        Some(values) => format!("{line} {values}"),
        None => line,
    }
}

/// A number as typed: refused, as typed, when a 32-bit float cannot hold
/// it (`1e308` would be infinity, `1e-300` zero), so that no message
/// shows a value nobody typed.
pub(crate) fn number(text: &str) -> Result<Number, String> {
    let wide: f64 = text
        .trim()
        .parse()
        .map_err(|_| "not a number".to_string())?;
    let narrow = wide as f32;
    if wide.is_finite() && narrow.is_infinite() {
        return Err(format!(
            "too large (a 32-bit float holds at most {:e})",
            f32::MAX
        ));
    }
    if wide != 0.0 && narrow == 0.0 {
        return Err("too close to 0 for a 32-bit float (it would be 0)".to_string());
    }
    Ok(Number {
        value: narrow,
        typed: text.to_string(),
    })
}

/// A number flag's value, and its text as typed (for messages).
#[derive(Clone, Debug)]
pub(crate) struct Number {
    pub(crate) value: f32,
    pub(crate) typed: String,
}

/// Which panel to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Panel {
    /// Varyings interpolated linearly in window coordinates (wrong).
    Affine,
    /// Varyings interpolated rational-linearly (correct).
    Correct,
    /// The labelled side-by-side figure.
    Both,
}

impl Panel {
    /// The interpolation of a raw panel; `None` for the figure.
    pub fn interpolation(self) -> Option<Interpolation> {
        match self {
            Panel::Affine => Some(Interpolation::NoPerspective),
            Panel::Correct => Some(Interpolation::Smooth),
            Panel::Both => None,
        }
    }
}
