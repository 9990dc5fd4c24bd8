//! Tangent space: the frame in which a normal map's normals are written.

use glam::DVec3;

/// The frame of a surface point in which a tangent-space normal map is
/// written: `t` along `u`, `b` along `v`, `n` out of the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentFrame {
    /// The tangent, the unit direction in which `u` grows.
    pub t: DVec3,
    /// The bitangent, the unit direction in which `v` grows.
    pub b: DVec3,
    /// The unit normal of the surface.
    pub n: DVec3,
    /// Whether the texture is mirrored here (`b = -n × t`).
    pub mirrored: bool,
}

impl TangentFrame {
    /// A tangent-space vector in the frame's space (eye space, when the
    /// frame is): `normalize(n_t.x t + n_t.y b + n_t.z n)`.
    pub fn to_frame(&self, n_t: DVec3) -> Option<DVec3> {
        (n_t.x * self.t + n_t.y * self.b + n_t.z * self.n).try_normalize()
    }

    /// A vector of the frame's space in tangent space: `(v · t, v · b, v · n)`.
    pub fn to_tangent(&self, v: DVec3) -> DVec3 {
        DVec3::new(v.dot(self.t), v.dot(self.b), v.dot(self.n))
    }
}

/// Between the two conventions of normal maps: OpenGL and glTF store `+y`
/// (up) in green, DirectX stores `-y`. The conversion negates `y`, and is
/// its own inverse.
pub fn flip_green(n: DVec3) -> DVec3 {
    DVec3::new(n.x, -n.y, n.z)
}
