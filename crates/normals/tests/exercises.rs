//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p normals --features exercise --test exercises` judges the student file;
//! without the feature the same tests judge the reference solution.

use glam::{DMat2, DVec2, DVec3};
use judge::{Cases, Check, Mistake, Model, Verdict, cases, exercise, model, wrong, wrong_within};
use normals::TangentFrame;
use proptest::prelude::*;

/// How close counts as equal in this file's checks, and why.
const CLOSE: &str = "1e-12 in a decoded normal (a few f64 roundings of a unit vector), 1e-9 in a frame (a 2x2 inverse of texture coordinates whose triangle is no thinner than the cases allow)";

const UNNORMALIZED: Mistake = Mistake {
    name: "encoded n without making it unit length first",
    why: "rgb = n/2 + 1/2 maps [-1, 1] to [0, 1] only for a unit vector; a longer one runs off the ends (slide 33)",
};
const TRUNCATED: Mistake = Mistake {
    name: "truncated instead of rounding",
    why: "floor(x · max) is off by up to a whole step; round to the nearest code (slide 33)",
};
const NO_HALF: Mistake = Mistake {
    name: "stored n · max without the shift",
    why: "a channel holds 0..max, but n runs over [-1, 1]: rgb = n/2 + 1/2 first (slide 33)",
};
const NO_TWO_C_MINUS_1: Mistake = Mistake {
    name: "read the code as the normal itself",
    why: "a channel c in [0, 1] stores n/2 + 1/2, so n = 2c - 1 (slide 33)",
};
const DIRECTX: Mistake = Mistake {
    name: "read the green channel the DirectX way",
    why: "OpenGL's maps store +y as green up; negating y is what a DirectX map needs (SCENES.md, --convention)",
};
const ZERO_NORMALIZED: Mistake = Mistake {
    name: "normalized a zero vector",
    why: "a code in the middle of every channel stores (0, 0, 0), which has no direction: None, not NaN",
};
const NOT_RENORMALIZED: Mistake = Mistake {
    name: "did not make the decoded vector unit length again",
    why: "quantization shortens or lengthens it a little, and lighting needs |n| = 1",
};
const ABOVE_MAX: Mistake = Mistake {
    name: "accepted a code above max",
    why: "no texel holds it: None",
};
const FIRST_EDGE: Mistake = Mistake {
    name: "took the first edge as the tangent",
    why: "T is the direction in which u grows, ∂p/∂u, which needs both edges and their uv differences",
};
const U_V_SWAPPED: Mistake = Mistake {
    name: "swapped the u and v directions",
    why: "T = ∂p/∂u comes from the first column of [Δuv1 Δuv2]⁻¹, B = ∂p/∂v from the second",
};
const NOT_UNIT: Mistake = Mistake {
    name: "left T as long as ∂p/∂u",
    why: "T, B, N are an orthonormal frame: T = ∂p/∂u made unit length (its length is how stretched the texture is)",
};

fn vector() -> impl Strategy<Value = DVec3> {
    prop_oneof![
        10 => (prop::array::uniform3(-1.0..1.0f64), 0.1..10.0f64).prop_map(|(v, s)| DVec3::from_array(v) * s),
        1 => Just(DVec3::ZERO),
        1 => Just(DVec3::new(f64::NAN, 0.0, 1.0)),
    ]
}

fn max() -> impl Strategy<Value = u32> {
    prop_oneof![Just(255u32), Just(65535u32), Just(15u32)]
}

fn code(n: DVec3, max: u32, f: impl Fn(f64) -> f64) -> [u32; 3] {
    n.to_array().map(|x| f(x * max as f64) as u32)
}

fn check_encode(f: impl Fn(DVec3, u32) -> Option<[u32; 3]>) -> impl Fn((DVec3, u32)) -> Check {
    move |(n, max)| {
        let unit = n.try_normalize();
        let want = unit.map(|u| code(u / 2.0 + 0.5, max, f64::round));
        let got = f(n, max);
        if got == want {
            return Ok(());
        }
        let mistakes = match unit {
            None => vec![],
            Some(u) => vec![
                (
                    UNNORMALIZED,
                    got == Some(code(n / 2.0 + 0.5, max, |x| {
                        x.round().clamp(0.0, max as f64)
                    })),
                ),
                (TRUNCATED, got == Some(code(u / 2.0 + 0.5, max, f64::floor))),
                (NO_HALF, got == Some(code(u, max, |x| x.round().max(0.0)))),
            ],
        };
        wrong(
            vec![
                format!("n = {n}, |n| = {}", n.length()),
                format!("max = {max}"),
            ],
            want,
            got,
            &mistakes,
        )
    }
}

type Case1 = (DVec3, u32);

/// The axes both ways, a long and a short vector, zero, NaN, infinity,
/// one bit a channel; then any.
fn cases_1() -> Cases<impl Strategy<Value = Case1>> {
    cases(
        [
            (DVec3::Z, 255),
            (DVec3::NEG_X, 255),
            (DVec3::new(3.0, -4.0, 12.0), 255),
            (DVec3::new(0.01, 0.02, -0.02), 65535),
            (DVec3::ZERO, 255),
            (DVec3::new(f64::NAN, 0.0, 1.0), 255),
            (DVec3::new(f64::INFINITY, 0.0, 1.0), 255),
            (DVec3::new(-1.0, 1.0, 1.0), 1),
        ],
        (vector(), max()),
    )
}

fn models_1() -> Vec<Model<'static, Case1>> {
    vec![
        model(
            UNNORMALIZED,
            check_encode(|n, max| {
                n.try_normalize()?;
                Some(code(n / 2.0 + 0.5, max, |x| {
                    x.round().clamp(0.0, max as f64)
                }))
            }),
        ),
        model(
            TRUNCATED,
            check_encode(|n, max| Some(code(n.try_normalize()? / 2.0 + 0.5, max, f64::floor))),
        ),
        model(
            NO_HALF,
            check_encode(|n, max| Some(code(n.try_normalize()?, max, |x| x.round().max(0.0)))),
        ),
    ]
}

#[test]
fn exercise_1_encode() -> Result<(), Verdict> {
    exercise(
        judge::find(normals::EXERCISES, "encode"),
        cases_1(),
        check_encode(normals::encode),
        &models_1(),
    )
}

fn code_case() -> impl Strategy<Value = ([u32; 3], u32)> {
    max().prop_flat_map(|max| (prop::array::uniform3(0..=max + max / 50), Just(max)))
}

fn check_decode(f: impl Fn([u32; 3], u32) -> Option<DVec3>) -> impl Fn(([u32; 3], u32)) -> Check {
    move |(c, max)| {
        let raw = DVec3::from_array(c.map(|x| 2.0 * x as f64 / max as f64 - 1.0));
        let want = if max == 0 || c.iter().any(|&x| x > max) {
            None
        } else {
            raw.try_normalize()
        };
        let got = f(c, max);
        let near = |a: Option<DVec3>, b: Option<DVec3>| match (a, b) {
            (Some(a), Some(b)) => (a - b).length() <= 1e-12 || a.is_nan() && b.is_nan(),
            (a, b) => a.is_none() && b.is_none(),
        };
        if near(got, want) {
            return Ok(());
        }
        let flip = |v: DVec3| DVec3::new(v.x, -v.y, v.z);
        let c01 = DVec3::from_array(c.map(|x| x as f64 / max as f64));
        wrong_within(
            CLOSE,
            vec![format!("code (r, g, b) = {c:?}"), format!("max = {max}")],
            want,
            got,
            &[
                (
                    ABOVE_MAX,
                    want.is_none() && got.is_some() && c.iter().any(|&x| x > max),
                ),
                (
                    ZERO_NORMALIZED,
                    raw == DVec3::ZERO && got.is_some_and(|g| g.is_nan()),
                ),
                (DIRECTX, near(got, want.map(flip))),
                (NOT_RENORMALIZED, near(got, Some(raw))),
                (
                    NO_TWO_C_MINUS_1,
                    near(got, c01.try_normalize()) || near(got, Some(c01)),
                ),
            ],
        )
    }
}

type Case2 = ([u32; 3], u32);

/// Flat blue, the corners, the code of the zero vector (the middle of
/// every channel, for an even max), codes at and past max, max = 0;
/// then any.
fn cases_2() -> Cases<impl Strategy<Value = Case2>> {
    cases(
        [
            ([128, 128, 255], 255),
            ([0, 255, 128], 255),
            ([127, 127, 127], 254),
            ([1, 1, 1], 2),
            ([255, 255, 255], 255),
            ([256, 128, 255], 255),
            ([0, 0, 65536], 65535),
            ([0, 0, 0], 0),
        ],
        code_case(),
    )
}

fn models_2() -> Vec<Model<'static, Case2>> {
    let raw =
        |c: [u32; 3], max: u32| DVec3::from_array(c.map(|x| 2.0 * x as f64 / max as f64 - 1.0));
    vec![
        model(
            ABOVE_MAX,
            check_decode(move |c, max| (max > 0).then(|| raw(c, max).try_normalize()).flatten()),
        ),
        model(
            ZERO_NORMALIZED,
            check_decode(move |c, max| {
                normals::decode(c, max).or_else(|| {
                    (max > 0 && c.iter().all(|&x| x <= max)).then(|| raw(c, max).normalize())
                })
            }),
        ),
        model(
            DIRECTX,
            check_decode(|c, max| normals::decode(c, max).map(|v| DVec3::new(v.x, -v.y, v.z))),
        ),
        model(
            NOT_RENORMALIZED,
            check_decode(move |c, max| normals::decode(c, max).map(|_| raw(c, max))),
        ),
        model(
            NO_TWO_C_MINUS_1,
            check_decode(|c, max| {
                normals::decode(c, max)?;
                DVec3::from_array(c.map(|x| x as f64 / max as f64)).try_normalize()
            }),
        ),
    ]
}

#[test]
fn exercise_2_decode() -> Result<(), Verdict> {
    exercise(
        judge::find(normals::EXERCISES, "decode"),
        cases_2(),
        check_decode(normals::decode),
        &models_2(),
    )
}

type FrameCase = ([DVec3; 3], [DVec2; 3]);

fn frame_case() -> impl Strategy<Value = FrameCase> {
    let p = prop::array::uniform3(-10.0..10.0f64).prop_map(DVec3::from_array);
    let uv = prop::array::uniform2(0.0..1.0f64).prop_map(DVec2::from_array);
    ([p.clone(), p.clone(), p], [uv.clone(), uv.clone(), uv]).prop_filter(
        "well shaped",
        |(p, uv)| {
            let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
            let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
            e1.cross(e2).length() > 0.1 * e1.length() * e2.length()
                && d1.perp_dot(d2).abs() > 0.1 * d1.length() * d2.length()
        },
    )
}

/// `∂p/∂u` and `∂p/∂v` from the two edges, written here.
fn gradients((p, uv): &FrameCase) -> (DVec3, DVec3) {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let inv = DMat2::from_cols(uv[1] - uv[0], uv[2] - uv[0]).inverse();
    (
        e1 * inv.x_axis.x + e2 * inv.x_axis.y,
        e1 * inv.y_axis.x + e2 * inv.y_axis.y,
    )
}

fn check_frame(
    f: impl Fn([DVec3; 3], [DVec2; 3]) -> Option<TangentFrame>,
) -> impl Fn(FrameCase) -> Check {
    move |case| {
        let (p, uv) = case;
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
        let finite = p.iter().all(|q| q.is_finite()) && uv.iter().all(|q| q.is_finite());
        if !finite || e1.cross(e2) == DVec3::ZERO || d1.perp_dot(d2) == 0.0 {
            return match f(p, uv) {
                None => Ok(()),
                Some(got) => wrong(
                    vec![
                        format!("positions p0, p1, p2 = {:?}", p.map(|q| q.to_array())),
                        format!(
                            "texture coordinates uv0, uv1, uv2 = {:?}",
                            uv.map(|q| q.to_array())
                        ),
                    ],
                    "None: a degenerate triangle or texture mapping has no frame",
                    format!("t = {}, b = {}, n = {}", got.t, got.b, got.n),
                    &[],
                ),
            };
        }
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
        let (du, dv) = gradients(&case);
        let t = (du - n * n.dot(du)).normalize();
        let mirrored = n.cross(t).dot(dv) < 0.0;
        let b = if mirrored { -n.cross(t) } else { n.cross(t) };
        let input = vec![
            format!("positions p0, p1, p2 = {:?}", p.map(|q| q.to_array())),
            format!(
                "texture coordinates uv0, uv1, uv2 = {:?}",
                uv.map(|q| q.to_array())
            ),
        ];
        let Some(got) = f(p, uv) else {
            return wrong(input, "a frame", "None", &[]);
        };
        let near = |a: DVec3, b: DVec3| (a - b).length() <= 1e-9;
        if near(got.t, t) && near(got.b, b) && near(got.n, n) && got.mirrored == mirrored {
            return Ok(());
        }
        let along = |v: DVec3| v.try_normalize().is_some_and(|v| near(got.t, v));
        wrong_within(
            CLOSE,
            input,
            format!("t = {t}, b = {b}, n = {n}, mirrored {mirrored}"),
            format!(
                "t = {}, b = {}, n = {}, mirrored {}",
                got.t, got.b, got.n, got.mirrored
            ),
            &[
                (
                    FIRST_EDGE,
                    along(p[1] - p[0]) || along(p[1] - p[0] - n * n.dot(p[1] - p[0])),
                ),
                (U_V_SWAPPED, along(dv - n * n.dot(dv)) || along(dv)),
                (NOT_UNIT, near(got.t, du)),
            ],
        )
    }
}

/// A floor mapped plainly, one mirrored, collinear positions, texture
/// coordinates on a line, a NaN; then any.
fn cases_3() -> Cases<impl Strategy<Value = FrameCase>> {
    let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
    let uv = [DVec2::ZERO, DVec2::X, DVec2::Y];
    let mirrored = [DVec2::ZERO, DVec2::NEG_X, DVec2::Y];
    let line = [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X];
    let uv_line = [DVec2::ZERO, DVec2::X, 2.0 * DVec2::X];
    cases(
        [
            (p, uv),
            (p, mirrored),
            (line, uv),
            (p, uv_line),
            ([DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y], uv),
        ],
        frame_case(),
    )
}

fn models_3() -> Vec<Model<'static, FrameCase>> {
    let with_t = |t: fn(&FrameCase, DVec3) -> DVec3| {
        move |p: [DVec3; 3], uv: [DVec2; 3]| {
            let f = normals::tangent_frame(p, uv)?;
            Some(TangentFrame {
                t: t(&(p, uv), f.n).normalize(),
                ..f
            })
        }
    };
    let long = |p: [DVec3; 3], uv: [DVec2; 3]| {
        let f = normals::tangent_frame(p, uv)?;
        Some(TangentFrame {
            t: gradients(&(p, uv)).0,
            ..f
        })
    };
    vec![
        model(FIRST_EDGE, check_frame(with_t(|(p, _), _| p[1] - p[0]))),
        model(
            U_V_SWAPPED,
            check_frame(with_t(|c, n| {
                let dv = gradients(c).1;
                dv - n * n.dot(dv)
            })),
        ),
        model(NOT_UNIT, check_frame(long)),
    ]
}

#[test]
fn exercise_3_tangent_frame() -> Result<(), Verdict> {
    exercise(
        judge::find(normals::EXERCISES, "tangent_frame"),
        cases_3(),
        check_frame(normals::tangent_frame),
        &models_3(),
    )
}

/// The judge's own tests, run without the feature: each classic mistake's
/// model is caught and named, and breaking one clause of a task alone is
/// caught. In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{assert_each_named, first_wrong};

    #[test]
    fn each_mistake_is_named_by_its_model() {
        assert_each_named(&cases_1(), &models_1());
        assert_each_named(&cases_2(), &models_2());
        assert_each_named(&cases_3(), &models_3());
    }

    #[test]
    fn breaking_one_clause_of_a_task_is_caught() {
        // Exercise 2 with `.normalize()`: NaN for the zero code, nothing
        // else changed.
        let nan = |c: [u32; 3], max: u32| {
            (max > 0 && c.iter().all(|&x| x <= max)).then(|| {
                DVec3::from_array(c.map(|x| 2.0 * x as f64 / max as f64 - 1.0)).normalize()
            })
        };
        let found = first_wrong(&cases_2(), check_decode(nan)).expect("passed");
        assert!(found.matches.contains(&ZERO_NORMALIZED), "{found:?}");
        // Exercise 3 answering for collinear positions.
        let any = |p: [DVec3; 3], uv: [DVec2; 3]| {
            normals::tangent_frame(p, uv).or(normals::tangent_frame(
                [DVec3::ZERO, DVec3::X, DVec3::Y],
                [DVec2::ZERO, DVec2::X, DVec2::Y],
            ))
        };
        assert!(first_wrong(&cases_3(), check_frame(any)).is_some());
    }
}
