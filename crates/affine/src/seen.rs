//! The point of a triangle seen through a pixel (slides 19-21).

use glam::{DMat4, DVec2, DVec3, DVec4};

/// `(P M)⁻¹`: NDC (with the `w` the divide took away) back to object
/// coordinates, what [`seen_through`] unprojects with.
pub fn object_from_ndc(scene: &scenes::Scene) -> DMat4 {
    scene.clip_from_object().as_dmat4().inverse()
}

/// The object-space point of the plane of `triangle` seen through the NDC
/// point `ndc = (x_n, y_n)`. From `[x_n w_n, y_n w_n, z_n w_n, w_n]ᵗ = P M
/// [x_o, y_o, z_o, 1]ᵗ`, the object points that project to `(x_n, y_n)`
/// form a line: unproject `(x_n, y_n, -1)` and `(x_n, y_n, 1)` with
/// `(P M)⁻¹` (`object_from_ndc`), divide by the fourth coordinate, and meet
/// the line with the triangle's plane. `None` if the line runs parallel to
/// the plane (or the triangle is degenerate).
pub fn seen_through(object_from_ndc: DMat4, triangle: [DVec3; 3], ndc: DVec2) -> Option<DVec3> {
    let [p0, p1, p2] = triangle;
    let normal = (p1 - p0).cross(p2 - p0);
    let unproject = |z_n: f64| {
        let h = object_from_ndc * DVec4::new(ndc.x, ndc.y, z_n, 1.0);
        h.truncate() / h.w
    };
    let (near, far) = (unproject(-1.0), unproject(1.0));
    let along = normal.dot(far - near);
    if along == 0.0 || !along.is_finite() {
        return None;
    }
    let t = normal.dot(p0 - near) / along;
    Some(near + t * (far - near))
}
