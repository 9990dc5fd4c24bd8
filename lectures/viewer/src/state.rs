//! What the viewer shows: every number that decides the picture, and the
//! command lines that draw the same picture again.

use scenes::{Convention, Material, SceneName, Shade};
use scenes::{Floor, Quad, Skybox};
use std::path::PathBuf;

/// Which picture fills the window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Panel {
    /// Varyings linear in window coordinates (GLSL `noperspective`): wrong.
    Affine,
    /// Varyings rational-linear, `v = (v/w) / (1/w)` (GLSL `smooth`): correct.
    Correct,
    /// The left half of the affine picture beside the right half of the correct one.
    Split,
    /// How far apart the two panels' texture lookups land, as a heat map.
    Difference,
}

impl Panel {
    /// The four panels.
    pub const ALL: [Panel; 4] = [
        Panel::Affine,
        Panel::Correct,
        Panel::Split,
        Panel::Difference,
    ];
}

pub use scenes::Filter;

/// Every number the picture depends on. The frame is a pure function of
/// a `State` and the textures ([`crate::Assets`]).
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Which scene of `SCENES.md`.
    pub scene: SceneName,
    /// `quad`'s geometry and camera, shared by `mirror` and `bumps`.
    pub quad: Quad,
    /// `floor`'s camera.
    pub floor: Floor,
    /// `skybox`'s camera.
    pub skybox: Skybox,
    /// `mirror`: what the quad is made of.
    pub material: Material,
    /// `mirror`: the ratio of refractive indices for glass.
    pub eta: f32,
    /// `bumps`: how the normal map stores `y`.
    pub convention: Convention,
    /// Which picture.
    pub panel: Panel,
    /// `quad` and `floor`: `Checker` or `Uv`.
    pub shade: Shade,
    /// `bumps`: `Lit`, `Normal`, `Checker` or `Uv`.
    pub bumps_shade: Shade,
    /// The filter asked for; [`State::filter`] is the one that applies.
    pub filter: Filter,
    /// A cube map's folder or cross (`skybox`, `mirror`), else the procedural one.
    pub cubemap: Option<PathBuf>,
    /// A normal map (`bumps`), else the procedural one.
    pub normal_map: Option<PathBuf>,
    /// A 2D texture (`quad`, `floor`) in place of the checkerboard.
    pub texture: Option<PathBuf>,
    /// The exposure, in stops, of an HDR environment (`skybox`, `mirror`).
    pub exposure: f32,
    /// Whether the help overlay is shown (not part of the picture).
    pub help: bool,
    /// The pixel the inspector is pinned to, column from the left and row
    /// from the bottom (`SCENES.md`); its panel is drawn over the picture,
    /// not part of it.
    pub pinned: Option<(u32, u32)>,
    /// Who draws the picture: the CPU pipeline, OpenGL, or both, shown
    /// where they differ (`o`, `x`).
    pub drawn_by: DrawnBy,
}

/// Who draws the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawnBy {
    /// The workspace's pipeline, on the CPU (the default).
    Cpu,
    /// OpenGL from the lecture's GLSL (the `opengl` crate), read back.
    OpenGl,
    /// Both, and the picture shows where they differ.
    Apart,
}

/// The window's size when the command line names none.
pub const DEFAULT_SIZE: (u32, u32) = (1024, 768);

impl Default for State {
    fn default() -> Self {
        let (width, height) = DEFAULT_SIZE;
        State {
            scene: SceneName::Quad,
            quad: Quad {
                width,
                height,
                ..Quad::default()
            },
            floor: Floor {
                width,
                height,
                ..Floor::default()
            },
            skybox: Skybox {
                width,
                height,
                ..Skybox::default()
            },
            material: Material::Mirror,
            eta: scenes::GLASS_ETA,
            convention: Convention::Gl,
            panel: Panel::Correct,
            shade: Shade::Checker,
            bumps_shade: Shade::Lit,
            filter: Filter::Nearest,
            cubemap: None,
            normal_map: None,
            texture: None,
            exposure: 0.0,
            help: false,
            pinned: None,
            drawn_by: DrawnBy::Cpu,
        }
    }
}

impl State {
    /// The size of the picture, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        (self.quad.width, self.quad.height)
    }

    /// Every scene drawn at `width x height` (a pinned pixel that falls
    /// outside is let go).
    pub fn resize(&mut self, width: u32, height: u32) {
        if self.pinned.is_some_and(|(i, j)| i >= width || j >= height) {
            self.pinned = None;
        }
        (self.quad.width, self.quad.height) = (width, height);
        (self.floor.width, self.floor.height) = (width, height);
        (self.skybox.width, self.skybox.height) = (width, height);
    }

    /// The shading that applies to the scene (`None`: `skybox` and
    /// `mirror` show the cube map's texels).
    pub fn shade(&self) -> Option<Shade> {
        match self.scene {
            SceneName::Quad | SceneName::Floor => Some(self.shade),
            SceneName::Bumps => Some(self.bumps_shade),
            SceneName::Skybox | SceneName::Mirror => None,
        }
    }

    /// The filters the scene's texture offers: the checkerboard all three,
    /// a cube map nearest and (seamless) bilinear, the uv image and the
    /// normal map only nearest.
    pub fn filters(&self) -> &'static [Filter] {
        use Filter::*;
        match (self.scene, self.shade()) {
            (SceneName::Quad | SceneName::Floor, Some(Shade::Checker)) => {
                &[Nearest, Bilinear, Mipmapped]
            }
            (SceneName::Skybox | SceneName::Mirror, _) => &[Nearest, Bilinear],
            _ => &[Nearest],
        }
    }

    /// The filter that applies: the one asked for if the scene offers it, else nearest.
    pub fn filter(&self) -> Filter {
        if self.filters().contains(&self.filter) {
            self.filter
        } else {
            Filter::Nearest
        }
    }

    /// The vertical field of view of the scene, in degrees.
    pub fn fov_deg(&self) -> f32 {
        match self.scene {
            SceneName::Floor => self.floor.fov_deg,
            SceneName::Skybox => self.skybox.fov_deg,
            _ => self.quad.fov_deg,
        }
    }

    /// The scene's field of view, set to `fov_deg`.
    pub fn set_fov_deg(&mut self, fov_deg: f32) {
        match self.scene {
            SceneName::Floor => self.floor.fov_deg = fov_deg,
            SceneName::Skybox => self.skybox.fov_deg = fov_deg,
            _ => self.quad.fov_deg = fov_deg,
        }
    }

    /// The flags of `SCENES.md` that set this scene exactly as it is
    /// (every one given, defaults too), without `--panel`.
    pub fn scene_flags(&self) -> Vec<String> {
        let mut flags = Vec::new();
        let mut flag = |name: &str, value: String| {
            flags.push(format!("--{name}"));
            flags.push(value);
        };
        let (width, height) = self.size();
        flag("width", width.to_string());
        flag("height", height.to_string());
        let quad = &self.quad;
        match self.scene {
            SceneName::Quad | SceneName::Mirror | SceneName::Bumps => {
                flag("tilt", quad.tilt_deg.to_string());
                flag("distance", quad.distance.to_string());
                flag("fov", quad.fov_deg.to_string());
            }
            SceneName::Floor => {
                flag("pitch", self.floor.pitch_deg.to_string());
                flag("extent", self.floor.extent.to_string());
                flag("fov", self.floor.fov_deg.to_string());
                flag("checks", self.floor.checks.to_string());
            }
            SceneName::Skybox => {
                flag("yaw", self.skybox.yaw_deg.to_string());
                flag("pitch", self.skybox.pitch_deg.to_string());
                flag("fov", self.skybox.fov_deg.to_string());
            }
        }
        match self.scene {
            SceneName::Quad | SceneName::Bumps => flag("checks", quad.checks.to_string()),
            SceneName::Mirror => {
                flag("material", name_of_material(self.material).into());
                flag("eta", self.eta.to_string());
            }
            _ => {}
        }
        if self.scene == SceneName::Bumps {
            flag("convention", name_of_convention(self.convention).into());
        }
        if let Some(shade) = self.shade() {
            flag("shade", name_of_shade(shade).into());
        }
        match (self.scene, &self.cubemap, &self.normal_map) {
            (SceneName::Skybox | SceneName::Mirror, Some(path), _) => {
                flag("cubemap", path.display().to_string())
            }
            (SceneName::Bumps, _, Some(path)) => flag("normal-map", path.display().to_string()),
            _ => {}
        }
        if matches!(self.scene, SceneName::Skybox | SceneName::Mirror) && self.exposure != 0.0 {
            flag("exposure", self.exposure.to_string());
        }
        if let (SceneName::Quad | SceneName::Floor, Some(path)) = (self.scene, &self.texture)
            && self.shade() == Some(Shade::Checker)
        {
            flag("texture", path.display().to_string());
        }
        flags
    }

    /// The viewer's own command line that opens this view again:
    /// `--scene`, the scene's flags, `--panel` and `--filter`.
    pub fn viewer_args(&self) -> Vec<String> {
        let mut args = vec!["--scene".to_string(), name_of_scene(self.scene).into()];
        args.extend(self.scene_flags());
        args.extend(["--panel".into(), name_of_panel(self.panel).into()]);
        args.extend(["--filter".into(), name_of_filter(self.filter()).into()]);
        args
    }

    /// The binary, and its arguments, that draws the picture on screen
    /// pixel for pixel: the scene's comparison binary ([`State::binary_args`]),
    /// or, drawn by OpenGL (`o`), the `opengl` binary with the same flags;
    /// `None` where none does (the split, the heat map, a filter, `x`'s map).
    pub fn drawn_by_args(&self) -> Option<(&'static str, Vec<String>)> {
        match self.drawn_by {
            DrawnBy::Cpu => self.binary_args(),
            DrawnBy::Apart => None,
            DrawnBy::OpenGl => {
                let (_, _) = self.binary_args()?; // one panel, nearest
                let mut args = vec!["--scene".to_string(), name_of_scene(self.scene).into()];
                args.extend(self.scene_flags());
                args.extend(["--panel".into(), name_of_panel(self.panel).into()]);
                Some(("opengl", args))
            }
        }
    }

    /// The comparison binary, and its arguments, whose raw panel is the
    /// same picture pixel for pixel; `None` where no binary draws it (the
    /// split view, the heat map, a filter other than nearest).
    pub fn binary_args(&self) -> Option<(&'static str, Vec<String>)> {
        let panel = match self.panel {
            Panel::Affine => "affine",
            Panel::Correct => "correct",
            Panel::Split | Panel::Difference => return None,
        };
        if self.filter() != Filter::Nearest {
            return None;
        }
        let binary = binary_of(self.scene);
        let mut args = Vec::new();
        if binary == "pipeline" {
            args.extend(["--scene".to_string(), name_of_scene(self.scene).into()]);
        }
        args.extend(self.scene_flags());
        args.extend(["--panel".into(), panel.into()]);
        Some((binary, args))
    }
}

/// The comparison binary that draws `scene` through the pipeline.
pub fn binary_of(scene: SceneName) -> &'static str {
    match scene {
        SceneName::Quad | SceneName::Floor => "pipeline",
        SceneName::Skybox => "cubemap",
        SceneName::Mirror => "reflection",
        SceneName::Bumps => "normals",
    }
}

/// `scene`'s name on the command line.
pub fn name_of_scene(scene: SceneName) -> &'static str {
    scene.name()
}

/// `panel`'s name on the command line.
pub fn name_of_panel(panel: Panel) -> &'static str {
    match panel {
        Panel::Affine => "affine",
        Panel::Correct => "correct",
        Panel::Split => "split",
        Panel::Difference => "difference",
    }
}

/// `filter`'s name on the command line.
pub fn name_of_filter(filter: Filter) -> &'static str {
    filter.name()
}

/// `shade`'s name on the command line.
pub fn name_of_shade(shade: Shade) -> &'static str {
    shade.name()
}

fn name_of_material(material: Material) -> &'static str {
    material.name()
}

fn name_of_convention(convention: Convention) -> &'static str {
    convention.name()
}

/// `args` as one line a shell reads back as the same words.
pub fn shell_line(program: &str, args: &[String]) -> String {
    let quote = |a: &String| {
        let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=+,:".contains(c);
        if !a.is_empty() && a.chars().all(plain) {
            a.clone()
        } else {
            format!("'{}'", a.replace('\'', r"'\''"))
        }
    };
    let mut line = program.to_string();
    for a in args {
        line.push(' ');
        line.push_str(&quote(a));
    }
    line
}
