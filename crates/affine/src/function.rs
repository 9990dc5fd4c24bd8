//! The affine functions of slides 11 and 14, and the edge function.

use glam::{DVec2, DVec3};

/// Relative size below which a triangle (or tetrahedron) counts as flat:
/// the sine of its smallest angle, or its volume over the product of its
/// edge lengths.
pub const FLAT: f64 = 1e-12;

/// An affine function of two variables (slide 11):
/// `v(x, y) = a x + b y + c`, that is `v = [a b c] [x y 1]ᵗ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineFunction2 {
    /// Coefficient of `x`: the step `v(x + 1, y) - v(x, y)`.
    pub a: f64,
    /// Coefficient of `y`.
    pub b: f64,
    /// The constant term, `v(0, 0)`.
    pub c: f64,
}

impl AffineFunction2 {
    /// `v(p) = a p.x + b p.y + c`, evaluated by plugging in.
    pub fn eval(&self, p: DVec2) -> f64 {
        self.a * p.x + self.b * p.y + self.c
    }

    /// The edge function of the directed edge from `p` to `q` (slide 12):
    /// `E(x, y) = (p_y - q_y) x + (q_x - p_x) y + (p_x q_y - p_y q_x)`,
    /// zero on the line through `p` and `q`, positive on its left, and equal
    /// to twice the signed area of the triangle `(p, q, (x, y))`.
    ///
    /// Reversing the edge negates every coefficient exactly (floating-point
    /// rounding is symmetric in sign), so two triangles that share an edge
    /// see exactly opposite values at every point: no pixel centre is
    /// claimed by both or by neither.
    pub fn edge(p: DVec2, q: DVec2) -> Self {
        AffineFunction2 {
            a: p.y - q.y,
            b: q.x - p.x,
            c: p.x * q.y - p.y * q.x,
        }
    }
}

/// An affine function of three variables (slide 14):
/// `v(x, y, z) = a x + b y + c z + d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineFunction3 {
    /// Coefficient of `x`.
    pub a: f64,
    /// Coefficient of `y`.
    pub b: f64,
    /// Coefficient of `z`.
    pub c: f64,
    /// The constant term, `v(0, 0, 0)`.
    pub d: f64,
}

impl AffineFunction3 {
    /// `v(p) = a p.x + b p.y + c p.z + d`.
    pub fn eval(&self, p: DVec3) -> f64 {
        self.a * p.x + self.b * p.y + self.c * p.z + self.d
    }

    /// The gradient `(a, b, c)`: the direction in which `v` grows fastest.
    pub fn gradient(&self) -> DVec3 {
        DVec3::new(self.a, self.b, self.c)
    }
}

/// The linear interpolant of `values` over a triangle in 3D (slide 15):
/// of all the affine functions of `(x, y, z)` that take `values` at the
/// three `points`, the one that is constant along the triangle's normal
/// `n = (p1 - p0) × (p2 - p0)`. Every other one differs from it by
/// `k n · (p - p0)` for some `k`, which vanishes on the triangle's plane,
/// so on the triangle they are all this one.
///
/// It is [`interpolant_3d`](crate::interpolant_3d) through the tetrahedron
/// `p0, p1, p2, p0 + n̂` with the value `v0` at the fourth point.
/// `None` if the points are collinear (or not finite).
pub fn interpolant_on_triangle(points: [DVec3; 3], values: [f64; 3]) -> Option<AffineFunction3> {
    let [p0, p1, p2] = points;
    let n = (p1 - p0).cross(p2 - p0);
    let apex = p0 + n.try_normalize()? * (p1 - p0).length().max((p2 - p0).length());
    crate::interpolant_3d(
        [p0, p1, p2, apex],
        [values[0], values[1], values[2], values[0]],
    )
}
