//! Mipmapped checkerboard textures, for sampling at grazing angles: a
//! mipmap keeps the texture at every halved size, and trilinear filtering
//! reads the level whose texels are about a pixel big, chosen from the
//! screen-space differences of `(u, v)`.

use crate::{Raster, UvBuffer};
use glam::Vec2;

/// A square texture and its mipmap: level 0 is the texture, each next
/// level the one before with every 2 x 2 block averaged, down to 1 x 1.
pub struct Mipmap {
    levels: Vec<Raster<[f32; 3]>>,
}

impl Mipmap {
    /// The checkerboard of `checks` squares a side as a `size` x `size`
    /// texture (`size` a power of two), with its mipmap.
    pub fn checkerboard(size: u32, checks: u32) -> Self {
        let mut level = Raster::new(size, size, [0f32; 3]);
        for j in 0..size {
            for i in 0..size {
                let uv = Vec2::new(
                    (i as f32 + 0.5) / size as f32,
                    (j as f32 + 0.5) / size as f32,
                );
                level.set(i, j, crate::checker(uv, checks).map(f32::from));
            }
        }
        Self::from_level(level)
    }

    /// A texture read from a file (any size), with its mipmap: each level
    /// half the one before in each direction (at least 1), every 2 x 2
    /// block averaged (an odd last row or column is clamped).
    pub fn from_texture(texture: &Raster<[u8; 3]>) -> Self {
        Self::from_level(texture.map(|p| p.map(f32::from)))
    }

    fn from_level(level: Raster<[f32; 3]>) -> Self {
        let mut levels = vec![level];
        loop {
            let prev = levels.last().expect("a level");
            if prev.width() == 1 && prev.height() == 1 {
                break;
            }
            let (w, h) = ((prev.width() / 2).max(1), (prev.height() / 2).max(1));
            let mut next = Raster::new(w, h, [0f32; 3]);
            for j in 0..h {
                for i in 0..w {
                    let at = |a: u32, b: u32| {
                        prev.get(
                            (2 * i + a).min(prev.width() - 1),
                            (2 * j + b).min(prev.height() - 1),
                        )
                    };
                    let (p, q, r, s) = (at(0, 0), at(1, 0), at(0, 1), at(1, 1));
                    next.set(i, j, [0, 1, 2].map(|c| (p[c] + q[c] + r[c] + s[c]) / 4.0));
                }
            }
            levels.push(next);
        }
        Mipmap { levels }
    }

    /// Level 0's nearest texel.
    pub fn nearest(&self, uv: Vec2) -> [f32; 3] {
        let t = &self.levels[0];
        let texel = |x: f32, n: u32| ((x * n as f32).floor().max(0.0) as u32).min(n - 1);
        t.get(texel(uv.x, t.width()), texel(uv.y, t.height()))
    }

    /// The four texel centres around `uv` on `level`, blended by distance.
    pub fn bilinear(&self, level: usize, uv: Vec2) -> [f32; 3] {
        let t = &self.levels[level.min(self.levels.len() - 1)];
        let (x, y) = (
            uv.x * t.width() as f32 - 0.5,
            uv.y * t.height() as f32 - 0.5,
        );
        let (i, j) = (floor(x), floor(y));
        let (fx, fy) = (x - i as f32, y - j as f32);
        let (w, h) = (t.width() as i32, t.height() as i32);
        let texels = t.pixels();
        let at = |a: i32, b: i32| texels[(b.clamp(0, h - 1) * w + a.clamp(0, w - 1)) as usize];
        let (p, q, r, s) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
        let blend = |c: usize| {
            let low = p[c] + fx * (q[c] - p[c]);
            let high = r[c] + fx * (s[c] - r[c]);
            low + fy * (high - low)
        };
        [blend(0), blend(1), blend(2)]
    }

    /// Trilinear: bilinear on the two levels around `lod`, blended.
    pub fn trilinear(&self, lod: f32, uv: Vec2) -> [f32; 3] {
        let lod = lod.clamp(0.0, (self.levels.len() - 1) as f32);
        let l0 = lod as usize; // lod >= 0: truncating is flooring
        let f = lod - l0 as f32;
        let (a, b) = (self.bilinear(l0, uv), self.bilinear(l0 + 1, uv));
        let blend = |c: usize| a[c] + f * (b[c] - a[c]);
        [blend(0), blend(1), blend(2)]
    }

    /// The texture's (longer) side at level 0.
    pub fn size(&self) -> u32 {
        self.levels[0].width().max(self.levels[0].height())
    }
}

/// `floor(x)` as an integer, without a call into libm per texel (`x`
/// within `i32`'s range; NaN gives 0).
fn floor(x: f32) -> i32 {
    let t = x as i32;
    t - (x < t as f32) as i32
}

/// The level of detail at pixel `(i, j)`: `log2` of how many texels one
/// pixel step covers, from the differences of `uv` to the neighbouring
/// pixels (a GPU takes them over 2 x 2 pixel quads).
pub fn lod(uv: &UvBuffer, i: u32, j: u32, size: u32) -> Option<f32> {
    let (dx, dy) = uv_steps(uv, i, j)?;
    Some(level_of_detail(dx, dy, size))
}

/// The steps of `uv` from pixel `(i, j)` to its neighbour across, `dx`,
/// and up, `dy` (forward, or backward at the panel's edge or where the
/// neighbour is not covered: only their lengths count); zero where
/// neither neighbour is covered. `None` where `(i, j)` itself is not.
pub fn uv_steps(uv: &UvBuffer, i: u32, j: u32) -> Option<(Vec2, Vec2)> {
    let here = uv.get(i, j)?;
    let at = |di: i32, dj: i32| -> Option<Vec2> {
        let (a, b) = (i as i32 + di, j as i32 + dj);
        if a < 0 || b < 0 || a >= uv.width() as i32 || b >= uv.height() as i32 {
            return None;
        }
        uv.get(a as u32, b as u32)
    };
    Some(steps(here, [at(1, 0), at(-1, 0)], [at(0, 1), at(0, -1)]))
}

/// [`uv_steps`] from `uv` at the pixel and at its neighbours `across`
/// (right, left) and `up` (above, below); `None`: outside the panel or
/// not covered.
pub fn steps(here: Vec2, across: [Option<Vec2>; 2], up: [Option<Vec2>; 2]) -> (Vec2, Vec2) {
    let step = |[forward, backward]: [Option<Vec2>; 2]| {
        forward.or(backward).map_or(Vec2::ZERO, |t| t - here)
    };
    (step(across), step(up))
}

/// `λ = max(0, log2(ρ))` with `ρ = max(|dx|, |dy|) size`: the mipmap
/// level for uv steps `dx`, `dy` on a texture `size` texels a side.
pub fn level_of_detail(dx: Vec2, dy: Vec2, size: u32) -> f32 {
    let rho = dx.length().max(dy.length()) * size as f32;
    rho.max(1e-6).log2().max(0.0)
}
