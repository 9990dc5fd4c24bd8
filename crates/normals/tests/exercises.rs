//! The exercises of `src/exercise.rs`, each judged alone (the others are
//! the reference's while it is judged), with the classic mistakes each is
//! checked for and a test per mistake that the judge names it.
//! `cargo test -p normals --features exercise` judges the student file;
//! without the feature the same tests judge the reference solution.

use glam::{DMat2, DVec2, DVec3};
use judge::{Check, Exercise, Mistake, Verdict, exercise, wrong};
use normals::TangentFrame;
use proptest::prelude::*;

const ENCODE: Exercise = Exercise {
    krate: "normals",
    number: 1,
    function: "encode",
    slides: "32-33",
};
const DECODE: Exercise = Exercise {
    krate: "normals",
    number: 2,
    function: "decode",
    slides: "32-33",
};
const FRAME: Exercise = Exercise {
    krate: "normals",
    number: 3,
    function: "tangent_frame",
    slides: "32-33",
};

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

#[test]
fn exercise_1_encode() -> Result<(), Verdict> {
    exercise(&ENCODE, (vector(), max()), check_encode(normals::encode))
}

fn code_case() -> impl Strategy<Value = ([u32; 3], u32)> {
    max().prop_flat_map(|max| (prop::array::uniform3(0..=max + max / 50), Just(max)))
}

fn check_decode(f: impl Fn([u32; 3], u32) -> Option<DVec3>) -> impl Fn(([u32; 3], u32)) -> Check {
    move |(c, max)| {
        let raw = DVec3::from_array(c.map(|x| 2.0 * x as f64 / max as f64 - 1.0));
        let want = if c.iter().any(|&x| x > max) {
            None
        } else {
            raw.try_normalize()
        };
        let got = f(c, max);
        let near = |a: Option<DVec3>, b: Option<DVec3>| match (a, b) {
            (Some(a), Some(b)) => (a - b).length() <= 1e-12,
            (a, b) => a.is_none() && b.is_none(),
        };
        if near(got, want) {
            return Ok(());
        }
        let flip = |v: DVec3| DVec3::new(v.x, -v.y, v.z);
        let c01 = DVec3::from_array(c.map(|x| x as f64 / max as f64));
        wrong(
            vec![format!("code (r, g, b) = {c:?}"), format!("max = {max}")],
            want,
            got,
            &[
                (
                    ABOVE_MAX,
                    want.is_none() && got.is_some() && c.iter().any(|&x| x > max),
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

#[test]
fn exercise_2_decode() -> Result<(), Verdict> {
    exercise(&DECODE, code_case(), check_decode(normals::decode))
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
        wrong(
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

#[test]
fn exercise_3_tangent_frame() -> Result<(), Verdict> {
    exercise(&FRAME, frame_case(), check_frame(normals::tangent_frame))
}

/// The judge's own tests, run without the feature: each classic mistake,
/// planted in a solution, is caught and named (a mutation test of the
/// diagnosis). In exercise mode the output is the student's alone.
#[cfg(not(feature = "exercise"))]
mod mistakes {
    use super::*;
    use judge::{first_wrong, named};

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_1() {
        let cases = || (vector(), max());
        let raw = |n: DVec3, max: u32| {
            n.try_normalize()?;
            Some(code(n / 2.0 + 0.5, max, |x| {
                x.round().clamp(0.0, max as f64)
            }))
        };
        named(first_wrong(cases(), check_encode(raw)), UNNORMALIZED);
        let floor =
            |n: DVec3, max: u32| Some(code(n.try_normalize()? / 2.0 + 0.5, max, f64::floor));
        named(first_wrong(cases(), check_encode(floor)), TRUNCATED);
        let unshifted =
            |n: DVec3, max: u32| Some(code(n.try_normalize()?, max, |x| x.round().max(0.0)));
        named(first_wrong(cases(), check_encode(unshifted)), NO_HALF);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_2() {
        let dx =
            |c: [u32; 3], max: u32| normals::decode(c, max).map(|v| DVec3::new(v.x, -v.y, v.z));
        named(first_wrong(code_case(), check_decode(dx)), DIRECTX);
        let raw = |c: [u32; 3], max: u32| {
            normals::decode(c, max)?;
            Some(DVec3::from_array(
                c.map(|x| 2.0 * x as f64 / max as f64 - 1.0),
            ))
        };
        named(
            first_wrong(code_case(), check_decode(raw)),
            NOT_RENORMALIZED,
        );
        let as_is = |c: [u32; 3], max: u32| {
            normals::decode(c, max)?;
            DVec3::from_array(c.map(|x| x as f64 / max as f64)).try_normalize()
        };
        named(
            first_wrong(code_case(), check_decode(as_is)),
            NO_TWO_C_MINUS_1,
        );
        let unguarded = |c: [u32; 3], max: u32| {
            DVec3::from_array(c.map(|x| 2.0 * x as f64 / max as f64 - 1.0)).try_normalize()
        };
        named(first_wrong(code_case(), check_decode(unguarded)), ABOVE_MAX);
    }

    #[test]
    fn the_judge_names_the_mistakes_of_exercise_3() {
        let with_t = |t: fn(&FrameCase, DVec3) -> DVec3| {
            move |p: [DVec3; 3], uv: [DVec2; 3]| {
                let f = normals::tangent_frame(p, uv)?;
                Some(TangentFrame {
                    t: t(&(p, uv), f.n).normalize(),
                    ..f
                })
            }
        };
        named(
            first_wrong(frame_case(), check_frame(with_t(|(p, _), _| p[1] - p[0]))),
            FIRST_EDGE,
        );
        named(
            first_wrong(
                frame_case(),
                check_frame(with_t(|c, n| {
                    let dv = gradients(c).1;
                    dv - n * n.dot(dv)
                })),
            ),
            U_V_SWAPPED,
        );
        let long = |p: [DVec3; 3], uv: [DVec2; 3]| {
            let f = normals::tangent_frame(p, uv)?;
            Some(TangentFrame {
                t: gradients(&(p, uv)).0,
                ..f
            })
        };
        named(first_wrong(frame_case(), check_frame(long)), NOT_UNIT);
    }
}
