//! The command line every comparison binary shares (`SCENES.md`, last table).
//!
//! A binary states what it offers in an [`Offer`]; [`parse`] reads the
//! arguments against it and returns a [`Request`], or a [`CliError`]. A flag
//! that the chosen scene does not use, or a value out of range, is an error
//! of one line; [`parse_or_exit`] prints it and ends the program with status 2
//! before anything is drawn or written.

use clap::{CommandFactory, FromArgMatches, Parser, ValueEnum};
use scenes::{
    Convention, Floor, GLASS_ETA, Interpolation, Material, Offer, Quad, SceneName, SceneRequest,
    Shade, Skybox, View,
};
use std::fmt;
use std::path::PathBuf;
use std::process::ExitCode;

/// Largest panel side accepted, in pixels.
pub const MAX_SIZE: u32 = 8192;
/// The most memory a request may take at its peak, in bytes.
pub const MAX_REQUEST_BYTES: u64 = 2_000_000_000;
/// What a request's inputs may take of that: a texture decoded within
/// [`canvas::MAX_TEXTURE_BYTES`] and its 8-bit copy, a normal map, six
/// cube faces.
pub const INPUT_BYTES: u64 = 750_000_000;

/// Largest number of checker squares along a side.
pub const MAX_CHECKS: u32 = 4096;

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
    /// Width of one panel in pixels
    #[arg(long, allow_hyphen_values = true)]
    width: Option<u32>,
    /// Height of one panel in pixels
    #[arg(long, allow_hyphen_values = true)]
    height: Option<u32>,
    /// quad, mirror, bumps: degrees the top edge tips away, in (-90, 90)
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    tilt: Option<Number>,
    /// quad, mirror, bumps: distance from the eye to the quad's centre
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    distance: Option<Number>,
    /// floor, skybox: degrees the view looks down, in [-90, 90]
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pitch: Option<Number>,
    /// floor: half the side of the floor
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    extent: Option<Number>,
    /// Vertical field of view in degrees, in [0.01, 180)
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    fov: Option<Number>,
    /// quad, floor, bumps: squares along each side of the texture
    #[arg(long, allow_hyphen_values = true)]
    checks: Option<u32>,
    /// skybox: degrees the view turns right
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    yaw: Option<Number>,
    /// skybox, mirror: a folder with px.png nx.png py.png ny.png pz.png nz.png (or .hdr, .exr faces), or one horizontal-cross image [default: procedural]
    #[arg(long)]
    cubemap: Option<PathBuf>,
    /// mirror: what the quad is made of [default: mirror]
    #[arg(long, value_enum)]
    material: Option<Material>,
    /// mirror: ratio of refractive indices for glass
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    eta: Option<Number>,
    /// bumps: a tangent-space normal map (PNG, JPEG, GIF, .hdr or .exr; 8 bits a channel after conversion) [default: procedural]
    #[arg(long)]
    normal_map: Option<PathBuf>,
    /// quad, floor: a 2D texture (PNG, JPEG, GIF, Radiance .hdr or OpenEXR .exr) in place of the checkerboard [default: the checkerboard]
    #[arg(long)]
    texture: Option<PathBuf>,
    /// skybox, mirror: an HDR cube map's (Radiance .hdr, OpenEXR .exr) light times 2^EV, then Reinhard's x / (1 + x) and sRGB [default: 0]
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    exposure: Option<Number>,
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
    /// Print the lecture's variables at pixel X,Y (column from the left, row from the bottom) in both panels, instead of drawing
    #[arg(long, value_name = "X,Y")]
    inspect: Option<String>,
    /// With --inspect: one line of JSON
    #[arg(long)]
    json: bool,
}

/// Which flags each scene uses (besides `--scene`, the sizes, `--panel` and `--out`).
fn applies(flag: &str, scene: SceneName) -> bool {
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
fn defaults(offered: &[SceneName]) -> Vec<(&'static str, String)> {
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
fn for_scenes(help: &str, offered: &[SceneName]) -> String {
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
        .filter(|f| !offer.inspects || (f != "inspect" && f != "json"))
        .collect();
    for flag in &hidden {
        cmd = cmd.mut_arg(flag.replace('-', "_"), |a| a.hide(true));
    }
    let longs: Vec<String> = Flags::command()
        .get_arguments()
        .filter_map(|a| a.get_long().map(str::to_string))
        .collect();
    for flag in longs {
        cmd = cmd.mut_arg(flag.replace('-', "_"), |a| {
            let help = a
                .get_help()
                .map(|h| for_scenes(&h.to_string(), offer.scenes));
            match help {
                Some(h) => a.help(h),
                None => a,
            }
        });
    }
    for (flag, default) in defaults(offer.scenes) {
        cmd = cmd.mut_arg(flag, |a| {
            let help = format!("{} [default: {default}]", a.get_help().unwrap_or_default());
            a.help(help)
        });
    }
    // Without the bumps scene, `--shade` is the checker or the uv image only.
    if !offer.scenes.contains(&SceneName::Bumps) {
        cmd = cmd.mut_arg("shade", |a| {
            a.help("Checker colours or the 16-bit uv image [default: checker]")
                .value_parser(clap::builder::TypedValueParser::map(
                    clap::builder::PossibleValuesParser::new(["checker", "uv"]),
                    |n: String| Shade::from_str(&n, false).expect("a possible value"),
                ))
        });
    }
    // `--scene` takes only the scenes this binary draws (its help lists them).
    let scenes = offer.scenes;
    let names: Vec<&'static str> = scenes.iter().map(|s| s.name()).collect();
    cmd = cmd.mut_arg("scene", move |a| {
        a.value_parser(clap::builder::TypedValueParser::map(
            clap::builder::PossibleValuesParser::new(names),
            |n: String| SceneName::from_str(&n, false).expect("a possible value"),
        ))
    });
    let argv =
        std::iter::once(std::ffi::OsString::from(bin)).chain(args.into_iter().map(Into::into));
    let matches = cmd.try_get_matches_from(argv).map_err(|e| match e.kind() {
        clap::error::ErrorKind::DisplayHelp => CliError::Help(e.to_string()),
        _ => CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))),
    })?;
    let flags = Flags::from_arg_matches(&matches)
        .map_err(|e| CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))))?;
    let request = request(offer, &flags).map_err(|m| CliError::Invalid(format!("{bin}: {m}")))?;
    within_memory(offer, &request).map_err(|m| CliError::Invalid(format!("{bin}: {m}")))?;
    Ok(request)
}

/// Refuses, before anything is drawn, a request whose panels would take
/// more than [`MAX_REQUEST_BYTES`] with its inputs: the offer's measured
/// bytes a pixel times the panel's pixels, plus [`INPUT_BYTES`].
fn within_memory(offer: &Offer, request: &Request) -> Result<(), String> {
    let (width, height) = request.view.scene.size();
    let figure = request.panel == Panel::Both;
    let per_pixel = u64::from(if figure {
        offer.memory.figure
    } else {
        offer.memory.panel
    });
    let need = u64::from(width) * u64::from(height) * per_pixel;
    let budget = MAX_REQUEST_BYTES - INPUT_BYTES;
    if need <= budget {
        return Ok(());
    }
    let side = ((budget / per_pixel) as f64).sqrt() as u64;
    let panel = if figure && offer.memory.panel < offer.memory.figure {
        " (or draw one --panel)"
    } else {
        ""
    };
    Err(format!(
        "--width {width} --height {height}: the {} would need about {:.2} GB with its inputs ({per_pixel} bytes a pixel), more than the {} GB a request may take: lower --width and --height to about {side} x {side}{panel}",
        if figure { "figure" } else { "panel" },
        (need + INPUT_BYTES) as f64 / 1e9,
        MAX_REQUEST_BYTES as f64 / 1e9,
    ))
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
                .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(dir)))?;
        }
        Ok(&self.out)
    }
}

/// The first line of clap's message, and the values it lists, if any.
fn first_line(text: &str) -> String {
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let line = lines.next().unwrap_or("bad arguments");
    let line = line.trim_start_matches("error: ").to_string();
    match lines.find(|l| l.starts_with("[possible values:")) {
        Some(values) => format!("{line} {values}"),
        None => line,
    }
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
fn pixel(value: Option<&str>, width: u32, height: u32) -> Result<Option<(u32, u32)>, String> {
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
    let v = value.unwrap_or(Quad::default().width);
    if v == 0 || v > MAX_SIZE {
        return Err(format!("--{flag} {v}: must lie in 1..={MAX_SIZE} pixels"));
    }
    Ok(v)
}

/// A number as typed: refused, as typed, when a 32-bit float cannot hold
/// it (`1e308` would be infinity, `1e-300` zero), so that no message
/// shows a value nobody typed.
fn number(text: &str) -> Result<Number, String> {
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
struct Number {
    value: f32,
    typed: String,
}

/// The value of `--flag` (`default` when not given), if `ok` takes it;
/// else a message that quotes it as typed.
fn ranged(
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

fn name(s: SceneName) -> &'static str {
    s.name()
}

fn shade_name(s: Shade) -> &'static str {
    s.name()
}
