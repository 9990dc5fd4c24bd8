//! The reference solution of the exercises: solving for an affine
//! function's coefficients, and evaluating it incrementally along a row.
//! The student's version of this file is `exercise.rs`.

use crate::{AffineFunction2, AffineFunction3, FLAT};
use glam::{DMat2, DMat3, DVec2, DVec3};

/// Exercise 1 (slide 13): the linear interpolant of `values` at three
/// non-collinear `points`: the affine `v(x, y) = a x + b y + c` with
/// `v(points[k]) = values[k]`.
///
/// Writing `v = v0 + g · (p - p0)` with the gradient `g = (a, b)`, the
/// other two vertices give the 2×2 system `(p_k - p0) · g = v_k - v0`;
/// then `c = v0 - g · p0`. `None` when the points are collinear, or any
/// input is not finite.
///
/// ```
/// use affine::interpolant_2d;
/// use glam::DVec2;
///
/// // v = 2x + 4y + 1 takes 1, 3, 5 at (0, 0), (1, 0), (0, 1).
/// let v = interpolant_2d([DVec2::ZERO, DVec2::X, DVec2::Y], [1.0, 3.0, 5.0]).unwrap();
/// assert_eq!((v.a, v.b, v.c), (2.0, 4.0, 1.0));
/// assert_eq!(v.eval(DVec2::new(0.5, 0.5)), 4.0);
///
/// // Three points on a line fix nothing.
/// assert!(interpolant_2d([DVec2::ZERO, DVec2::X, 2.0 * DVec2::X], [1.0, 3.0, 5.0]).is_none());
/// ```
pub fn interpolant_2d(points: [DVec2; 3], values: [f64; 3]) -> Option<AffineFunction2> {
    let [p0, p1, p2] = points;
    let (e1, e2) = (p1 - p0, p2 - p0);
    let rows = DMat2::from_cols(e1, e2).transpose();
    let det = rows.determinant();
    if !det.is_finite() || det.abs() <= FLAT * e1.length() * e2.length() {
        return None;
    }
    let g = rows.inverse() * DVec2::new(values[1] - values[0], values[2] - values[0]);
    let f = AffineFunction2 {
        a: g.x,
        b: g.y,
        c: values[0] - g.dot(p0),
    };
    [f.a, f.b, f.c].iter().all(|x| x.is_finite()).then_some(f)
}

/// Exercise 2 (slide 12): incremental evaluation along a row. Writes
/// `out[k] = v(start.x + k, start.y)` for every `k`, by plugging in once,
/// at `start`, and then stepping: `v(x + 1, y) = v(x, y) + a`.
///
/// ```
/// use affine::{AffineFunction2, eval_row};
/// use glam::DVec2;
///
/// let v = AffineFunction2 { a: 0.25, b: 1.0, c: 0.0 };
/// let mut row = [0.0; 4];
/// eval_row(&v, DVec2::new(0.5, 2.5), &mut row);
/// assert_eq!(row, [2.625, 2.875, 3.125, 3.375]);
/// ```
pub fn eval_row(f: &AffineFunction2, start: DVec2, out: &mut [f64]) {
    let mut v = f.eval(start);
    for slot in out {
        *slot = v;
        v += f.a;
    }
}

/// Exercise 3 (slide 14): the affine `v(x, y, z) = a x + b y + c z + d`
/// that takes `values[k]` at the four vertices of a tetrahedron.
///
/// As in exercise 1: `v = v0 + g · (p - p0)`, the 3×3 system
/// `(p_k - p0) · g = v_k - v0` for `k = 1, 2, 3`, then `d = v0 - g · p0`.
/// `None` when the points are coplanar, or any input is not finite.
pub fn interpolant_3d(points: [DVec3; 4], values: [f64; 4]) -> Option<AffineFunction3> {
    let [p0, p1, p2, p3] = points;
    let (e1, e2, e3) = (p1 - p0, p2 - p0, p3 - p0);
    let rows = DMat3::from_cols(e1, e2, e3).transpose();
    let det = rows.determinant();
    if !det.is_finite() || det.abs() <= FLAT * e1.length() * e2.length() * e3.length() {
        return None;
    }
    let dv = DVec3::new(
        values[1] - values[0],
        values[2] - values[0],
        values[3] - values[0],
    );
    let g = rows.inverse() * dv;
    let f = AffineFunction3 {
        a: g.x,
        b: g.y,
        c: g.z,
        d: values[0] - g.dot(p0),
    };
    [f.a, f.b, f.c, f.d]
        .iter()
        .all(|x| x.is_finite())
        .then_some(f)
}
