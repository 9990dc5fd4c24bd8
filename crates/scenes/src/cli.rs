//! The command line every comparison binary shares (`SCENES.md`, last table).
//!
//! A binary states what it offers in an [`Offer`]; [`parse`] reads the
//! arguments against it and returns a [`Request`], or a [`CliError`]. A flag
//! that the chosen scene does not use, or a value out of range, is an error
//! of one line; [`parse_or_exit`] prints it and ends the program with status 2
//! before anything is drawn or written.

use crate::{Floor, Quad, Skybox};
use clap::{CommandFactory, FromArgMatches, Parser, ValueEnum};
use std::fmt;
use std::path::PathBuf;
use std::process::ExitCode;

/// Largest panel side accepted, in pixels.
pub const MAX_SIZE: u32 = 8192;
/// Largest number of checker squares along a side.
pub const MAX_CHECKS: u32 = 4096;

/// The canonical scenes of `SCENES.md`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SceneName {
    /// The tilted checkerboard (slides 7-9).
    Quad,
    /// The ground plane that runs behind the eye (clipping).
    Floor,
    /// Looking around inside a cube map (slides 37-39).
    Skybox,
    /// The quad as a mirror or glass in a cube map (slides 34, 40-43).
    Mirror,
    /// The quad with a normal map (slides 32-33).
    Bumps,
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

/// How a raw panel is coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Shade {
    /// The checkerboard's light and dark squares.
    Checker,
    /// The 16-bit image `R = round(u 65535)`, `G = round(v 65535)`.
    Uv,
    /// `bumps`: the eye-space normal as `round((n / 2 + 0.5) 255)`.
    Normal,
    /// `bumps`: the binary's own lighting.
    Lit,
}

/// `mirror`: what the quad is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Material {
    /// Reflects: the direction `B(w) = 2 (w . n) n - w`.
    Mirror,
    /// Refracts: GLSL's `refract(-w, n, eta)`.
    Glass,
}

/// `bumps`: how the normal map stores `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Convention {
    /// OpenGL and glTF: green stores `+y` (up).
    Gl,
    /// DirectX: green stores `-y`.
    Dx,
}

/// What a binary draws: its name, which scenes (the first is its default)
/// and which shadings it offers.
#[derive(Clone, Copy, Debug)]
pub struct Offer {
    /// The binary's name, used in messages and in default output names.
    pub binary: &'static str,
    /// One line for `--help`.
    pub about: &'static str,
    /// The scenes it draws; the first is the default.
    pub scenes: &'static [SceneName],
}

/// The scene asked for, with every parameter that applies to it.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneRequest {
    /// `quad`.
    Quad(Quad),
    /// `floor`.
    Floor(Floor),
    /// `skybox`, with a folder of six faces or `None` for the procedural map.
    Skybox(Skybox, Option<PathBuf>),
    /// `mirror`: the quad's geometry, its material, `eta`, and the cube map.
    Mirror(Quad, Material, f32, Option<PathBuf>),
    /// `bumps`: the quad's geometry, a normal map file, its convention.
    Bumps(Quad, Option<PathBuf>, Convention),
}

/// A parsed, validated command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// The scene and its parameters.
    pub scene: SceneRequest,
    /// Which panel.
    pub panel: Panel,
    /// Which shading.
    pub shade: Shade,
    /// `quad`, `floor`: the 2D texture the checker shading samples in place
    /// of the checkerboard.
    pub texture: Option<PathBuf>,
    /// `skybox`, `mirror`: the exposure in stops of an HDR cube map
    /// (its light times `2^exposure` before the tone map).
    pub exposure: f32,
    /// Where the PNG goes.
    pub out: PathBuf,
    /// Whether `out` is the binary's own default (under `out/`, which may be created).
    pub default_out: bool,
}

/// Why a command line was refused, or `--help`.
#[derive(Clone, Debug, PartialEq)]
pub enum CliError {
    /// `--help` was asked for: the text to print, then exit 0.
    Help(String),
    /// A bad flag or value: one line, then exit 2.
    Invalid(String),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Help(text) => f.write_str(text),
            CliError::Invalid(line) => f.write_str(line),
        }
    }
}

#[derive(Parser, Debug)]
#[command(disable_version_flag = true)]
struct Flags {
    /// Which scene
    #[arg(long, value_enum)]
    scene: Option<SceneName>,
    /// Width of one panel in pixels [default: 512]
    #[arg(long)]
    width: Option<u32>,
    /// Height of one panel in pixels [default: 512]
    #[arg(long)]
    height: Option<u32>,
    /// quad, mirror, bumps: degrees the top edge tips away, in (-90, 90) [default: 60]
    #[arg(long, allow_negative_numbers = true)]
    tilt: Option<f32>,
    /// quad, mirror, bumps: distance from the eye to the quad's centre [default: 3]
    #[arg(long, allow_negative_numbers = true)]
    distance: Option<f32>,
    /// floor, skybox: degrees the view looks down, in [-90, 90] [default: 20]
    #[arg(long, allow_negative_numbers = true)]
    pitch: Option<f32>,
    /// floor: half the side of the floor [default: 50]
    #[arg(long, allow_negative_numbers = true)]
    extent: Option<f32>,
    /// Vertical field of view in degrees, in (0, 180) [default: 60; skybox: 90]
    #[arg(long, allow_negative_numbers = true)]
    fov: Option<f32>,
    /// quad, floor, bumps: squares along each side of the texture [default: 8; floor: 100]
    #[arg(long)]
    checks: Option<u32>,
    /// skybox: degrees the view turns right [default: 30]
    #[arg(long, allow_negative_numbers = true)]
    yaw: Option<f32>,
    /// skybox, mirror: a folder with px.png nx.png py.png ny.png pz.png nz.png [default: procedural]
    #[arg(long)]
    cubemap: Option<PathBuf>,
    /// mirror: what the quad is made of [default: mirror]
    #[arg(long, value_enum)]
    material: Option<Material>,
    /// mirror: ratio of refractive indices for glass [default: 0.6667]
    #[arg(long, allow_negative_numbers = true)]
    eta: Option<f32>,
    /// bumps: a tangent-space normal map (PNG) [default: procedural]
    #[arg(long)]
    normal_map: Option<PathBuf>,
    /// quad, floor: a 2D texture (PNG or JPEG) in place of the checkerboard [default: the checkerboard]
    #[arg(long)]
    texture: Option<PathBuf>,
    /// skybox, mirror: an HDR cube map's (Radiance .hdr) light times 2^EV, then Reinhard's x / (1 + x) and sRGB [default: 0]
    #[arg(long, allow_negative_numbers = true)]
    exposure: Option<f32>,
    /// bumps: how the normal map stores y [default: gl]
    #[arg(long, value_enum)]
    convention: Option<Convention>,
    /// One raw panel, or the labelled side-by-side figure [default: both]
    #[arg(long, value_enum)]
    panel: Option<Panel>,
    /// Checker colours or the 16-bit uv image; bumps also normal or lit [default: checker; bumps: lit]
    #[arg(long, value_enum)]
    shade: Option<Shade>,
    /// Where the PNG goes [default: out/<binary>.png]
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Which flags each scene uses (besides `--scene`, the sizes, `--panel` and `--out`).
fn applies(flag: &str, scene: SceneName) -> bool {
    use SceneName::*;
    match flag {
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

/// Reads `args` (without the program name) against `offer`.
pub fn parse<I, S>(offer: &Offer, args: I) -> Result<Request, CliError>
where
    I: IntoIterator<Item = S>,
    S: Into<std::ffi::OsString> + Clone,
{
    let bin = offer.binary;
    let mut cmd = Flags::command().name(bin).about(offer.about);
    let offered = |flag: &str| offer.scenes.iter().any(|&s| applies(flag, s));
    let hidden: Vec<String> = Flags::command()
        .get_arguments()
        .filter_map(|a| a.get_long().map(str::to_string))
        .filter(|f| !offered(f) || (f == "scene" && offer.scenes.len() < 2))
        .collect();
    for flag in &hidden {
        cmd = cmd.mut_arg(flag.replace('-', "_"), |a| a.hide(true));
    }
    let argv =
        std::iter::once(std::ffi::OsString::from(bin)).chain(args.into_iter().map(Into::into));
    let matches = cmd.try_get_matches_from(argv).map_err(|e| match e.kind() {
        clap::error::ErrorKind::DisplayHelp => CliError::Help(e.to_string()),
        _ => CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))),
    })?;
    let flags = Flags::from_arg_matches(&matches)
        .map_err(|e| CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))))?;
    request(offer, &flags).map_err(|m| CliError::Invalid(format!("{bin}: {m}")))
}

/// [`parse`] on the process's arguments; on an error prints its one line
/// (or the help text) and exits with status 2 (0 after `--help`).
pub fn parse_or_exit(offer: &Offer) -> Request {
    match parse(offer, std::env::args_os().skip(1)) {
        Ok(r) => r,
        Err(CliError::Help(text)) => {
            print!("{text}");
            std::process::exit(0)
        }
        Err(CliError::Invalid(line)) => {
            eprintln!("{line}");
            std::process::exit(2)
        }
    }
}

/// Ends a comparison binary: writes `picture` to the request's `--out`
/// and prints the path, or prints the one-line error; the exit status is 0
/// or 2.
pub fn write<E: fmt::Display>(
    offer: &Offer,
    request: &Request,
    picture: Result<canvas::Picture, E>,
) -> ExitCode {
    let saved = picture.map_err(|e| e.to_string()).and_then(|p| {
        let out = request.prepare_out()?;
        p.save(out).map_err(|e| e.to_string())
    });
    match saved {
        Ok(()) => {
            use std::io::Write;
            let _ = writeln!(std::io::stdout(), "{}", request.out.display()); // no panic on a closed pipe
            ExitCode::SUCCESS
        }
        Err(e) => fail(offer.binary, e),
    }
}

/// Prints `binary: message` on standard error and gives exit status 2.
pub fn fail(binary: &str, message: impl fmt::Display) -> ExitCode {
    eprintln!("{binary}: {message}");
    ExitCode::from(2)
}

impl Request {
    /// The path to write, creating the default `out/` folder when the path
    /// is the binary's own default (a folder named by `--out` must exist).
    pub fn prepare_out(&self) -> Result<&std::path::Path, String> {
        if let (true, Some(dir)) = (self.default_out, self.out.parent()) {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        Ok(&self.out)
    }
}

fn first_line(text: &str) -> String {
    let line = text
        .lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("bad arguments");
    line.trim_start_matches("error: ").to_string()
}

fn request(offer: &Offer, f: &Flags) -> Result<Request, String> {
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
    let fov_default = if scene == SceneName::Skybox {
        90.0
    } else {
        60.0
    };
    let fov = ranged(
        "fov",
        f.fov.unwrap_or(fov_default),
        |x| x > 0.0 && x < 180.0,
        "lie strictly between 0 and 180 degrees",
    )?;
    let tilt = ranged(
        "tilt",
        f.tilt.unwrap_or(60.0),
        |x| x.abs() < 90.0,
        "lie strictly between -90 and 90 degrees",
    )?;
    let distance = ranged(
        "distance",
        f.distance.unwrap_or(3.0),
        |x| x > 0.0 && x <= 1000.0,
        "lie in (0, 1000]",
    )?;
    let pitch = ranged(
        "pitch",
        f.pitch.unwrap_or(20.0),
        |x| x.abs() <= 90.0,
        "lie in [-90, 90] degrees",
    )?;
    let extent = ranged(
        "extent",
        f.extent.unwrap_or(50.0),
        |x| x > 0.0 && x <= 1e6,
        "lie in (0, 1e6]",
    )?;
    let yaw = ranged(
        "yaw",
        f.yaw.unwrap_or(30.0),
        |x| x.abs() <= 3600.0,
        "lie in [-3600, 3600] degrees",
    )?;
    let eta = ranged(
        "eta",
        f.eta.unwrap_or(0.6667),
        |x| x > 0.0 && x <= 10.0,
        "lie in (0, 10]",
    )?;
    let exposure = ranged(
        "exposure",
        f.exposure.unwrap_or(0.0),
        |x| x.abs() <= 20.0,
        "lie in [-20, 20] stops",
    )?;
    let checks_default = if scene == SceneName::Floor { 100 } else { 8 };
    let checks = f.checks.unwrap_or(checks_default);
    if checks == 0 || checks > MAX_CHECKS {
        return Err(format!("--checks {checks}: must lie in 1..={MAX_CHECKS}"));
    }
    let shade_default = if scene == SceneName::Bumps {
        Shade::Lit
    } else {
        Shade::Checker
    };
    let shade = f.shade.unwrap_or(shade_default);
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
    let (out, default_out) = match &f.out {
        Some(p) => (p.clone(), false),
        None => (default_out_path(offer, scene, panel, shade), true),
    };
    Ok(Request {
        scene: scene_request,
        panel,
        shade,
        texture: f.texture.clone(),
        exposure,
        out,
        default_out,
    })
}

fn default_out_path(offer: &Offer, scene: SceneName, panel: Panel, shade: Shade) -> PathBuf {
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

fn size(flag: &str, value: Option<u32>) -> Result<u32, String> {
    let v = value.unwrap_or(512);
    if v == 0 || v > MAX_SIZE {
        return Err(format!("--{flag} {v}: must lie in 1..={MAX_SIZE} pixels"));
    }
    Ok(v)
}

fn ranged(flag: &str, v: f32, ok: impl Fn(f32) -> bool, what: &str) -> Result<f32, String> {
    if v.is_finite() && ok(v) {
        Ok(v)
    } else {
        Err(format!("--{flag} {v}: must {what}"))
    }
}

fn name(s: SceneName) -> &'static str {
    match s {
        SceneName::Quad => "quad",
        SceneName::Floor => "floor",
        SceneName::Skybox => "skybox",
        SceneName::Mirror => "mirror",
        SceneName::Bumps => "bumps",
    }
}

fn shade_name(s: Shade) -> &'static str {
    match s {
        Shade::Checker => "checker",
        Shade::Uv => "uv",
        Shade::Normal => "normal",
        Shade::Lit => "lit",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD_ONLY: Offer = Offer {
        binary: "demo",
        about: "test",
        scenes: &[SceneName::Quad],
    };

    fn invalid(args: &[&str]) -> String {
        match parse(&QUAD_ONLY, args) {
            Err(CliError::Invalid(line)) => line,
            other => panic!("{args:?} gave {other:?}"),
        }
    }

    #[test]
    fn defaults_are_those_of_scenes_md() {
        let r = parse(&QUAD_ONLY, Vec::<&str>::new()).unwrap();
        assert_eq!(r.scene, SceneRequest::Quad(Quad::default()));
        assert_eq!((r.panel, r.shade), (Panel::Both, Shade::Checker));
        assert_eq!(r.out, PathBuf::from("out/demo.png"));
        assert!(r.default_out);
    }

    #[test]
    fn values_are_read() {
        let args = [
            "--width", "333", "--height", "217", "--tilt", "-30", "--fov", "90", "--panel",
            "affine", "--shade", "uv", "--out", "x.png",
        ];
        let r = parse(&QUAD_ONLY, args).unwrap();
        let SceneRequest::Quad(q) = r.scene else {
            panic!()
        };
        assert_eq!(
            (q.width, q.height, q.tilt_deg, q.fov_deg),
            (333, 217, -30.0, 90.0)
        );
        assert_eq!(
            (r.panel, r.shade, r.default_out),
            (Panel::Affine, Shade::Uv, false)
        );
    }

    #[test]
    fn every_bad_input_is_one_line() {
        let cases: &[&[&str]] = &[
            &["--bogus"],
            &["--width"],
            &["--width", "abc"],
            &["--width", "-5"],
            &["--width", "0"],
            &["--width", "100000"],
            &["--checks", "0"],
            &["--tilt", "90"],
            &["--tilt", "-95"],
            &["--tilt", "NaN"],
            &["--fov", "0"],
            &["--fov", "180"],
            &["--distance", "0"],
            &["--distance", "inf"],
            &["--panel", "sideways"],
            &["--shade", "lit"],
            &["--pitch", "10"],
            &["--scene", "floor"],
            &["--cubemap", "sky"],
        ];
        for args in cases {
            let line = invalid(args);
            assert!(
                line.starts_with("demo: ") && !line.contains('\n'),
                "{args:?}: {line:?}"
            );
        }
    }

    #[test]
    fn help_lists_only_what_the_binary_offers() {
        let CliError::Help(text) = parse(&QUAD_ONLY, ["--help"]).unwrap_err() else {
            panic!()
        };
        assert!(text.contains("--tilt") && text.contains("--shade"));
        assert!(
            !text.contains("--pitch") && !text.contains("--cubemap") && !text.contains("--scene")
        );
    }

    #[test]
    fn a_binary_of_several_scenes_takes_their_flags() {
        let offer = Offer {
            binary: "two",
            about: "",
            scenes: &[SceneName::Quad, SceneName::Floor],
        };
        let r = parse(
            &offer,
            ["--scene", "floor", "--pitch", "-10", "--shade", "uv"],
        )
        .unwrap();
        let SceneRequest::Floor(f) = r.scene else {
            panic!()
        };
        assert_eq!((f.pitch_deg, f.checks), (-10.0, 100));
        assert_eq!(r.out, PathBuf::from("out/two-floor-uv.png"));
        assert!(parse(&offer, ["--scene", "floor", "--tilt", "3"]).is_err());
    }
}
