//! The reference solution of the exercises: the mirror bounce and
//! refraction. The student's version of this file is `exercise.rs`.

use glam::DVec3;

/// Exercise 1 (slide 34): the mirror bounce of `w` about the unit normal
/// `n`, `B(w) = 2 (w · n) n - w`. With `w` pointing from the surface
/// towards the eye, `B(w)` points from the surface towards what the
/// mirror shows: the angle in equals the angle out, in the plane of `w`
/// and `n`.
///
/// ```
/// use glam::DVec3;
/// let w = DVec3::new(1.0, 1.0, 0.0);
/// assert_eq!(reflection::bounce(w, DVec3::Y), DVec3::new(-1.0, 1.0, 0.0));
/// ```
pub fn bounce(w: DVec3, n: DVec3) -> DVec3 {
    2.0 * w.dot(n) * n - w
}

/// Exercise 2 (slide 43): GLSL's `refract(i, n, eta)` for the unit
/// incident direction `i` (travelling *towards* the surface), the unit
/// normal `n` on its side, and the ratio of refractive indices
/// `eta = η₁ / η₂`:
/// `k = 1 - η² (1 - (n · i)²)`; `None` when `k < 0` (total internal
/// reflection; GLSL returns the zero vector there), else
/// `η i - (η (n · i) + √k) n`.
///
/// ```
/// use glam::DVec3;
/// // Straight in, straight through, whatever eta.
/// assert_eq!(reflection::refract(-DVec3::Z, DVec3::Z, 0.6667), Some(-DVec3::Z));
/// ```
pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let cos = n.dot(i);
    let k = 1.0 - eta * eta * (1.0 - cos * cos);
    (k >= 0.0).then(|| eta * i - (eta * cos + k.sqrt()) * n)
}
