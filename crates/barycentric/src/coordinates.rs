//! The reference solution of the exercises: barycentric coordinates and
//! the top-left rule. The student's version of this file is `exercise.rs`.

use affine::AffineFunction2;
use glam::{DVec2, DVec3};

/// Exercise 1 (slides 12-13): the barycentric coordinates of a triangle in
/// the plane, as functions: the three affine `λ_k(x, y)` with
/// `λ_k(p_k) = 1` and `λ_k(p_m) = 0` for `m ≠ k`.
///
/// `λ_k` vanishes on the edge opposite `p_k`, so it is that edge's edge
/// function scaled to be 1 at `p_k`, where it equals twice the triangle's
/// signed area: `λ_k = E_k / 2A` with `E_k = edge(p_{k+1}, p_{k+2})`
/// (indices mod 3) and `2A = (p1 - p0) × (p2 - p0)`.
/// `None` when the points are collinear or not finite.
///
/// ```
/// use barycentric::barycentric_functions;
/// use glam::DVec2;
///
/// let [l0, l1, l2] = barycentric_functions([DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
/// let p = DVec2::new(0.25, 0.5);
/// assert_eq!([l0.eval(p), l1.eval(p), l2.eval(p)], [0.25, 0.25, 0.5]);
/// ```
pub fn barycentric_functions(triangle: [DVec2; 3]) -> Option<[AffineFunction2; 3]> {
    let [p0, p1, p2] = triangle;
    // Twice the signed area, from differences (accurate even far from the origin).
    let area2 = (p1 - p0).perp_dot(p2 - p0);
    let scale = (p1 - p0).length() * (p2 - p0).length();
    if !area2.is_finite() || area2.abs() <= affine::FLAT * scale {
        return None;
    }
    Some([0, 1, 2].map(|k| {
        let e = AffineFunction2::edge(triangle[(k + 1) % 3], triangle[(k + 2) % 3]);
        AffineFunction2 {
            a: e.a / area2,
            b: e.b / area2,
            c: e.c / area2,
        }
    }))
}

/// Exercise 2 (`SCENES.md`, coverage): the top-left rule. For the directed
/// edge `p → q` of a counter-clockwise triangle in window coordinates
/// (`y` up, so the inside is on the edge's left), whether a pixel centre
/// exactly on the edge belongs to this triangle: it does on a **top** edge
/// (horizontal, the triangle below it: the edge runs right to left) and on
/// a **left** edge (the triangle on its right: the edge runs downward).
///
/// Two triangles that share an edge traverse it in opposite directions, so
/// exactly one of them owns the centres on it.
pub fn is_top_left(p: DVec2, q: DVec2) -> bool {
    let top = p.y == q.y && q.x < p.x;
    let left = q.y < p.y;
    top || left
}

/// Exercise 3 (slides 14-17): the barycentric coordinates of a point `p`
/// on the plane of a triangle in 3D: `p = λ0 p0 + λ1 p1 + λ2 p2` with
/// `λ0 + λ1 + λ2 = 1`.
///
/// Each `λ_k` is the signed area of the triangle `p` makes with the edge
/// opposite `p_k`, over the whole area, measured along the normal
/// `n = (p1 - p0) × (p2 - p0)`:
/// `λ_k = n · ((p_{k+1} - p) × (p_{k+2} - p)) / (n · n)`. (For a point off
/// the plane this gives the coordinates of its projection onto the plane.)
/// `None` when the triangle is degenerate or an input is not finite.
pub fn barycentric_3d(triangle: [DVec3; 3], p: DVec3) -> Option<[f64; 3]> {
    let [p0, p1, p2] = triangle;
    let n = (p1 - p0).cross(p2 - p0);
    let nn = n.dot(n);
    let scale = (p1 - p0).length_squared() * (p2 - p0).length_squared();
    if !nn.is_finite() || nn <= affine::FLAT * affine::FLAT * scale || !p.is_finite() {
        return None;
    }
    let area = |a: DVec3, b: DVec3| n.dot((a - p).cross(b - p)) / nn;
    Some([area(p1, p2), area(p2, p0), area(p0, p1)])
}
