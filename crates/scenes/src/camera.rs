//! What a [`View`] can be asked to do as a student handles it live: turn
//! its camera (or tilt its quad), change its field of view, be resized,
//! be reset, take the next shading or material. Each is a method of the
//! view, so that the window and any other program move a scene the same
//! way, and each keeps the view one the command line accepts
//! (`SCENES.md`'s ranges).

use crate::vocabulary::{Convention, Filter, Material, SceneRequest, Shade, View};
use crate::{Floor, Quad, Skybox};
use std::path::{Path, PathBuf};

/// The largest tilt a move reaches, in degrees (`SCENES.md`: below 90).
pub const MAX_TILT: f32 = 89.0;

/// The field of view a move keeps within, in degrees.
pub const FOV_RANGE: (f32, f32) = (5.0, 150.0);

impl View {
    /// The panel's size in pixels, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        self.scene.size()
    }

    /// The same scene drawn at `width x height`.
    pub fn resize(&mut self, width: u32, height: u32) {
        match &mut self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                (q.width, q.height) = (width, height)
            }
            SceneRequest::Floor(f) => (f.width, f.height) = (width, height),
            SceneRequest::Skybox(s, _) => (s.width, s.height) = (width, height),
        }
    }

    /// The vertical field of view, in degrees.
    pub fn fov_deg(&self) -> f32 {
        match &self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                q.fov_deg
            }
            SceneRequest::Floor(f) => f.fov_deg,
            SceneRequest::Skybox(s, _) => s.fov_deg,
        }
    }

    /// The field of view set to `fov_deg`, kept within [`FOV_RANGE`].
    pub fn set_fov_deg(&mut self, fov_deg: f32) {
        let fov_deg = fov_deg.clamp(FOV_RANGE.0, FOV_RANGE.1);
        match &mut self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                q.fov_deg = fov_deg
            }
            SceneRequest::Floor(f) => f.fov_deg = fov_deg,
            SceneRequest::Skybox(s, _) => s.fov_deg = fov_deg,
        }
    }

    /// The degrees a drag of one pixel turns: the quad tips 180 degrees
    /// across the panel's height; the floor and the sky follow the hand
    /// (a pixel is a pixel's worth of the field of view).
    pub fn degrees_per_pixel(&self) -> f32 {
        let height = self.size().1.max(1) as f32;
        match &self.scene {
            SceneRequest::Quad(..) | SceneRequest::Mirror(..) | SceneRequest::Bumps(..) => {
                180.0 / height
            }
            _ => self.fov_deg() / height,
        }
    }

    /// A turn by `right` and `down` degrees, as a hand moves it: the quad
    /// tilts by `down` (within [`MAX_TILT`]); the floor's camera pitches
    /// by `-down`; the sky's yaws by `-right` (wrapped into `(-180, 180]`)
    /// and pitches by `-down` (within 90 degrees).
    pub fn turn(&mut self, right: f32, down: f32) {
        match &mut self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                q.tilt_deg = (q.tilt_deg + down).clamp(-MAX_TILT, MAX_TILT)
            }
            SceneRequest::Floor(f) => f.pitch_deg = pitch(f.pitch_deg - down),
            SceneRequest::Skybox(s, _) => {
                s.yaw_deg = yaw(s.yaw_deg - right);
                s.pitch_deg = pitch(s.pitch_deg - down);
            }
        }
    }

    /// The camera (and the quad's tilt) back to `SCENES.md`'s defaults;
    /// the size, the files and the rest stay.
    pub fn reset_camera(&mut self) {
        match &mut self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                let d = Quad::default();
                (q.tilt_deg, q.fov_deg) = (d.tilt_deg, d.fov_deg);
            }
            SceneRequest::Floor(f) => {
                let d = Floor::default();
                (f.pitch_deg, f.fov_deg) = (d.pitch_deg, d.fov_deg);
            }
            SceneRequest::Skybox(s, _) => {
                let d = Skybox::default();
                (s.yaw_deg, s.pitch_deg, s.fov_deg) = (d.yaw_deg, d.pitch_deg, d.fov_deg);
            }
        }
    }

    /// The shadings the scene offers, in the order a key steps through
    /// them (empty: `skybox` and `mirror` show the cube map's texels).
    pub fn shades(&self) -> &'static [Shade] {
        match &self.scene {
            SceneRequest::Quad(_) | SceneRequest::Floor(_) => &[Shade::Checker, Shade::Uv],
            SceneRequest::Bumps(..) => &[Shade::Lit, Shade::Normal, Shade::Checker, Shade::Uv],
            SceneRequest::Skybox(..) | SceneRequest::Mirror(..) => &[],
        }
    }

    /// The next of [`View::shades`] after the current one.
    pub fn next_shade(&mut self) {
        let shades = self.shades();
        if let Some(k) = shades.iter().position(|&s| s == self.shade) {
            self.shade = shades[(k + 1) % shades.len()];
        }
    }

    /// The filters the scene's texture offers: the checkerboard (and a
    /// texture in its place) all three, a cube map nearest and (seamless)
    /// bilinear, the uv image and the normal map only nearest.
    pub fn filters(&self) -> &'static [Filter] {
        use Filter::*;
        match (&self.scene, self.shade) {
            (SceneRequest::Quad(_) | SceneRequest::Floor(_), Shade::Checker) => {
                &[Nearest, Bilinear, Mipmapped]
            }
            (SceneRequest::Skybox(..) | SceneRequest::Mirror(..), _) => &[Nearest, Bilinear],
            _ => &[Nearest],
        }
    }

    /// `mirror`: mirror becomes glass and glass mirror; other scenes stay.
    pub fn toggle_material(&mut self) {
        if let SceneRequest::Mirror(_, material, ..) = &mut self.scene {
            *material = match material {
                Material::Mirror => Material::Glass,
                Material::Glass => Material::Mirror,
            }
        }
    }

    /// `bumps`: the normal map's green read up (OpenGL) or down
    /// (DirectX), the other way; other scenes stay.
    pub fn toggle_convention(&mut self) {
        if let SceneRequest::Bumps(_, _, convention) = &mut self.scene {
            *convention = match convention {
                Convention::Gl => Convention::Dx,
                Convention::Dx => Convention::Gl,
            }
        }
    }

    /// The quad's geometry and camera (`quad`, `mirror`, `bumps`).
    pub fn quad(&self) -> Option<&Quad> {
        match &self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                Some(q)
            }
            _ => None,
        }
    }

    /// [`View::quad`], to change.
    pub fn quad_mut(&mut self) -> Option<&mut Quad> {
        match &mut self.scene {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                Some(q)
            }
            _ => None,
        }
    }

    /// `floor`'s camera.
    pub fn floor(&self) -> Option<&Floor> {
        match &self.scene {
            SceneRequest::Floor(f) => Some(f),
            _ => None,
        }
    }

    /// [`View::floor`], to change.
    pub fn floor_mut(&mut self) -> Option<&mut Floor> {
        match &mut self.scene {
            SceneRequest::Floor(f) => Some(f),
            _ => None,
        }
    }

    /// `skybox`'s camera.
    pub fn skybox(&self) -> Option<&Skybox> {
        match &self.scene {
            SceneRequest::Skybox(s, _) => Some(s),
            _ => None,
        }
    }

    /// Whether the scene reads an environment, whose exposure a key sets.
    pub fn has_environment(&self) -> bool {
        matches!(
            self.scene,
            SceneRequest::Skybox(..) | SceneRequest::Mirror(..)
        )
    }

    /// `skybox`, `mirror`: the environment's file (`None`: the procedural one).
    pub fn environment(&self) -> Option<&Path> {
        match &self.scene {
            SceneRequest::Skybox(_, path) | SceneRequest::Mirror(.., path) => path.as_deref(),
            _ => None,
        }
    }

    /// `skybox`, `mirror`: the environment read from `path`; other scenes stay.
    pub fn set_environment(&mut self, path: Option<PathBuf>) {
        if let SceneRequest::Skybox(_, env) | SceneRequest::Mirror(.., env) = &mut self.scene {
            *env = path;
        }
    }

    /// `bumps`: the normal map's file (`None`: the procedural one).
    pub fn normal_map(&self) -> Option<&Path> {
        match &self.scene {
            SceneRequest::Bumps(_, path, _) => path.as_deref(),
            _ => None,
        }
    }

    /// The checkerboard's squares a side (`skybox` and `mirror`: none, 0).
    pub fn checks(&self) -> u32 {
        match &self.scene {
            SceneRequest::Quad(q) | SceneRequest::Bumps(q, ..) => q.checks,
            SceneRequest::Floor(f) => f.checks,
            SceneRequest::Skybox(..) | SceneRequest::Mirror(..) => 0,
        }
    }

    /// Whether the scene reads a 2D texture in place of its checkerboard.
    pub fn has_texture(&self) -> bool {
        matches!(self.scene, SceneRequest::Quad(_) | SceneRequest::Floor(_))
    }
}

impl View {
    /// One line naming the scene and where its camera is, as a status
    /// line shows it: `quad: tilt 60 deg, fov 60 deg`.
    pub fn caption(&self) -> String {
        let deg = |d: f32| {
            let tenth = format!("{d:.1}");
            format!("{} deg", tenth.strip_suffix(".0").unwrap_or(&tenth))
        };
        match &self.scene {
            SceneRequest::Quad(q) => {
                format!("quad: tilt {}, fov {}", deg(q.tilt_deg), deg(q.fov_deg))
            }
            SceneRequest::Floor(f) => {
                format!("floor: pitch {}, fov {}", deg(f.pitch_deg), deg(f.fov_deg))
            }
            SceneRequest::Skybox(s, _) => format!(
                "skybox: yaw {}, pitch {}, fov {}",
                deg(s.yaw_deg),
                deg(s.pitch_deg),
                deg(s.fov_deg)
            ),
            SceneRequest::Mirror(q, material, eta, _) => format!(
                "mirror: {}, tilt {}, fov {}",
                match material {
                    Material::Mirror => "a mirror".to_string(),
                    Material::Glass => format!("glass, eta {eta}"),
                },
                deg(q.tilt_deg),
                deg(q.fov_deg)
            ),
            SceneRequest::Bumps(q, _, convention) => format!(
                "bumps: {} map, tilt {}, fov {}",
                match convention {
                    Convention::Gl => "OpenGL",
                    Convention::Dx => "DirectX",
                },
                deg(q.tilt_deg),
                deg(q.fov_deg)
            ),
        }
    }
}

fn pitch(deg: f32) -> f32 {
    deg.clamp(-90.0, 90.0)
}

/// Degrees wrapped into `(-180, 180]`.
fn yaw(deg: f32) -> f32 {
    let wrapped = (deg + 180.0).rem_euclid(360.0) - 180.0;
    if wrapped == -180.0 { 180.0 } else { wrapped }
}
