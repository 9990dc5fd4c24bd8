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
    // acos(z) < camera_deg exactly where z > cos(camera_deg): no acos a sample.
    let camera_cos = camera_deg.to_radians().cos();
    let seen = |p: DVec2| {
        probe_direction(p).and_then(|d_camera| {
            if d_camera.z > camera_cos {
                return Some([0, 0, 0]);
            }
            env.sample_nearest(camera * d_camera)
        })
    };
    let pixel = |i: u32, j: u32| {
        let at = |di: f64, dj: f64| {
            DVec2::new(
                2.0 * (i as f64 + di) / size as f64 - 1.0,
                1.0 - 2.0 * (j as f64 + dj) / size as f64,
            )
        };
        let Some(centre) = seen(at(0.5, 0.5)) else {
            return [0, 0, 0];
        };
        // A pixel integrates the light it receives: here the mean of 3 x 3
        // samples on the ball. One sample would alias into speckle at the
        // rim, where the directions behind the ball are squeezed together.
        let (mut sum, mut count) = ([0u32; 3], 0u32);
        for dj in [1.0 / 6.0, 0.5, 5.0 / 6.0] {
            for di in [1.0 / 6.0, 0.5, 5.0 / 6.0] {
                let sample = if (di, dj) == (0.5, 0.5) {
                    Some(centre)
                } else {
                    seen(at(di, dj))
                };
                if let Some(s) = sample {
                    (0..3).for_each(|c| sum[c] += u32::from(s[c]));
                    count += 1;
                }
            }
        }
        sum.map(|s| mean(s, count))
    };
    // Rows on every core (canvas::parallel): the same picture whatever their number.
    let rows = canvas::Raster::new(size, size, ()).par_map(|i, j, ()| pixel(i, size - 1 - j));
    RgbImage::from_raw(size, size, rows.channels_top_down()).expect("size x size pixels")
}

/// `round(sum / count)` for a mean of at most nine 8-bit samples, in
/// integers, halves up as `f64::round` rounds them (a quotient of such
/// small integers is never within `f64`'s error of a half it is not
/// exactly): no call into libm a channel.
fn mean(sum: u32, count: u32) -> u8 {
    ((2 * sum + count) / (2 * count.max(1))) as u8
}

/// Where the mirror ball is in a photograph: its centre `(x, y)` and
/// radius `r`, in pixels, `x` from the left edge and `y` down from the top
/// (as image editors report them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre, from the left edge.
    pub x: f64,
    /// Centre, down from the top edge.
    pub y: f64,
    /// Radius.
    pub r: f64,
}

impl Circle {
    /// The whole (square) image as the ball: a probe cropped to it.
    pub fn whole(photo: &RgbImage) -> Circle {
        let n = photo.width() as f64;
        Circle {
            x: n / 2.0,
            y: n / 2.0,
            r: n / 2.0,
        }
    }

    /// Whether the circle lies inside `photo`, with a radius of at least 4
    /// pixels.
    pub fn fits(&self, photo: &RgbImage) -> bool {
        let (w, h) = (photo.width() as f64, photo.height() as f64);
        [self.x, self.y, self.r].iter().all(|v| v.is_finite())
            && self.r >= 4.0
            && self.x - self.r >= -0.5
            && self.y - self.r >= -0.5
            && self.x + self.r <= w + 0.5
            && self.y + self.r <= h + 0.5
    }

    /// The ball found in a photograph against a plain background: the
    /// bounding box of the pixels that differ (by more than 24 in some
    /// channel) from the top-left corner's colour. `None` when there are
    /// none, or the box is not nearly square (no ball there, or one cut by
    /// the frame); then `--circle` must say where it is.
    pub fn find(photo: &RgbImage) -> Option<Circle> {
        let corner = photo.get_pixel(0, 0).0;
        let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
        for (x, y, p) in photo.enumerate_pixels() {
            if p.0.iter().zip(corner).any(|(a, b)| a.abs_diff(b) > 24) {
                (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            }
        }
        if x0 > x1 {
            return None;
        }
        let (w, h) = ((x1 - x0 + 1) as f64, (y1 - y0 + 1) as f64);
        ((w - h).abs() <= 0.05 * w.max(h)).then(|| Circle {
            x: x0 as f64 + w / 2.0,
            y: y0 as f64 + h / 2.0,
            r: (w + h) / 4.0,
        })
    }
}

/// The photograph's colour for the world direction `d`, the ball being
/// `circle` and the camera's frame `camera` (nearest pixel): the ball's
/// point `p` of the unit disk ([`probe_position`]) is the pixel at
/// `(x + p_x r, y - p_y r)`. `None` where the ball shows nothing (straight
/// behind it).
pub fn seen_in_photo(photo: &RgbImage, circle: Circle, camera: DMat3, d: DVec3) -> Option<[u8; 3]> {
    let p = probe_position(camera.transpose() * d)?;
    let pixel = |c: f64, n: u32| (c.floor() as i64).clamp(0, n as i64 - 1) as u32;
    let i = pixel(circle.x + p.x * circle.r, photo.width());
    let j = pixel(circle.y - p.y * circle.r, photo.height());
    Some(photo.get_pixel(i, j).0)
}

/// The probe's colour for the world direction `d`, for a probe cropped to
/// the ball and taken with the camera frame `camera` ([`seen_in_photo`]).
pub fn seen_in(probe: &RgbImage, camera: DMat3, d: DVec3) -> Option<[u8; 3]> {
    seen_in_photo(probe, Circle::whole(probe), camera, d)
}

/// A cube map of `size` from one probe taken with the camera frame `camera`.
pub fn cube_from_probe(probe: &RgbImage, camera: DMat3, size: u32) -> CubeMap {
    cube_from_photo(probe, Circle::whole(probe), camera, size)
}

/// A cube map of `size` from a photograph of a mirror ball at `circle`,
/// taken with the camera frame `camera`.
pub fn cube_from_photo(photo: &RgbImage, circle: Circle, camera: DMat3, size: u32) -> CubeMap {
    CubeMap::from_directions(size, |d| {
        seen_in_photo(photo, circle, camera, d).unwrap_or([0, 0, 0])
    })
}

/// Slide 35's question, answered: the camera shows in the middle of every
/// probe (it is in the one direction the ball's centre reflects), and the
/// directions behind the ball are squeezed into its rim. A second probe
/// photographed from 90° away sees both of those regions well, near the
/// middle of its radius. So take each direction `d` from probe `a` when
/// it lies between [`CLEAR_OF_CAMERA_DEG`] and [`CLEAR_OF_RIM_DEG`] from
/// `a`'s camera, and from `b` otherwise.
pub fn combine(a: (&RgbImage, DMat3), b: (&RgbImage, DMat3), size: u32) -> CubeMap {
    combine_photos(
        (a.0, Circle::whole(a.0), a.1),
        (b.0, Circle::whole(b.0), b.1),
        size,
    )
}

/// [`combine`] for two photographs, each with its ball's circle.
pub fn combine_photos(
    a: (&RgbImage, Circle, DMat3),
    b: (&RgbImage, Circle, DMat3),
    size: u32,
) -> CubeMap {
    CubeMap::from_directions(size, |d| {
        let from_a_camera = d.dot(a.2.z_axis).clamp(-1.0, 1.0).acos().to_degrees();
        let (photo, circle, camera) =
            if (CLEAR_OF_CAMERA_DEG..=CLEAR_OF_RIM_DEG).contains(&from_a_camera) {
                a
            } else {
                b
            };
        seen_in_photo(photo, circle, camera, d).unwrap_or([0, 0, 0])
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

#[cfg(test)]
mod tests {
    /// The integer mean is `f64::round`'s, for every sum of up to nine samples.
    #[test]
    fn mean_rounds_as_f64_round() {
        for count in 1..=9u32 {
            for sum in 0..=255 * count {
                let f64_round = ((sum as f64) / count as f64).round() as u8;
                assert_eq!(super::mean(sum, count), f64_round, "{sum} / {count}");
            }
        }
    }
}
