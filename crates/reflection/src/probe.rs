//! Light probes (slides 34-36): a mirrored ball photographed from afar,
//! to a cube map and back.
//!
//! Seen orthographically along `-z`, the ball's pixel `(u, v)` of the unit
//! disk has the normal `n = (u, v, √(1 - u² - v²))`, and reflects towards
//! the camera whatever lies in the direction `B((0, 0, 1))` about `n`. The
//! direction `d` is therefore seen at `(d_x, d_y) / √(2 (1 + d_z))`: the
//! whole sphere of directions on one disk, all but `-z` itself (the rim).

use crate::bounce;
use canvas::Raster;
use cubemap::CubeMap;
use glam::{DMat3, DVec2, DVec3};
use image::RgbImage;

/// The direction the ball shows at `(u, v)`, `None` off the ball.
pub fn probe_direction(p: DVec2) -> Option<DVec3> {
    let r2 = p.length_squared();
    (r2 <= 1.0).then(|| bounce(DVec3::Z, DVec3::new(p.x, p.y, (1.0 - r2).sqrt())))
}

/// Where on the ball the direction `d` is seen: `(d_x, d_y) / √(2 (1 + d_z))`
/// for a unit `d`; `None` for `d = -z` (it would be the whole rim).
pub fn probe_position(d: DVec3) -> Option<DVec2> {
    let d = d.try_normalize()?;
    let q = 2.0 * (1.0 + d.z);
    (q > 1e-12).then(|| d.truncate() / q.sqrt())
}

/// The probe image, `size × size`, of the environment `env` seen from a
/// camera whose frame is `camera` (its columns are the camera's right,
/// up and backward axes in world space, so the camera itself is at
/// `camera · (0, 0, 1)`). A camera of angular radius `camera_deg` shows
/// (black) at the ball's centre, reflected, as real probes show the
/// photographer. Pixels off the ball are black; each pixel on it is the
/// mean of 3 × 3 samples.
pub fn photograph(env: &CubeMap, camera: DMat3, size: u32, camera_deg: f64) -> RgbImage {
    let seen = |p: DVec2| {
        probe_direction(p).and_then(|d_camera| {
            if d_camera.z.acos().to_degrees() < camera_deg {
                return Some([0, 0, 0]);
            }
            env.sample_nearest(camera * d_camera)
        })
    };
    RgbImage::from_fn(size, size, |i, j| {
        let at = |di: f64, dj: f64| {
            DVec2::new(
                2.0 * (i as f64 + di) / size as f64 - 1.0,
                1.0 - 2.0 * (j as f64 + dj) / size as f64,
            )
        };
        if seen(at(0.5, 0.5)).is_none() {
            return image::Rgb([0, 0, 0]);
        }
        // A pixel integrates the light it receives: here the mean of 3 x 3
        // samples on the ball. One sample would alias into speckle at the
        // rim, where the directions behind the ball are squeezed together.
        let samples: Vec<[u8; 3]> = [1.0 / 6.0, 0.5, 5.0 / 6.0]
            .iter()
            .flat_map(|&dj| [1.0 / 6.0, 0.5, 5.0 / 6.0].map(|di| (di, dj)))
            .filter_map(|(di, dj)| seen(at(di, dj)))
            .collect();
        let mean = |c: usize| {
            let sum: u32 = samples.iter().map(|s| s[c] as u32).sum();
            ((sum as f64) / samples.len() as f64).round() as u8
        };
        image::Rgb([mean(0), mean(1), mean(2)])
    })
}

/// The probe's colour for the world direction `d`, for a probe taken by a
/// camera with frame `camera` (nearest pixel); `None` where the probe has
/// nothing (straight behind the ball).
pub fn seen_in(probe: &RgbImage, camera: DMat3, d: DVec3) -> Option<[u8; 3]> {
    let p = probe_position(camera.transpose() * d)?;
    let n = probe.width() as f64;
    let i = (((p.x + 1.0) / 2.0 * n).floor() as i64).clamp(0, n as i64 - 1) as u32;
    let j = (((1.0 - p.y) / 2.0 * n).floor() as i64).clamp(0, probe.height() as i64 - 1) as u32;
    Some(probe.get_pixel(i, j).0)
}

/// A cube map of `size` from one probe taken with the camera frame `camera`.
pub fn cube_from_probe(probe: &RgbImage, camera: DMat3, size: u32) -> CubeMap {
    CubeMap::from_directions(size, |d| seen_in(probe, camera, d).unwrap_or([0, 0, 0]))
}

/// Slide 35's question, answered: the camera shows in the middle of every
/// probe (it is in the one direction the ball's centre reflects), and the
/// directions behind the ball are squeezed into its rim. A second probe
/// photographed from 90° away sees both of those regions well, near the
/// middle of its radius. So take each direction `d` from probe `a` when
/// it lies between [`CLEAR_OF_CAMERA_DEG`] and [`CLEAR_OF_RIM_DEG`] from
/// `a`'s camera, and from `b` otherwise.
pub fn combine(a: (&RgbImage, DMat3), b: (&RgbImage, DMat3), size: u32) -> CubeMap {
    CubeMap::from_directions(size, |d| {
        let from_a_camera = d.dot(a.1.z_axis).clamp(-1.0, 1.0).acos().to_degrees();
        let (probe, camera) = if (CLEAR_OF_CAMERA_DEG..=CLEAR_OF_RIM_DEG).contains(&from_a_camera) {
            a
        } else {
            b
        };
        seen_in(probe, camera, d).unwrap_or([0, 0, 0])
    })
}

/// Directions closer than this to a probe's camera may show the camera.
pub const CLEAR_OF_CAMERA_DEG: f64 = 30.0;
/// Directions farther than this from a probe's camera lie near its rim.
pub const CLEAR_OF_RIM_DEG: f64 = 135.0;

/// The mirror ball of a probe as a raster, for figures (row 0 at the bottom).
pub fn as_raster(probe: &RgbImage) -> Raster<[u8; 3]> {
    let (w, h) = probe.dimensions();
    let mut r = Raster::new(w, h, [0u8; 3]);
    for (x, y, p) in probe.enumerate_pixels() {
        r.set(x, h - 1 - y, p.0);
    }
    r
}
