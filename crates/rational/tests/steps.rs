//! Slides 16-21, the steps that lead to the central claim, as properties
//! of the reference: varyings are the functions affine in object
//! coordinates (the object coordinates themselves among them); those are
//! affine in eye coordinates too, not in NDC; and the matrix chain read
//! backwards, `M⁻¹ P⁻¹`, gives the two rows `[e f g h]`, `[i j k l]` that
//! make `v/w_n` and `1/w_n` affine in NDC.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

use affine::{interpolant_3d, seen_through};
use glam::{DMat4, DVec2, DVec3, DVec4, EulerRot};
use proptest::prelude::*;
use rational::{Internal, smooth};

/// `M`: a rotation, then a push down `-z`; `P`: gluPerspective.
fn camera() -> impl Strategy<Value = (DMat4, DMat4)> {
    (
        prop::array::uniform3(-3.2..3.2f64),
        3.0..10.0f64,
        30.0..100.0f32,
        0.5..2.0f32,
    )
        .prop_map(|([rx, ry, rz], distance, fov, aspect)| {
            let m = DMat4::from_translation(DVec3::new(0.0, 0.0, -distance))
                * DMat4::from_euler(EulerRot::XYZ, rx, ry, rz);
            (m, scenes::perspective(fov, aspect).as_dmat4())
        })
}

fn point() -> impl Strategy<Value = DVec3> {
    prop::array::uniform3(-1.0..1.0f64).prop_map(DVec3::from_array)
}

/// An affine function of object coordinates, `v = a x + b y + c z + d`.
fn function() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-2.0..2.0f64).prop_map(DVec4::from_array)
}

fn eval(f: DVec4, p: DVec3) -> f64 {
    f.dot(p.extend(1.0))
}

fn thin(t: [DVec3; 3]) -> bool {
    let (a, b) = (t[1] - t[0], t[2] - t[0]);
    a.cross(b).length() < 0.05 * a.length() * b.length()
}

proptest! {
    /// Slides 16-17: the object coordinates are themselves affine in the
    /// object coordinates (`x_o(x_o, y_o, z_o) = x_o`), so as varyings,
    /// interpolated `smooth`, they give the very point of the triangle the
    /// pixel sees.
    #[test]
    fn the_object_coordinates_are_varyings_too(
        (m, p) in camera(),
        t in [point(), point(), point()],
        l in (0.0..1.0f64, 0.0..1.0f64),
    ) {
        prop_assume!(!thin(t));
        let pm = p * m;
        let clip = t.map(|q| pm * q.extend(1.0));
        prop_assume!(clip.iter().all(|c| c.w > 0.1));
        let ndc = clip.map(|c| c.truncate().truncate() / c.w);
        let (a, b) = if l.0 + l.1 > 1.0 { (1.0 - l.0, 1.0 - l.1) } else { l };
        let weights = [1.0 - a - b, a, b];
        let at = weights[0] * ndc[0] + weights[1] * ndc[1] + weights[2] * ndc[2];
        let internal = [0, 1, 2].map(|k| Internal {
            v_over_w: t[k].to_array().map(|x| x / clip[k].w),
            inv_w: 1.0 / clip[k].w,
        });
        let got = DVec3::from_array(smooth(weights, &internal).map(f64::from));
        let seen = seen_through(pm.inverse(), t, DVec2::new(at.x, at.y));
        prop_assume!(seen.is_some());
        let want = seen.unwrap();
        prop_assert!((got - want).length() <= 1e-5, "smooth gives {got}, the pixel sees {want}");
    }

    /// Slide 18: a function affine in object coordinates is affine in eye
    /// coordinates (`M` is an affine change of frame): the interpolant of
    /// its values at four points, built in *eye* coordinates, predicts its
    /// value at a fifth.
    #[test]
    fn affine_in_object_is_affine_in_eye_coordinates(
        (m, _) in camera(), f in function(), tet in [point(), point(), point(), point()], fifth in point(),
    ) {
        let eye = tet.map(|q| m.transform_point3(q));
        let (e1, e2, e3) = (eye[1] - eye[0], eye[2] - eye[0], eye[3] - eye[0]);
        prop_assume!(e1.dot(e2.cross(e3)).abs() > 0.05 * e1.length() * e2.length() * e3.length());
        let g = interpolant_3d(eye, tet.map(|q| eval(f, q))).unwrap();
        let got = g.eval(m.transform_point3(fifth));
        prop_assert!((got - eval(f, fifth)).abs() <= 1e-8, "{got} vs {}", eval(f, fifth));
    }

    /// Slides 19-21: reading `[x_n w_n, y_n w_n, z_n w_n, w_n]ᵗ = P M p`
    /// backwards, `[v, 1]ᵗ = [a b c d; 0 0 0 1] M⁻¹ P⁻¹ [x_n w_n, ..., w_n]ᵗ`
    /// `= [e f g h; i j k l] [x_n w_n, ..., w_n]ᵗ`; divided by `w_n`, the
    /// two rows give `v / w_n` and `1 / w_n` as affine functions of NDC.
    #[test]
    fn the_rows_e_to_l_make_v_over_w_and_inv_w_affine_in_ndc(
        (m, p) in camera(), f in function(), q in point(),
    ) {
        let back = (p * m).inverse(); // M⁻¹ P⁻¹
        let efgh = back.transpose() * f; // the row [a b c d] M⁻¹ P⁻¹
        let ijkl = back.transpose() * DVec4::W; // the row [0 0 0 1] M⁻¹ P⁻¹
        let clip = p * m * q.extend(1.0);
        prop_assume!(clip.w > 0.1);
        let ndc = (clip.truncate() / clip.w).extend(1.0);
        let (v_over_w, inv_w) = (efgh.dot(ndc), ijkl.dot(ndc));
        prop_assert!((inv_w - 1.0 / clip.w).abs() <= 1e-9 / clip.w, "1/w: {inv_w} vs {}", 1.0 / clip.w);
        prop_assert!((v_over_w - eval(f, q) / clip.w).abs() <= 1e-9 * (1.0 + eval(f, q).abs()) / clip.w);
        prop_assert!((v_over_w / inv_w - eval(f, q)).abs() <= 1e-8 * (1.0 + eval(f, q).abs()));
    }
}

/// Slide 18's other half: affine in eye coordinates is *not* affine in
/// NDC. The depth `z_e` itself, a varying like any other, is fixed by four
/// points in NDC and misses at a fifth by far more than rounding.
#[test]
fn affine_in_eye_is_not_affine_in_ndc() {
    let p = scenes::perspective(60.0, 1.0).as_dmat4();
    let eye = [
        DVec3::new(-1.0, -1.0, -2.0),
        DVec3::new(1.0, -1.0, -3.0),
        DVec3::new(0.0, 1.0, -6.0),
        DVec3::new(0.0, 0.0, -9.0),
    ];
    let ndc = |e: DVec3| p.project_point3(e);
    let g = interpolant_3d(eye.map(ndc), eye.map(|e| e.z)).unwrap();
    let fifth = DVec3::new(0.2, 0.1, -4.0);
    let miss = (g.eval(ndc(fifth)) - fifth.z).abs();
    assert!(miss > 0.1, "z_e through NDC missed by only {miss}");
}
