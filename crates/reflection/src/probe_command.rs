//! `cargo run -p reflection -- probe PHOTO --out DIR`: a photograph of a
//! mirror ball (slides 34-36) turned into a cube map folder that
//! `--cubemap DIR` reads at once: the six faces `px.png` ... `nz.png` and
//! the horizontal cross `cross.png`.

use clap::Parser;
use cubemap::CubeMap;
use glam::DMat3;
use reflection::probe::{Circle, combine_photos, cube_from_photo};
use std::path::{Path, PathBuf};

/// The camera: it looks at the ball along `-z`, `+y` up, so the cube map's
/// `+z` is behind the photographer and `-z` behind the ball. A second
/// photograph is taken from 90 degrees to the right of the first
/// (turned about `y`, as `reflection::probe::combine` takes it).
#[derive(Parser, Debug)]
#[command(
    name = "reflection probe",
    about = "A photograph of a mirror ball (PNG or JPEG) to a cube map: six faces and a cross in --out",
    after_help = "The camera looks at the ball along -z with +y up: the map's +z is behind the camera, -z behind the ball, where the ball's rim holds it and resolution runs out. A second photograph (--second), taken 90 degrees to the right, replaces the camera and the rim (slide 36)."
)]
struct Args {
    /// The photograph of the ball, seen from afar
    photo: PathBuf,
    /// The folder for px.png nx.png py.png ny.png pz.png nz.png and cross.png (created if missing)
    #[arg(long)]
    out: PathBuf,
    /// Where the ball is: centre and radius in pixels, X from the left, Y down from the top [default: found against a plain background]
    #[arg(long, value_parser = circle)]
    circle: Option<Circle>,
    /// A second photograph, taken 90 degrees to the right of the first
    #[arg(long)]
    second: Option<PathBuf>,
    /// Where the ball is in the second photograph [default: found]
    #[arg(long, value_parser = circle)]
    second_circle: Option<Circle>,
    /// Side of each cube face in texels, 1 to 2048
    #[arg(long, default_value_t = 256)]
    size: u32,
    /// An HDR photograph's (Radiance .hdr, OpenEXR .exr) light times 2^EV, then Reinhard's x / (1 + x) and sRGB
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    exposure: f32,
}

fn circle(text: &str) -> Result<Circle, String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{text}: expected X,Y,R (three numbers)"))?;
    match v[..] {
        [x, y, r] if r > 0.0 => Ok(Circle { x, y, r }),
        _ => Err(format!("{text}: expected X,Y,R with R > 0")),
    }
}

/// A number for a message: as it is when short, else in six significant
/// digits (`1e300` is not 301 digits).
fn short(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= 12 {
        plain
    } else {
        format!("{x:.6e}")
    }
}

/// A photograph, as an image with row 0 at the top.
fn read_photo(path: &Path, ev: f32) -> Result<image::RgbImage, String> {
    let r = canvas::read_texture_exposed(path, "photograph", ev)?;
    let (w, h) = (r.width(), r.height());
    Ok(image::RgbImage::from_fn(w, h, |x, y| {
        image::Rgb(r.get(x, h - 1 - y))
    }))
}

/// The photograph at `path` and its ball.
fn ball(path: &Path, given: Option<Circle>, ev: f32) -> Result<(image::RgbImage, Circle), String> {
    let photo = read_photo(path, ev)?;
    let circle = match given {
        Some(c) => c,
        None => Circle::find(&photo).ok_or_else(|| {
            format!(
                "{}: no ball found against a plain background; give --circle X,Y,R",
                canvas::quoted(path)
            )
        })?,
    };
    if circle.r < 4.0 {
        return Err(format!(
            "{}: the ball's radius {} is under 4 pixels: too small to hold an environment",
            canvas::quoted(path),
            short(circle.r)
        ));
    }
    if !circle.fits(&photo) {
        return Err(format!(
            "{}: the circle {},{},{} does not lie inside the {}x{} photograph",
            canvas::quoted(path),
            short(circle.x),
            short(circle.y),
            short(circle.r),
            photo.width(),
            photo.height()
        ));
    }
    Ok((photo, circle))
}

/// Runs the command on `args` (after `probe`); the paths written, or a
/// one-line error. Nothing is written unless everything was read.
pub fn run(args: Vec<std::ffi::OsString>) -> Result<Vec<PathBuf>, String> {
    let argv = std::iter::once("reflection probe".into()).chain(args);
    let a = Args::try_parse_from(argv).map_err(|e| {
        if e.use_stderr() {
            // One line: clap's first, and the names it lists under it.
            let text = e.to_string();
            let mut lines = text.lines().take_while(|l| !l.starts_with("Usage:"));
            let first = lines.next().unwrap_or("bad arguments");
            let first = first.trim_start_matches("error: ");
            let listed: Vec<&str> = lines
                .map(str::trim)
                .filter(|l| !l.is_empty() && !l.starts_with("tip:"))
                .collect();
            match listed.is_empty() {
                true => first.to_string(),
                false => format!("{first} {}", listed.join(", ")),
            }
        } else {
            print!("{e}");
            String::new()
        }
    })?;
    if !(1..=2048).contains(&a.size) {
        return Err(format!("--size {}: must lie in 1..=2048", a.size));
    }
    if a.second_circle.is_some() && a.second.is_none() {
        return Err("--second-circle needs --second".into());
    }
    if !(a.exposure.is_finite() && a.exposure.abs() <= 20.0) {
        return Err(format!(
            "--exposure {}: must lie in [-20, 20] stops",
            a.exposure
        ));
    }
    // Stopped half-way (Ctrl-C, SIGTERM, SIGHUP), it leaves nothing of its own.
    command::remove_unfinished_on_signal();
    let (first, circle) = ball(&a.photo, a.circle, a.exposure)?;
    let front = DMat3::IDENTITY;
    let map: CubeMap = match &a.second {
        None => cube_from_photo(&first, circle, front, a.size),
        Some(path) => {
            let (second, second_circle) = ball(path, a.second_circle, a.exposure)?;
            let side = DMat3::from_rotation_y(std::f64::consts::FRAC_PI_2);
            combine_photos(
                (&first, circle, front),
                (&second, second_circle, side),
                a.size,
            )
        }
    };
    write_all(&a.out, &map)
}

/// Writes the six faces and the cross into `out`, all or nothing: every
/// place is checked first, the seven files are written into a staging
/// folder inside `out` (removed on an error or a signal), then moved in.
/// A failed run leaves no folder it created.
fn write_all(out: &Path, map: &CubeMap) -> Result<Vec<PathBuf>, String> {
    let mut pictures: Vec<(String, image::RgbImage)> = cubemap::Face::ALL
        .iter()
        .map(|f| (f.file_name().to_string(), map.face_image(*f).clone()))
        .collect();
    pictures.push(("cross.png".to_string(), map.to_cross([0, 0, 0])));
    if out.exists() && !out.is_dir() {
        return Err(format!(
            "cannot write into {}: it is not a folder",
            canvas::quoted(out)
        ));
    }
    for (name, _) in &pictures {
        let path = out.join(name);
        if std::fs::symlink_metadata(&path).is_ok_and(|m| !m.is_file()) {
            return Err(format!(
                "cannot write {}: something that is not a regular file is there",
                canvas::quoted(&path)
            ));
        }
    }
    let created = !out.exists();
    std::fs::create_dir_all(out)
        .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(out)))?;
    // A folder this run made goes too if a signal stops it before the end.
    let _made = created.then(|| canvas::unfinished::Unfinished::new(out));
    let written = stage_and_move(out, pictures);
    if written.is_err() && created {
        let _ = std::fs::remove_dir(out);
    }
    written
}

/// Removes what a killed probe left in `out`: a staging folder of a run
/// that has ended holding nothing but the pictures a probe writes and
/// their temporaries (`canvas::unfinished::remove_stale_folders`).
fn sweep_stale_staging(out: &Path, pictures: &[(String, image::RgbImage)]) {
    canvas::unfinished::remove_stale_folders(out, ".probe-new-", |n| {
        pictures.iter().any(|(p, _)| p == n) || n.starts_with('.') && n.ends_with(".tmp")
    });
}

fn stage_and_move(
    out: &Path,
    pictures: Vec<(String, image::RgbImage)>,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out)
        .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(out)))?;
    sweep_stale_staging(out, &pictures);
    let staging = tempfile::Builder::new()
        .prefix(&format!(".probe-new-{}-", std::process::id()))
        .tempdir_in(out)
        .map_err(|e| format!("cannot write in {}: {e}", canvas::quoted(out)))?;
    let _listed = canvas::unfinished::Unfinished::new(staging.path());
    for (name, picture) in &pictures {
        canvas::Picture::Rgb8(picture.clone())
            .save(&staging.path().join(name))
            .map_err(|e| e.to_string())?;
    }
    let mut written = Vec::new();
    for (name, _) in &pictures {
        let path = out.join(name);
        std::fs::rename(staging.path().join(name), &path)
            .map_err(|e| format!("cannot write {}: {e}", canvas::quoted(&path)))?;
        written.push(path);
    }
    Ok(written)
}
