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
    if !circle.fits(&photo) {
        return Err(format!(
            "{}: the circle {},{},{} does not lie inside the {}x{} photograph",
            canvas::quoted(path),
            circle.x,
            circle.y,
            circle.r,
            photo.width(),
            photo.height()
        ));
    }
    Ok((photo, circle))
}

/// Runs the command on `args` (after `probe`); the paths written, or a
/// one-line error. Nothing is written unless everything was read.
pub fn run(args: Vec<String>) -> Result<Vec<PathBuf>, String> {
    let argv = std::iter::once("reflection probe".to_string()).chain(args);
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
    std::fs::create_dir_all(&a.out)
        .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(&a.out)))?;
    let mut written = Vec::new();
    for f in cubemap::Face::ALL {
        let path = a.out.join(f.file_name());
        canvas::Picture::Rgb8(map.face_image(f).clone())
            .save(&path)
            .map_err(|e| e.to_string())?;
        written.push(path);
    }
    let cross = a.out.join("cross.png");
    canvas::Picture::Rgb8(map.to_cross([0, 0, 0]))
        .save(&cross)
        .map_err(|e| e.to_string())?;
    written.push(cross);
    Ok(written)
}
