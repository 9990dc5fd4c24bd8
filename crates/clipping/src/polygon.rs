//! Clip-space vertices, the six planes of the view volume, and polygons.

use glam::DVec4;

/// A vertex after the vertex shader: clip coordinates `(x_c, y_c, z_c,
/// w_c)` and `N` varyings (kept in `f64` through clipping, so that a vertex
/// made on a plane is not rounded to `f32` before it is interpolated).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex<const N: usize> {
    /// Clip coordinates.
    pub clip: DVec4,
    /// The varying variables.
    pub varyings: [f64; N],
}

/// One of the six planes that bound the view volume
/// `-w <= x <= w`, `-w <= y <= w`, `-w <= z <= w`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plane {
    /// `x = -w`.
    Left,
    /// `x = w`.
    Right,
    /// `y = -w`.
    Bottom,
    /// `y = w`.
    Top,
    /// `z = -w`: the near plane.
    Near,
    /// `z = w`: the far plane.
    Far,
}

impl Plane {
    /// All six, in the order the clipper visits them (near first: after it
    /// every vertex has `w >= 0`).
    pub const ALL: [Plane; 6] = [
        Plane::Near,
        Plane::Far,
        Plane::Left,
        Plane::Right,
        Plane::Bottom,
        Plane::Top,
    ];
}

/// Room for the vertices of a clipped polygon. Each of the six planes
/// adds at most one vertex to a convex polygon, so a triangle clipped once
/// has at most `3 + 6 = 9`. Clipped again it can gain up to six more,
/// `9 + 6`: a vertex put on one plane may sit a rounding error outside
/// another, and cutting it off replaces it by two points beside it.
pub const MAX_VERTICES: usize = 15;

/// A convex polygon of at most [`MAX_VERTICES`] clip-space vertices, kept
/// in a fixed array so that clipping never allocates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polygon<const N: usize> {
    vertices: [ClipVertex<N>; MAX_VERTICES],
    len: usize,
    overflowed: bool,
}

impl<const N: usize> Polygon<N> {
    /// The polygon with no vertices.
    pub fn empty() -> Self {
        let zero = ClipVertex {
            clip: DVec4::ZERO,
            varyings: [0.0; N],
        };
        Polygon {
            vertices: [zero; MAX_VERTICES],
            len: 0,
            overflowed: false,
        }
    }

    /// The polygon with no vertices, marked [`overflowed`](Self::overflowed).
    pub(crate) fn overflowed_empty() -> Self {
        Polygon {
            overflowed: true,
            ..Self::empty()
        }
    }

    /// A triangle.
    pub fn triangle(t: [ClipVertex<N>; 3]) -> Self {
        let mut p = Self::empty();
        for v in t {
            p.push(v);
        }
        p
    }

    /// Appends a vertex. Beyond [`MAX_VERTICES`] it is not stored and the
    /// polygon is marked [`overflowed`](Self::overflowed). The property
    /// tests and the fuzz target find no triangle that gets there, clipped
    /// once or twice; a polygon clipped more often, or one lying along a
    /// plane to within rounding (which then looks non-convex to it), can.
    pub fn push(&mut self, v: ClipVertex<N>) {
        if self.len < MAX_VERTICES {
            self.vertices[self.len] = v;
            self.len += 1;
        } else {
            self.overflowed = true;
        }
    }

    /// Whether a [`push`](Self::push) found the polygon full and dropped
    /// its vertex.
    pub fn overflowed(&self) -> bool {
        self.overflowed
    }
    /// The vertices, in order around the polygon.
    pub fn vertices(&self) -> &[ClipVertex<N>] {
        &self.vertices[..self.len]
    }

    /// The number of vertices.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it has no vertices.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The fan of triangles `(v0, v_k, v_{k+1})` that covers the convex
    /// polygon: `len - 2` triangles, none for fewer than three vertices.
    pub fn fan(&self) -> impl Iterator<Item = [ClipVertex<N>; 3]> + '_ {
        let v = self.vertices();
        (1..v.len().saturating_sub(1)).map(move |k| [v[0], v[k], v[k + 1]])
    }
}
