//! Mipmapped checkerboard textures, for sampling at grazing angles: a
//! mipmap keeps the texture at every halved size, and trilinear filtering
//! reads the level whose texels are about a pixel big, chosen from the
//! screen-space differences of `(u, v)`.

use crate::Raster;
use glam::{Vec2, Vec4};

/// A square texture and its mipmap: level 0 is the texture, each next
/// level the one before with every 2 x 2 block averaged, down to 1 x 1.
///
/// Each texel is kept as a [`Vec4`], red, green, blue and a zero, so that
/// a blend is one operation on four lanes instead of three on scalars:
/// each lane does exactly the scalar arithmetic (the same `f32`
/// operations in the same order), so the colours are the same bits.
pub struct Mipmap {
    levels: Vec<Raster<Vec4>>,
}

/// A colour in a texel's lanes.
#[inline]
fn lanes([r, g, b]: [f32; 3]) -> Vec4 {
    Vec4::new(r, g, b, 0.0)
}

/// A texel's colour.
#[inline]
fn rgb(t: Vec4) -> [f32; 3] {
    [t.x, t.y, t.z]
}

impl Mipmap {
    /// The checkerboard of `checks` squares a side as a `size` x `size`
    /// texture (`size` a power of two), with its mipmap.
    pub fn checkerboard(size: u32, checks: u32) -> Self {
        let mut level = Raster::new(size, size, Vec4::ZERO);
        for j in 0..size {
            for (i, texel) in level.row_mut(j).iter_mut().enumerate() {
                let uv = Vec2::new(
                    (i as f32 + 0.5) / size as f32,
                    (j as f32 + 0.5) / size as f32,
                );
                *texel = lanes(crate::checker(uv, checks).map(f32::from));
            }
        }
        Self::from_level(level)
    }

    /// A texture read from a file (any size), with its mipmap: each level
    /// half the one before in each direction (at least 1), every 2 x 2
    /// block averaged (an odd last row or column is clamped).
    pub fn from_texture(texture: &Raster<[u8; 3]>) -> Self {
        Self::from_level(texture.map(|p| lanes(p.map(f32::from))))
    }

    fn from_level(level: Raster<Vec4>) -> Self {
        let mut levels = vec![level];
        loop {
            let prev = levels.last().expect("a level");
            if prev.width() == 1 && prev.height() == 1 {
                break;
            }
            let (w, h) = ((prev.width() / 2).max(1), (prev.height() / 2).max(1));
            let mut next = Raster::new(w, h, Vec4::ZERO);
            for j in 0..h {
                for i in 0..w {
                    let at = |a: u32, b: u32| {
                        prev.get(
                            (2 * i + a).min(prev.width() - 1),
                            (2 * j + b).min(prev.height() - 1),
                        )
                    };
                    let (p, q, r, s) = (at(0, 0), at(1, 0), at(0, 1), at(1, 1));
                    next.set(i, j, (p + q + r + s) / 4.0);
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
        rgb(t.get(texel(uv.x, t.width()), texel(uv.y, t.height())))
    }

    /// The four texel centres around `uv` on `level`, blended by distance.
    #[inline]
    pub fn bilinear(&self, level: usize, uv: Vec2) -> [f32; 3] {
        rgb(self.bilinear_read(level, uv, true))
    }

    /// [`Mipmap::bilinear`] at four points, `uv[n]` giving lane `n`: each
    /// step taken for all four before the next, so that the four chains of
    /// dependent operations (scale, floor, index, read, blend) run side by
    /// side instead of one after the other. Each lane's operations are
    /// [`Mipmap::bilinear`]'s, so the same bits.
    #[inline(always)]
    pub fn bilinear_lanes(&self, level: usize, uv: [Vec2; 4]) -> [[f32; 3]; 4] {
        let read = self.read_lanes(level, uv);
        four(
            #[inline(always)]
            |n| rgb(read[n]),
        )
    }

    /// [`Mipmap::bilinear_lanes`], the colours in their lanes.
    #[inline(always)]
    fn read_lanes(&self, level: usize, uv: [Vec2; 4]) -> [Vec4; 4] {
        let t = self.level(level);
        let places = places_four(t, uv).unwrap_or_else(
            #[inline(always)]
            || {
                four(
                    #[inline(always)]
                    |n| place(t, uv[n]),
                )
            },
        );
        let texels = four(
            #[inline(always)]
            |n| four_texels(t, places[n], true),
        );
        four(
            #[inline(always)]
            |n| blend(texels[n], places[n]),
        )
    }

    /// [`Mipmap::trilinear`] at four points, `lod[n]` and `uv[n]` giving
    /// lane `n`: where all four read the same two levels, each read four
    /// lanes at once ([`Mipmap::bilinear_lanes`]), else each point alone.
    /// Each lane's operations are [`Mipmap::trilinear`]'s: the same bits.
    #[inline(always)]
    pub fn trilinear_lanes(&self, lod: [f32; 4], uv: [Vec2; 4]) -> [[f32; 3]; 4] {
        let top = (self.levels.len() - 1) as f32;
        let lod = four(
            #[inline(always)]
            |n| lod[n].clamp(0.0, top),
        );
        // lod >= 0: truncating is flooring.
        let l0 = lod[0] as u32 as usize;
        if lod.iter().any(|&l| l as u32 as usize != l0) {
            return four(|n| self.trilinear(lod[n], uv[n]));
        }
        let f = four(
            #[inline(always)]
            |n| lod[n] - l0 as f32,
        );
        let a = self.read_lanes(l0, uv);
        if f.iter().all(|&f| f == 0.0) {
            return four(
                #[inline(always)]
                |n| rgb(a[n]),
            );
        }
        let b = self.read_lanes(l0 + 1, uv);
        four(
            #[inline(always)]
            |n| match f[n] {
                0.0 => rgb(a[n]), // a + 0 (b - a): the next level does not count
                f => rgb(a[n] + f * (b[n] - a[n])),
            },
        )
    }

    /// Level `level`, or the last one past it.
    #[inline(always)]
    fn level(&self, level: usize) -> &Raster<Vec4> {
        &self.levels[level.min(self.levels.len() - 1)]
    }

    /// [`Mipmap::bilinear`], with `rows` the four texels read from two
    /// rows where all four are inside the level, else (and always without
    /// `rows`: the tests' reference) each index clamped: the same texels.
    #[inline(always)]
    fn bilinear_read(&self, level: usize, uv: Vec2, rows: bool) -> Vec4 {
        let t = self.level(level);
        let p = place(t, uv);
        blend(four_texels(t, p, rows), p)
    }

    /// Trilinear: bilinear on the two levels around `lod`, blended.
    #[inline]
    pub fn trilinear(&self, lod: f32, uv: Vec2) -> [f32; 3] {
        let lod = lod.clamp(0.0, (self.levels.len() - 1) as f32);
        let l0 = lod as u32 as usize; // lod >= 0: truncating is flooring
        let f = lod - l0 as f32;
        let a = self.bilinear_read(l0, uv, true);
        if f == 0.0 {
            return rgb(a); // a + 0 (b - a): the next level does not count
        }
        let b = self.bilinear_read(l0 + 1, uv, true);
        rgb(a + f * (b - a))
    }

    /// How many levels: level 0, the texture, down to 1 x 1.
    pub fn levels(&self) -> usize {
        self.levels.len()
    }

    /// Level `k` as 8-bit colours, each channel rounded (what a program
    /// uploads to a GPU as level `k`); `None` past the last.
    pub fn level_rgb8(&self, k: usize) -> Option<Raster<[u8; 3]>> {
        let byte = |x: f32| (x.clamp(0.0, 255.0) + 0.5) as u8;
        self.levels
            .get(k)
            .map(|l| l.map(|t| [byte(t.x), byte(t.y), byte(t.z)]))
    }

    /// The texture's (longer) side at level 0.
    pub fn size(&self) -> u32 {
        self.levels[0].width().max(self.levels[0].height())
    }
}

/// A filtered colour's channels as bytes: each `(x.clamp(0, 255) + 1/2)`
/// truncated (NaN to 0), the three in the lanes of one vector.
#[inline(always)]
pub fn rgb_bytes([r, g, b]: [f32; 3]) -> [u8; 3] {
    // max puts NaN to 0 (its second operand), as clamp then `as u8` do.
    let x = Vec4::new(r, g, b, 0.0)
        .max(Vec4::ZERO)
        .min(Vec4::splat(255.0))
        + Vec4::splat(0.5);
    // In [0.5, 255.5]: one truncating conversion of the four lanes is `as u8`'s.
    let [r, g, b, _] = wide::f32x4::from(x.to_array()).fast_trunc_int().to_array();
    [r as u8, g as u8, b as u8]
}

/// `[f(0), f(1), f(2), f(3)]`, written out (an array's `map` is not
/// always inlined).
#[inline(always)]
fn four<T>(f: impl Fn(usize) -> T) -> [T; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// Where a bilinear read at `(u, v)` falls on a level: the texel centre
/// `(i + 1/2, j + 1/2)` below and left of it, and how far past it, `(fx, fy)`.
#[derive(Clone, Copy)]
struct Place {
    i: i32,
    j: i32,
    fx: f32,
    fy: f32,
}

/// [`Place`] of `uv` on `t`: `x = u w - 1/2`, `i = floor(x)`, `fx = x - i`
/// (and the same in `v`).
#[inline(always)]
fn place(t: &Raster<Vec4>, uv: Vec2) -> Place {
    let (x, y) = (
        uv.x * t.width() as f32 - 0.5,
        uv.y * t.height() as f32 - 0.5,
    );
    let (i, j) = (floor(x), floor(y));
    Place {
        i,
        j,
        fx: x - i as f32,
        fy: y - j as f32,
    }
}

/// [`place`] of four points, `uv[n]` giving lane `n`, in a vector's lanes,
/// two points a vector as they are stored: each lane does `place`'s
/// operations (the same product and difference, the same truncation and
/// comparison), so the same places. `None` where a coordinate is NaN or
/// `2^30` or more in magnitude, past which a lane's truncation is not
/// `floor`'s: those four are for `place` itself.
#[inline(always)]
fn places_four(t: &Raster<Vec4>, uv: [Vec2; 4]) -> Option<[Place; 4]> {
    use wide::f32x4;
    let size = [t.width() as f32, t.height() as f32];
    let [ab, cd] = crate::texture::scaled_pairs(uv, size, 0.5)?;
    // floor(x) = t - (x < t), t = x truncated; then x - floor(x).
    let places = |x: f32x4| {
        let t = x.fast_trunc_int();
        let below = x.simd_lt(t.round_float());
        let floor = t - below.select(f32x4::ONE, f32x4::ZERO).fast_trunc_int();
        let (i, f) = (floor.to_array(), (x - floor.round_float()).to_array());
        let at = |l: usize| Place {
            i: i[l],
            j: i[l + 1],
            fx: f[l],
            fy: f[l + 1],
        };
        [at(0), at(2)]
    };
    let ([a, b], [c, d]) = (places(ab), places(cd));
    Some([a, b, c, d])
}

/// The texels at `(i, j)`, `(i + 1, j)`, `(i, j + 1)`, `(i + 1, j + 1)`
/// of `t`, each index clamped to it; with `rows`, read as two of each of
/// two rows where all four are inside (the same texels).
#[inline(always)]
fn four_texels(t: &Raster<Vec4>, Place { i, j, .. }: Place, rows: bool) -> [Vec4; 4] {
    let (w, h) = (t.width() as i32, t.height() as i32);
    let texels = t.pixels();
    if rows && i >= 0 && j >= 0 && i + 1 < w && j + 1 < h {
        // All four centres inside: two texels of each of two rows.
        let at = (j * w + i) as usize;
        let (low, high) = (&texels[at..at + 2], &texels[at + w as usize..][..2]);
        [low[0], low[1], high[0], high[1]]
    } else {
        let at = |a: i32, b: i32| texels[(b.clamp(0, h - 1) * w + a.clamp(0, w - 1)) as usize];
        [at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)]
    }
}

/// `low + fy (high - low)`, with `low = p + fx (q - p)` and `high = r +
/// fx (s - r)`: the four texels blended by distance, a channel a lane.
#[inline(always)]
fn blend([p, q, r, s]: [Vec4; 4], Place { fx, fy, .. }: Place) -> Vec4 {
    let low = p + fx * (q - p);
    let high = r + fx * (s - r);
    low + fy * (high - low)
}

/// `floor(x)` as an integer, without a call into libm per texel (`x`
/// within `i32`'s range; NaN gives 0).
#[inline]
fn floor(x: f32) -> i32 {
    let t = x as i32;
    t - (x < t as f32) as i32
}

/// A pixel's texture coordinates with their steps one pixel across,
/// `dx`, and one pixel up, `dy` (GLSL's `dFdx(uv)` and `dFdy(uv)`): what
/// the mipmap's level of detail is chosen from. The pipeline's fragment
/// stage takes them within the pixel's 2 x 2 quad, as a GPU does (its
/// `FragmentInput`, helper pixels included).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvSteps {
    /// `(u, v)` at the pixel centre.
    pub uv: Vec2,
    /// `∂(u, v)/∂x`, one pixel across.
    pub dx: Vec2,
    /// `∂(u, v)/∂y`, one pixel up.
    pub dy: Vec2,
}

impl UvSteps {
    /// The mipmap level for these steps on a texture `size` texels a side
    /// ([`level_of_detail`]).
    #[inline]
    pub fn lod(&self, size: u32) -> f32 {
        level_of_detail(self.dx, self.dy, size)
    }
}

/// A pixel's texture coordinates with the mipmap level its steps give
/// ([`UvSteps::lod`]): what a GPU's `texture(sampler, uv)` works out in
/// the fragment shader, kept for the filter to read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvLod {
    /// `(u, v)` at the pixel centre.
    pub uv: Vec2,
    /// The level of detail `λ`.
    pub lod: f32,
}

/// `λ = max(0, log2(ρ))` with `ρ = max(|dx|, |dy|) size`: the mipmap
/// level for uv steps `dx`, `dy` on a texture `size` texels a side.
#[inline]
pub fn level_of_detail(dx: Vec2, dy: Vec2, size: u32) -> f32 {
    // max(|dx|, |dy|) with one square root: sqrt is monotonic, so the same bits.
    let rho = dx.length_squared().max(dy.length_squared()).sqrt() * size as f32;
    if rho <= 1.0 {
        return 0.0; // log2(rho) <= 0: magnified, level 0 (and no call into libm)
    }
    rho.max(1e-6).log2().max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::numbers;

    /// `rgb_bytes` is each channel clamped, a half added and truncated, at
    /// every step of 1/64 from -2 to 258, and at the infinities and NaN.
    #[test]
    fn rgb_bytes_rounds_each_channel_as_a_scalar_does() {
        let byte = |x: f32| (x.clamp(0.0, 255.0) + 0.5) as u8;
        let mut xs: Vec<f32> = (-128..=258 * 64).map(|k| k as f32 / 64.0).collect();
        xs.extend([
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            254.999_99,
            0.499_999_97,
        ]);
        for w in xs.windows(3) {
            let c = [w[0], w[1], w[2]];
            assert_eq!(rgb_bytes(c), c.map(byte), "{c:?}");
        }
    }

    /// Texels that all differ, of an odd size, and its mipmap.
    fn distinct() -> Mipmap {
        let mut t = Raster::new(37, 21, [0u8; 3]);
        for j in 0..21 {
            for i in 0..37 {
                t.set(i, j, [(i * 7) as u8, (j * 12) as u8, (i * j) as u8]);
            }
        }
        Mipmap::from_texture(&t)
    }

    /// Bilinear as three scalar channels, the texel indices clamped:
    /// the arithmetic each lane of [`Mipmap::bilinear_read`] does.
    fn scalar_bilinear(mipmap: &Mipmap, level: usize, uv: Vec2) -> [f32; 3] {
        let t = &mipmap.levels[level.min(mipmap.levels.len() - 1)];
        let (x, y) = (
            uv.x * t.width() as f32 - 0.5,
            uv.y * t.height() as f32 - 0.5,
        );
        let (i, j) = (x.floor(), y.floor());
        let (fx, fy) = (x - i, y - j);
        let at = |a: f32, b: f32| {
            let a = (a as i32).clamp(0, t.width() as i32 - 1) as u32;
            let b = (b as i32).clamp(0, t.height() as i32 - 1) as u32;
            rgb(t.get(a, b))
        };
        let (p, q, r, s) = (
            at(i, j),
            at(i + 1.0, j),
            at(i, j + 1.0),
            at(i + 1.0, j + 1.0),
        );
        std::array::from_fn(|c| {
            let low = p[c] + fx * (q[c] - p[c]);
            let high = r[c] + fx * (s[c] - r[c]);
            low + fy * (high - low)
        })
    }

    /// The four lanes are the scalar channels, bit for bit: bilinear on
    /// every level and trilinear between them.
    #[test]
    fn the_lanes_blend_as_the_scalar_channels() {
        let mut x = numbers(-0.2, 1.2);
        for mipmap in [distinct(), Mipmap::checkerboard(64, 8)] {
            for _ in 0..20_000 {
                let (uv, lod) = (Vec2::new(x(), x()), 8.0 * x());
                for level in 0..8 {
                    let scalar = scalar_bilinear(&mipmap, level, uv);
                    assert_eq!(
                        mipmap.bilinear(level, uv).map(f32::to_bits),
                        scalar.map(f32::to_bits)
                    );
                }
                let lod = lod.clamp(0.0, (mipmap.levels.len() - 1) as f32);
                let (a, b) = (
                    scalar_bilinear(&mipmap, lod as usize, uv),
                    scalar_bilinear(&mipmap, lod as usize + 1, uv),
                );
                let f = lod - (lod as usize) as f32;
                let scalar: [f32; 3] = std::array::from_fn(|c| {
                    if f == 0.0 {
                        a[c]
                    } else {
                        a[c] + f * (b[c] - a[c])
                    }
                });
                assert_eq!(
                    mipmap.trilinear(lod, uv).map(f32::to_bits),
                    scalar.map(f32::to_bits),
                    "{uv} {lod}"
                );
            }
        }
    }

    #[test]
    fn rows_read_the_texels_clamped_reads_read() {
        let mut x = numbers(-0.2, 1.2);
        for mipmap in [distinct(), Mipmap::checkerboard(64, 8)] {
            for level in 0..8 {
                for _ in 0..20_000 {
                    let uv = Vec2::new(x(), x());
                    let (fast, clamped) = (
                        mipmap.bilinear(level, uv),
                        rgb(mipmap.bilinear_read(level, uv, false)),
                    );
                    assert!(fast.map(f32::to_bits) == clamped.map(f32::to_bits), "{uv}");
                }
            }
        }
    }

    /// Four reads side by side are four reads, bit for bit: each lane of
    /// `bilinear_lanes` is `bilinear` of its own point, inside the level,
    /// on its edges and off it, whatever the other three lanes hold.
    #[test]
    fn bilinear_lanes_are_four_bilinear_reads() {
        let mut x = numbers(-0.2, 1.2);
        for mipmap in [distinct(), Mipmap::checkerboard(64, 8)] {
            for level in 0..8 {
                for _ in 0..10_000 {
                    let uv = [(); 4].map(|_| Vec2::new(x(), x()));
                    let one_by_one = uv.map(|uv| mipmap.bilinear(level, uv).map(f32::to_bits));
                    let lanes = mipmap.bilinear_lanes(level, uv);
                    assert_eq!(lanes.map(|c| c.map(f32::to_bits)), one_by_one, "{uv:?}");
                }
            }
        }
    }

    /// Four places in a vector's lanes are four places, bit for bit, or
    /// declined: at and either side of every texel centre, off the
    /// level, far off it and at the specials.
    #[test]
    fn places_four_are_four_places() {
        let level = Raster::new(64, 32, Vec4::ZERO);
        let centres = (-70..140).flat_map(|k| {
            let c = (k as f32 + 0.5) / 64.0;
            [c, c.next_down(), c.next_up()]
        });
        let specials = [f32::NAN, f32::INFINITY, -1e7, 1e7, 2e7, -0.0, 0.0];
        let x = numbers(-0.2, 1.2);
        let random = std::iter::repeat_with(x).take(100_000);
        let values: Vec<f32> = centres.chain(specials).chain(random).collect();
        let mut declined = 0;
        for (k, w) in values.windows(5).enumerate() {
            let uv: [Vec2; 4] = std::array::from_fn(|n| Vec2::new(w[n], w[(n + 1 + k) % 5]));
            let Some(lanes) = places_four(&level, uv) else {
                declined += 1;
                continue;
            };
            for (lane, uv) in lanes.iter().zip(uv) {
                let p = place(&level, uv);
                let same = (lane.i, lane.j, lane.fx.to_bits(), lane.fy.to_bits())
                    == (p.i, p.j, p.fx.to_bits(), p.fy.to_bits());
                assert!(same, "{uv:?}");
            }
        }
        assert!(declined < 100, "{declined} fours declined");
    }

    /// Four trilinear reads side by side are four reads, bit for bit: each
    /// lane of `trilinear_lanes` is `trilinear` of its own point and
    /// level, where the four share their levels, where they do not, where
    /// some or all sit on a level exactly (the next one not read), below
    /// level 0 and past the last.
    #[test]
    fn trilinear_lanes_are_four_trilinear_reads() {
        let (mut x, mut lod) = (numbers(-0.2, 1.2), numbers(-1.0, 9.0));
        for mipmap in [distinct(), Mipmap::checkerboard(64, 8)] {
            for k in 0..40_000 {
                let uv = [(); 4].map(|_| Vec2::new(x(), x()));
                let base = lod();
                let lods: [f32; 4] = std::array::from_fn(|n| match k % 4 {
                    0 => lod(),                                   // levels apart
                    1 => base.floor() + 0.1 * n as f32 + 0.05,    // one pair of levels
                    2 => base.floor() + [0.0, 0.5, 0.0, 0.25][n], // some exactly on a level
                    _ => base.floor(),                            // all exactly on it
                });
                let one_by_one = std::array::from_fn::<_, 4, _>(|n| {
                    mipmap.trilinear(lods[n], uv[n]).map(f32::to_bits)
                });
                let lanes = mipmap
                    .trilinear_lanes(lods, uv)
                    .map(|c| c.map(f32::to_bits));
                assert_eq!(lanes, one_by_one, "{lods:?} {uv:?}");
            }
        }
    }

    /// Trilinear's and the level of detail's shortcuts (one level where
    /// the blend's weight is 0; level 0 without `log2` where a pixel step
    /// covers at most a texel) give the formulas' own bits.
    #[test]
    fn the_shortcuts_are_the_formulas() {
        let mipmap = distinct();
        let (mut x, mut lod) = (numbers(0.0, 1.0), numbers(-1.0, 8.0));
        for k in 0..20_000 {
            let uv = Vec2::new(x(), x());
            let level = if k % 3 == 0 { (k % 9) as f32 } else { lod() };
            let l = level.clamp(0.0, 5.0);
            let (a, b) = (
                mipmap.bilinear(l as usize, uv),
                mipmap.bilinear(l as usize + 1, uv),
            );
            let formula = [0, 1, 2].map(|c| a[c] + (l - l.trunc()) * (b[c] - a[c]));
            let got = mipmap.trilinear(level, uv);
            assert!(
                got.map(f32::to_bits) == formula.map(f32::to_bits),
                "{level}"
            );
        }
        let mut step = numbers(-0.02, 0.02);
        for size in [1, 64, 1024] {
            for _ in 0..20_000 {
                let (dx, dy) = (Vec2::new(step(), step()), Vec2::new(step(), step()));
                let rho = dx.length().max(dy.length()) * size as f32;
                let formula = rho.max(1e-6).log2().max(0.0);
                assert_eq!(level_of_detail(dx, dy, size).to_bits(), formula.to_bits());
            }
        }
    }
}
