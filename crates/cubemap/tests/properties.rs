//! Slides 37-39 as properties of the reference solution (the exercises
//! are judged in `exercises.rs`).

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use cubemap::{CubeMap, Face, direction, face, face_coordinates};
use glam::DVec3;
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn nonzero() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
        .prop_filter("non-zero", |v| v.length() > 1e-6)
}

/// The major axis written out independently: the face whose axis has the
/// largest dot product with `r`, ties to z then y.
fn major(r: DVec3) -> Face {
    let candidates = [
        (r.z, Face::PosZ),
        (-r.z, Face::NegZ),
        (r.y, Face::PosY),
        (-r.y, Face::NegY),
        (r.x, Face::PosX),
        (-r.x, Face::NegX),
    ];
    let best = candidates.iter().map(|c| c.0).fold(f64::MIN, f64::max);
    candidates.iter().find(|c| c.0 == best).unwrap().1
}

proptest! {
    #![proptest_config(config())]

    /// Every non-zero direction has exactly one face: the major axis.
    #[test]
    fn every_direction_has_one_face(r in nonzero()) {
        prop_assert_eq!(face(r), Some(major(r)));
    }

    /// Ties: z wins over x and y, y over x.
    #[test]
    fn ties_prefer_z_then_y(a in 0.1..5.0f64, sx in any::<bool>(), sy in any::<bool>(), sz in any::<bool>()) {
        let sign = |b: bool| if b { 1.0 } else { -1.0 };
        let (x, y, z) = (sign(sx) * a, sign(sy) * a, sign(sz) * a);
        prop_assert_eq!(face(DVec3::new(x, y, z)), Some(if sz { Face::PosZ } else { Face::NegZ }));
        prop_assert_eq!(face(DVec3::new(x, y, 0.5 * z)), Some(if sy { Face::PosY } else { Face::NegY }));
    }

    /// `(s, t)` lies in `[0, 1]²`, and going back gives the same ray.
    #[test]
    fn round_trip_gives_the_same_ray(r in nonzero()) {
        let f = major(r);
        let (s, t) = face_coordinates(f, r);
        prop_assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t), "({s}, {t})");
        let back = direction(f, s, t);
        prop_assert!((back.normalize() - r.normalize()).length() < 1e-12);
        prop_assert_eq!(major(back), f);
    }

    /// Scaling a direction by `k > 0` changes nothing (a negative `k`
    /// turns it to the opposite face).
    #[test]
    fn scaling_changes_nothing(r in nonzero(), k in 1e-3..1e3f64) {
        let f = major(r);
        let ((s, t), (s2, t2)) = (face_coordinates(f, r), face_coordinates(f, k * r));
        prop_assert!((s - s2).abs() < 1e-12 && (t - t2).abs() < 1e-12);
    }

    /// A face's centre is its axis.
    #[test]
    fn a_face_centre_is_its_axis(k in 0usize..6) {
        let f = Face::ALL[k];
        let axis = direction(f, 0.5, 0.5);
        prop_assert_eq!(face_coordinates(f, axis), (0.5, 0.5));
        prop_assert_eq!(major(axis), f);
        prop_assert_eq!(axis.abs().max_element(), 1.0);
    }
}

#[test]
fn the_zero_vector_has_no_face() {
    assert_eq!(face(DVec3::ZERO), None);
    assert_eq!(face(DVec3::new(f64::NAN, 1.0, 0.0)), None);
    assert_eq!(face(DVec3::new(f64::INFINITY, 1.0, 0.0)), None);
}

/// Bilinear filtering shows no seam: across every face edge, a smooth
/// environment (colour a smooth function of direction) sampled just either
/// side of the edge gives nearly the same colour.
#[test]
fn bilinear_filtering_is_seamless() {
    let smooth = |d: DVec3| {
        [
            ((d.x + 1.0) * 127.5) as u8,
            ((d.y + 1.0) * 127.5) as u8,
            ((d.z + 1.0) * 127.5) as u8,
        ]
    };
    let map = CubeMap::from_directions(16, smooth);
    let mut worst = 0;
    for f in Face::ALL {
        for k in 0..=20 {
            let along = k as f64 / 20.0;
            for (s, t) in [(along, 0.0), (along, 1.0), (0.0, along), (1.0, along)] {
                let edge = direction(f, s, t);
                let step = 1e-6 * (direction(f, 0.5, 0.5) - edge);
                let (a, b) = (
                    map.sample_bilinear(edge + step).unwrap(),
                    map.sample_bilinear(edge - step).unwrap(),
                );
                worst = worst.max(
                    (0..3)
                        .map(|c| (a[c] as i32 - b[c] as i32).abs())
                        .max()
                        .unwrap(),
                );
            }
        }
    }
    // A texel of this map is 2/16 of a face: 16 levels of colour; a seam would jump by that much.
    assert!(worst <= 3, "largest jump across a face edge: {worst}");
}

/// A xorshift in `[-1, 1)` from `seed`: the same numbers every run.
fn numbers(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// A cube map whose texels all differ (so a wrong texel shows).
fn distinct(size: u32) -> CubeMap {
    let faces = [0u32, 1, 2, 3, 4, 5].map(|f| {
        image::RgbImage::from_fn(size, size, |i, j| {
            image::Rgb([
                (i * 37 + j) as u8,
                (j * 11 + 3 * i) as u8,
                (40 * f + (i ^ j)) as u8,
            ])
        })
    });
    CubeMap::new(faces).expect("square faces")
}

#[test]
fn texel_reads_the_faces_pixel_clamped() {
    let map = distinct(5);
    for f in Face::ALL {
        for j in -2..8 {
            for i in -2..8 {
                let (a, b) = (i.clamp(0, 4) as u32, j.clamp(0, 4) as u32);
                assert_eq!(map.texel(f, i, j), map.face_image(f).get_pixel(a, b).0);
            }
        }
    }
}

/// `sample_bilinear` written the slow way: the four texel centres around `(s, t)` fetched one at a time (one off the
/// face read from the face its direction points at), and blended a
/// channel at a time in `f64`.
fn bilinear_one_by_one(map: &CubeMap, r: DVec3) -> Option<[u8; 3]> {
    let f = face(r)?;
    let (s, t) = face_coordinates(f, r);
    let n = map.size() as f64;
    let (x, y) = (s * n - 0.5, t * n - 0.5);
    // floor for x, y >= -0.5, as the library takes it (x + 1 rounded, then truncated).
    let (i0, j0) = (((x + 1.0) as i64 - 1) as f64, ((y + 1.0) as i64 - 1) as f64);
    let (fx, fy) = (x - i0, y - j0);
    let fetch = |i: f64, j: f64| {
        if (0.0..n).contains(&i) && (0.0..n).contains(&j) {
            map.texel(f, i as i64, j as i64)
        } else {
            let d = direction(f, (i + 0.5) / n, (j + 0.5) / n);
            map.sample_nearest(d).unwrap_or([0; 3])
        }
    };
    let [a, b, c, d] =
        [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)].map(|(di, dj)| fetch(i0 + di, j0 + dj));
    Some(std::array::from_fn(|k| {
        let (a, b, c, d) = (a[k] as f64, b[k] as f64, c[k] as f64, d[k] as f64);
        let top = a + fx * (b - a);
        let bottom = c + fx * (d - c);
        (top + fy * (bottom - top) + 0.5) as u8
    }))
}

/// The fast path (two texels of each of two rows, the channels in lanes)
/// gives the bytes of the slow way, at 200,000 directions, half of them
/// a texel or less from a face's edge or corner.
#[test]
fn bilinear_is_the_texels_fetched_one_by_one_and_blended_a_channel_at_a_time() {
    for size in [1, 2, 7, 64] {
        let map = distinct(size);
        let mut next = numbers(0x9e37_79b9_7f4a_7c15_u64);
        for k in 0..50_000 {
            let mut r = DVec3::new(next(), next(), next());
            if k % 2 == 0 {
                r.x = r.x.signum() * r.y.abs().max(r.z.abs()) * (1.0 + next() / 64.0);
            }
            assert_eq!(
                map.sample_bilinear(r),
                bilinear_one_by_one(&map, r),
                "{r} on {size}"
            );
        }
    }
}

/// `sample_nearest` is the texel at `(floor(s n), floor(t n))`, clamped
/// to the face (`SCENES.md`), written the slow way: at 200,000
/// directions, half of them a texel or less from a face's edge, and at
/// the faces' corners and the middles of their edges, where `s` or `t` is
/// exactly 0 or 1.
#[test]
fn nearest_is_the_texel_at_the_floor_of_s_n_and_t_n_clamped() {
    let slow = |map: &CubeMap, r: DVec3| {
        let f = face(r)?;
        let (s, t) = face_coordinates(f, r);
        let n = map.size() as f64;
        Some(map.texel(f, (s * n).floor() as i64, (t * n).floor() as i64))
    };
    for size in [1, 2, 7, 64] {
        let map = distinct(size);
        let mut next = numbers(0x2545_f491_4f6c_dd1d_u64);
        for k in 0..50_000 {
            let mut r = DVec3::new(next(), next(), next());
            if k % 2 == 0 {
                r.x = r.x.signum() * r.y.abs().max(r.z.abs()) * (1.0 + next() / 64.0);
            }
            assert_eq!(map.sample_nearest(r), slow(&map, r), "{r} on {size}");
        }
        for x in [-1.0, 0.0, 1.0] {
            for y in [-1.0, 0.0, 1.0] {
                for z in [-1.0, 0.0, 1.0] {
                    let r = DVec3::new(x, y, z);
                    assert_eq!(map.sample_nearest(r), slow(&map, r), "{r} on {size}");
                }
            }
        }
    }
}

/// Four bilinear lookups side by side on one face are four lookups, bit
/// for bit, in both builds: each lane of `bilinear_four` is `bilinear_on`
/// of its own direction, inside the face and within a texel of its edges
/// (where a lane is read alone), whatever the other three lanes hold.
#[test]
fn bilinear_four_near_the_edges_is_four_lookups() {
    for size in [1, 2, 7, 64] {
        let map = distinct(size);
        let mut next = numbers(0x9e37_79b9_7f4a_7c15_u64);
        for f in Face::ALL {
            for k in 0..5_000 {
                // Directions on face f: its axis 1, the others within the face.
                let r: [DVec3; 4] = std::array::from_fn(|_| {
                    let edge = if k % 2 == 0 { 1.0 } else { 0.2 };
                    let (a, b) = (next().signum() * (1.0 - next().abs() * edge), next());
                    direction(f, (a + 1.0) / 2.0, (b + 1.0) / 2.0)
                });
                if r.iter().any(|&r| face(r) != Some(f)) {
                    continue;
                }
                let one_by_one = r.map(|r| map.bilinear_on(f, r));
                for baseline in [false, true] {
                    let got = four_in_lanes(&map, f, r, true, baseline);
                    assert_eq!(got, one_by_one, "{r:?} on {size}, baseline {baseline}");
                }
            }
        }
    }
}

/// `nearest_four` or, with `bilinear`, `bilinear_four` of four directions
/// on face `f`, in a vector's lanes, in the widest build or the
/// baseline's.
fn four_in_lanes(
    map: &CubeMap,
    f: Face,
    r: [DVec3; 4],
    bilinear: bool,
    baseline: bool,
) -> [[u8; 3]; 4] {
    #[inline(always)]
    fn lanes<S: fearless_simd::Simd>(
        simd: S,
        map: &CubeMap,
        f: Face,
        r: [DVec3; 4],
        bilinear: bool,
    ) -> [[u8; 3]; 4] {
        use fearless_simd::SimdFrom;
        let axis = |a: fn(DVec3) -> f64| cubemap::lanes::Lane::simd_from(simd, r.map(a));
        let r = [axis(|r| r.x), axis(|r| r.y), axis(|r| r.z)];
        match bilinear {
            true => cubemap::lanes::bilinear_four(map, f, r),
            false => cubemap::lanes::nearest_four(map, f, r),
        }
    }
    let run = || fearless_simd::dispatch!(canvas::widest::level(), simd => lanes(simd, map, f, r, bilinear));
    match baseline {
        true => canvas::widest::baseline(run),
        false => run(),
    }
}

/// Four lookups side by side on one face in a vector's lanes are four
/// lookups, bit for bit, in both builds: each lane of `nearest_four` is
/// `nearest_on` of its own direction, each of `bilinear_four`
/// `bilinear_on`'s, at random directions on the face, at its edges and
/// corners (`s`, `t` of 0 and 1, where the texel is clamped or the
/// bilinear lookup reads the next face) and at texel boundaries and
/// centres (`s size` whole or half, where flooring decides), on faces of
/// 1, 2, 7 and 64 texels, whatever the other lanes hold.
#[test]
fn four_lookups_in_lanes_are_four_lookups() {
    for size in [1, 2, 7, 64] {
        let map = distinct(size);
        let n = f64::from(size);
        let mut next = numbers(0x2f3a_91c4_55e0_1b77_u64);
        let mut st = || match (next().abs() * 5.0) as i32 {
            0 => next().abs().round(),
            1 => ((next().abs() * n).floor() / n).min(1.0),
            2 => (((next().abs() * n).floor() + 0.5) / n).min(1.0),
            _ => next().abs(),
        };
        for f in Face::ALL {
            let mut all = Vec::new();
            while all.len() < 8_000 {
                let (s, t) = (st(), st());
                let r = direction(f, s, t) * (0.5 + st() * 3.0);
                if face(r) == Some(f) {
                    all.push(r);
                }
            }
            for bilinear in [false, true] {
                for baseline in [false, true] {
                    for four in all.chunks_exact(4) {
                        let r = [four[0], four[1], four[2], four[3]];
                        let one_by_one = r.map(|r| match bilinear {
                            true => map.bilinear_on(f, r),
                            false => map.nearest_on(f, r),
                        });
                        let got = four_in_lanes(&map, f, r, bilinear, baseline);
                        assert_eq!(
                            got, one_by_one,
                            "{r:?} on {size}, bilinear {bilinear}, baseline {baseline}"
                        );
                    }
                }
            }
        }
    }
}

/// The faces of `r`, four at a time in a vector's lanes, in the widest
/// build or the baseline's.
fn faces_in_lanes(r: [DVec3; 4], baseline: bool) -> [Option<Face>; 4] {
    #[inline(always)]
    fn lanes<S: fearless_simd::Simd>(simd: S, r: [DVec3; 4]) -> [Option<Face>; 4] {
        use fearless_simd::SimdFrom;
        let axis = |a: fn(DVec3) -> f64| cubemap::lanes::Lane::simd_from(simd, r.map(a));
        cubemap::lanes::faces([axis(|r| r.x), axis(|r| r.y), axis(|r| r.z)])
    }
    let run = || fearless_simd::dispatch!(canvas::widest::level(), simd => lanes(simd, r));
    match baseline {
        true => canvas::widest::baseline(run),
        false => run(),
    }
}

/// `faces` is `face` in each lane, in both builds: at every direction
/// whose coordinates are among the specials (zeros of both signs,
/// infinities, NaN, ties of magnitude), whatever the other lanes hold,
/// and at random directions, a third of them with two coordinates tied.
#[test]
fn faces_in_lanes_are_face_in_each_lane() {
    let specials = [
        f64::NEG_INFINITY,
        -1.0,
        -0.5,
        -0.0,
        0.0,
        0.5,
        1.0,
        f64::INFINITY,
        f64::NAN,
    ];
    let mut all = Vec::new();
    for x in specials {
        for y in specials {
            for z in specials {
                all.push(DVec3::new(x, y, z));
            }
        }
    }
    let mut next = numbers(0x5851_f42d_4c95_7f2d_u64);
    for k in 0..40_000 {
        let mut r = DVec3::new(next(), next(), next());
        match k % 3 {
            0 => r.y = r.x * next().signum(),
            1 => r.z = r.y * next().signum(),
            _ => {}
        }
        all.push(r);
    }
    for baseline in [false, true] {
        for (k, four) in all.chunks_exact(4).enumerate() {
            // Each four also shifted by one, so that every direction meets other neighbours.
            let r = [four[0], four[1], four[2], four[3]];
            let shifted = [all[(4 * k + 1) % all.len()], r[0], r[1], r[2]];
            for r in [r, shifted] {
                assert_eq!(faces_in_lanes(r, baseline), r.map(face), "{r:?}");
            }
        }
    }
}

/// The heat map's shader in lanes is the shader a fragment at a time, bit
/// for bit, in both builds: at every `f32` direction of the specials
/// (zeros of both signs, infinities, NaN, the largest and the smallest
/// `f32`, whose squares leave its range) and at random ones.
#[test]
fn the_heat_map_shader_in_lanes_is_the_shader_a_fragment_at_a_time() {
    use pipeline::LaneShader;
    #[inline(always)]
    fn lanes<S: fearless_simd::Simd>(simd: S, p: [DVec3; 4]) -> [Option<Option<glam::Vec3>>; 4] {
        use fearless_simd::SimdFrom;
        let axis = |a: fn(DVec3) -> f64| cubemap::lanes::Lane::simd_from(simd, p.map(a));
        cubemap::lanes::Direction.lanes(&[axis(|p| p.x), axis(|p| p.y), axis(|p| p.z)])
    }
    let specials = [
        f32::NEG_INFINITY,
        -1.0,
        -0.0,
        0.0,
        1e-30,
        f32::MIN_POSITIVE,
        1.0,
        f32::MAX,
        f32::INFINITY,
        f32::NAN,
    ];
    let mut all = Vec::new();
    for x in specials {
        for y in specials {
            for z in specials {
                all.push([x, y, z]);
            }
        }
    }
    let mut next = numbers(0x2545_f491_4f6c_dd1d_u64);
    for _ in 0..40_000 {
        all.push([next(), next(), next()].map(|c| (c * 3.0) as f32));
    }
    let bits = |k: [Option<Option<glam::Vec3>>; 4]| {
        k.map(|k| k.map(|k| k.map(|d| d.to_array().map(f32::to_bits))))
    };
    for baseline in [false, true] {
        for four in all.chunks_exact(4) {
            let p = [four[0], four[1], four[2], four[3]];
            let one = p.map(|p| cubemap::lanes::Direction.one(p));
            let wide = p.map(|p| DVec3::from_array(p.map(f64::from)));
            let run =
                || fearless_simd::dispatch!(canvas::widest::level(), simd => lanes(simd, wide));
            let got = match baseline {
                true => canvas::widest::baseline(run),
                false => run(),
            };
            assert_eq!(bits(got), bits(one), "{p:?}");
        }
    }
}
