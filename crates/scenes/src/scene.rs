//! The geometry and cameras of `SCENES.md`.

use glam::{DVec2, DVec3, DVec4, Mat4, Vec2, Vec3};
use std::fmt;

/// Distance from the eye to the near plane, `near = 0.1`.
pub const NEAR: f32 = 0.1;
/// Distance from the eye to the far plane, `far = 100`.
pub const FAR: f32 = 100.0;

/// OpenGL's `gluPerspective(fov_y, aspect, near, far)`: with
/// `f = 1 / tan(fov_y / 2)`, the rows `[f/a, 0, 0, 0]`, `[0, f, 0, 0]`,
/// `[0, 0, (far + near)/(near - far), 2 far near/(near - far)]`,
/// `[0, 0, -1, 0]`. `fov_y` in degrees.
pub fn perspective(fov_y_deg: f32, aspect: f32) -> Mat4 {
    glam::camera::rh::proj::opengl::perspective(fov_y_deg.to_radians(), aspect, NEAR, FAR)
}

/// The window: `width × height` pixels, `y` growing upward.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Viewport {
    /// Normalized device coordinates to window coordinates:
    /// `x_w = (x_n + 1) width / 2`, `y_w = (y_n + 1) height / 2`, `z_w = (z_n + 1) / 2`.
    pub fn window(&self, ndc: DVec3) -> DVec3 {
        DVec3::new(
            (ndc.x + 1.0) * self.width as f64 / 2.0,
            (ndc.y + 1.0) * self.height as f64 / 2.0,
            (ndc.z + 1.0) / 2.0,
        )
    }

    /// Window `(x_w, y_w)` back to NDC `(x_n, y_n)`: the inverse of [`Viewport::window`].
    pub fn ndc(&self, window: DVec2) -> DVec2 {
        DVec2::new(
            2.0 * window.x / self.width as f64 - 1.0,
            2.0 * window.y / self.height as f64 - 1.0,
        )
    }

    /// `width / height`, the aspect ratio `P` is built with.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }
}

/// A textured triangle mesh and the camera that sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Object-space vertex positions `(x_o, y_o, z_o)`.
    pub positions: Vec<Vec3>,
    /// The texture coordinates `(u, v)` glued to each vertex.
    pub tex_coords: Vec<Vec2>,
    /// Triples of indices into `positions`.
    pub triangles: Vec<[usize; 3]>,
    /// Object to eye coordinates (`M` for the quad, `V` for the floor).
    pub model_view: Mat4,
    /// Eye to clip coordinates, `P`.
    pub projection: Mat4,
    /// NDC to window coordinates.
    pub viewport: Viewport,
    /// Squares along each side of the checkerboard.
    pub checks: u32,
}

impl Scene {
    /// `P M`: object coordinates to clip coordinates.
    pub fn clip_from_object(&self) -> Mat4 {
        self.projection * self.model_view
    }

    /// The triangle's three vertices through `P M`, the divide and the
    /// viewport, for a renderer that does not clip: refused when a vertex
    /// lies outside the near or far plane (`z_c < -w_c` or `z_c > w_c`),
    /// where only clipping gives the right picture.
    pub fn project_unclipped(&self, triangle: [usize; 3]) -> Result<[Projected; 3], NeedsClipping> {
        let pm = self.clip_from_object().as_dmat4();
        let mut out = [Projected::default(); 3];
        for (slot, &k) in out.iter_mut().zip(&triangle) {
            let clip = pm * self.positions[k].as_dvec3().extend(1.0);
            if !(clip.z >= -clip.w && clip.z <= clip.w) {
                let z_eye = self.model_view.transform_point3(self.positions[k]).z;
                return Err(NeedsClipping { z_eye });
            }
            let ndc = clip.truncate() / clip.w;
            *slot = Projected {
                clip,
                window: self.viewport.window(ndc),
            };
        }
        Ok(out)
    }

    /// `Ok` when every triangle lies between the near and far planes, as
    /// a scene drawn without clipping needs; otherwise the first
    /// [`project_unclipped`](Self::project_unclipped) refuses.
    pub fn ensure_unclipped(&self) -> Result<(), NeedsClipping> {
        for &triangle in &self.triangles {
            self.project_unclipped(triangle)?;
        }
        Ok(())
    }
}

/// A vertex after the vertex shader (`clip = P M p`), the divide and the viewport.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Projected {
    /// Clip coordinates `(x_c, y_c, z_c, w_c)`.
    pub clip: DVec4,
    /// Window coordinates `(x_w, y_w, z_w)`.
    pub window: DVec3,
}

/// A vertex lies outside the near or far plane: the triangle needs clipping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeedsClipping {
    /// The vertex's eye-space depth `z_e`.
    pub z_eye: f32,
}

impl fmt::Display for NeedsClipping {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a vertex at z_e = {} lies outside the near ({NEAR}) or far ({FAR}) plane; this binary does not clip (the clipping crate does)",
            self.z_eye
        )
    }
}

impl std::error::Error for NeedsClipping {}

/// Scene `quad`: the square `[-1, 1]²` in the plane `z = 0`, tilted about
/// `x` and pushed down the `-z` axis (slides 7-9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quad {
    /// Panel width in pixels.
    pub width: u32,
    /// Panel height in pixels.
    pub height: u32,
    /// Degrees; a positive tilt tips the top edge away from the eye.
    pub tilt_deg: f32,
    /// Vertical field of view in degrees.
    pub fov_deg: f32,
    /// Distance from the eye to the quad's centre.
    pub distance: f32,
    /// Squares along each side of the checkerboard.
    pub checks: u32,
}

impl Default for Quad {
    fn default() -> Self {
        Quad {
            width: 512,
            height: 512,
            tilt_deg: 60.0,
            fov_deg: 60.0,
            distance: 3.0,
            checks: 8,
        }
    }
}

impl Quad {
    /// `M = translation(0, 0, -distance) · rotation_x(-tilt)`.
    pub fn model(&self) -> Mat4 {
        Mat4::from_translation(Vec3::new(0.0, 0.0, -self.distance))
            * Mat4::from_rotation_x(-self.tilt_deg.to_radians())
    }

    /// The scene: corners `p0..p3` counter-clockwise from `(-1, -1, 0)` with
    /// `t0..t3` from `(0, 0)`, triangles `(p0, p1, p2)` and `(p0, p2, p3)`.
    pub fn scene(&self) -> Scene {
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        let positions = corners.map(|(x, y)| Vec3::new(x, y, 0.0));
        let camera = (self.model(), self.fov_deg, self.width, self.height);
        square(positions, camera, self.checks)
    }
}

/// Scene `floor`: the square of half-size `extent` in the plane `y = -1`,
/// which runs behind the eye, so its triangles must be clipped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Floor {
    /// Panel width in pixels.
    pub width: u32,
    /// Panel height in pixels.
    pub height: u32,
    /// Degrees; a positive pitch looks down.
    pub pitch_deg: f32,
    /// Half the side of the floor, `F`.
    pub extent: f32,
    /// Vertical field of view in degrees.
    pub fov_deg: f32,
    /// Squares along each side of the checkerboard.
    pub checks: u32,
}

impl Default for Floor {
    fn default() -> Self {
        Floor {
            width: 512,
            height: 512,
            pitch_deg: 20.0,
            extent: 50.0,
            fov_deg: 60.0,
            checks: 100,
        }
    }
}

impl Floor {
    /// `V = rotation_x(pitch)`.
    pub fn view(&self) -> Mat4 {
        Mat4::from_rotation_x(self.pitch_deg.to_radians())
    }

    /// The scene: corners `c0 = (-F, -1, F)`, `c1 = (F, -1, F)`,
    /// `c2 = (F, -1, -F)`, `c3 = (-F, -1, -F)` with texture coordinates
    /// `(0, 0)`, `(1, 0)`, `(1, 1)`, `(0, 1)`, triangles `(c0, c1, c2)` and
    /// `(c0, c2, c3)`.
    pub fn scene(&self) -> Scene {
        let f = self.extent;
        let corners = [(-f, f), (f, f), (f, -f), (-f, -f)];
        let positions = corners.map(|(x, z)| Vec3::new(x, -1.0, z));
        let camera = (self.view(), self.fov_deg, self.width, self.height);
        square(positions, camera, self.checks)
    }
}

/// A square of four corners counter-clockwise, with the texture
/// coordinates `(0, 0)`, `(1, 0)`, `(1, 1)`, `(0, 1)` glued to them and the
/// triangles `(0, 1, 2)`, `(0, 2, 3)`, seen by the camera `(model-view,
/// vertical field of view in degrees, width, height)`.
fn square(positions: [Vec3; 4], camera: (Mat4, f32, u32, u32), checks: u32) -> Scene {
    let (model_view, fov_deg, width, height) = camera;
    let viewport = Viewport { width, height };
    Scene {
        positions: positions.to_vec(),
        tex_coords: [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
            .map(|(u, v)| Vec2::new(u, v))
            .to_vec(),
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        model_view,
        projection: perspective(fov_deg, viewport.aspect()),
        viewport,
        checks,
    }
}

/// Scene `skybox`: the eye at the centre of the cube `[-1, 1]³`, looking
/// around inside a cube map (slides 37-39). Only the camera lives here; the
/// cube and its cube map belong to the `cubemap` crate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Skybox {
    /// Panel width in pixels.
    pub width: u32,
    /// Panel height in pixels.
    pub height: u32,
    /// Vertical field of view in degrees.
    pub fov_deg: f32,
    /// Degrees; a positive yaw turns the view to the right.
    pub yaw_deg: f32,
    /// Degrees; a positive pitch looks down.
    pub pitch_deg: f32,
}

impl Default for Skybox {
    fn default() -> Self {
        Skybox {
            width: 512,
            height: 512,
            fov_deg: 90.0,
            yaw_deg: 30.0,
            pitch_deg: 20.0,
        }
    }
}

impl Skybox {
    /// `V = rotation_x(pitch) · rotation_y(yaw)`.
    pub fn view(&self) -> Mat4 {
        Mat4::from_rotation_x(self.pitch_deg.to_radians())
            * Mat4::from_rotation_y(self.yaw_deg.to_radians())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    #[test]
    fn perspective_is_glu_perspective() {
        let (fov, a) = (60f32, 1.5f32);
        let f = 1.0 / (fov.to_radians() / 2.0).tan();
        let p = perspective(fov, a);
        let rows = [
            Vec4::new(f / a, 0.0, 0.0, 0.0),
            Vec4::new(0.0, f, 0.0, 0.0),
            Vec4::new(
                0.0,
                0.0,
                (FAR + NEAR) / (NEAR - FAR),
                2.0 * FAR * NEAR / (NEAR - FAR),
            ),
            Vec4::new(0.0, 0.0, -1.0, 0.0),
        ];
        for (k, row) in rows.iter().enumerate() {
            assert!((p.row(k) - *row).abs().max_element() < 1e-5, "row {k}");
        }
    }

    #[test]
    fn a_quad_through_the_near_plane_needs_clipping() {
        assert_eq!(Quad::default().scene().ensure_unclipped(), Ok(()));
        let close = Quad {
            distance: 0.6,
            tilt_deg: 80.0,
            ..Quad::default()
        };
        let refused = close.scene().ensure_unclipped();
        assert!(
            matches!(refused, Err(NeedsClipping { z_eye }) if z_eye > -NEAR),
            "{refused:?}"
        );
        assert!(Floor::default().scene().ensure_unclipped().is_err());
    }

    #[test]
    fn positive_tilt_tips_the_top_edge_away() {
        let m = Quad::default().model();
        let top = m.transform_point3(Vec3::new(0.0, 1.0, 0.0));
        let bottom = m.transform_point3(Vec3::new(0.0, -1.0, 0.0));
        assert!(top.z < bottom.z);
    }

    #[test]
    fn positive_pitch_looks_down() {
        let ahead = Floor::default()
            .view()
            .transform_point3(Vec3::new(0.0, 0.0, -10.0));
        assert!(
            ahead.y > 0.0,
            "a point straight ahead appears above the centre"
        );
    }

    #[test]
    fn positive_yaw_turns_right() {
        let v = Skybox {
            pitch_deg: 0.0,
            ..Skybox::default()
        }
        .view();
        let right = v.transform_point3(Vec3::new(1.0, 0.0, -1.0));
        assert!(right.x > 0.0 && right.x < 1.0 && right.z < -1.0);
    }

    #[test]
    fn viewport_maps_ndc_corners_to_window_corners() {
        let vp = Viewport {
            width: 333,
            height: 217,
        };
        assert_eq!(vp.window(DVec3::new(-1.0, -1.0, -1.0)), DVec3::ZERO);
        assert_eq!(vp.window(DVec3::ONE), DVec3::new(333.0, 217.0, 1.0));
        let w = DVec2::new(10.5, 20.5);
        assert!((vp.window(vp.ndc(w).extend(0.0)).truncate() - w).length() < 1e-12);
    }
}
