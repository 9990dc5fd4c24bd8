//! The driver's panel against the CPU pipeline's: which pixels differ, and
//! by how much.

use canvas::{Picture, Raster};

/// How two panels of one size differ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Apart {
    /// Pixels in a panel.
    pub pixels: u32,
    /// Pixels whose channels are not all equal.
    pub differ: u32,
    /// The largest difference of one channel, in the panel's own codes
    /// (of 255, or of 65535 for the 16-bit uv panel).
    pub most: u16,
    /// Pixels where one panel shows the background and the other does not
    /// (coverage).
    pub coverage: u32,
}

/// Pixel by pixel: `gl` against `cpu` (the same size and depth), and a
/// picture of where they differ: white where equal, black where coverage
/// differs, red growing with the difference elsewhere.
pub fn apart(
    gl: &Picture,
    cpu: &Picture,
    background: [u16; 3],
) -> Option<(Apart, Raster<[u8; 3]>)> {
    let (w, h) = gl.dimensions();
    if cpu.dimensions() != (w, h) || std::mem::discriminant(gl) != std::mem::discriminant(cpu) {
        return None;
    }
    let scale = match gl {
        Picture::Rgb8(_) => 1.0,
        Picture::Rgb16(_) => 1.0 / 257.0,
    };
    let mut map = Raster::new(w, h, [255u8; 3]);
    let mut a = Apart {
        pixels: w * h,
        differ: 0,
        most: 0,
        coverage: 0,
    };
    for j in 0..h {
        for i in 0..w {
            let (p, q) = (gl.channels(i, j)?, cpu.channels(i, j)?);
            if p == q {
                continue;
            }
            a.differ += 1;
            if (p == background) != (q == background) {
                a.coverage += 1;
                map.set(i, j, [0, 0, 0]);
                continue;
            }
            let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap_or(0);
            a.most = a.most.max(d);
            let t = ((d as f64 * scale) * 16.0).min(255.0) as u8;
            map.set(i, j, [255, 255 - t, 255 - t]);
        }
    }
    Some((a, map))
}
