//! What the viewer shows: every number that decides the picture, and the
//! command lines that draw the same picture again.

use scenes::{SceneName, SceneRequest, Shade, View};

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
    /// Which scene of `SCENES.md` is shown.
    pub scene: SceneName,
    /// One view per scene, in [`SceneName::ALL`]'s order, each as the
    /// student left it: its camera, shading and files.
    pub views: [View; 5],
    /// Which picture.
    pub panel: Panel,
    /// The filter asked for; [`State::filter`] is the one that applies.
    pub filter: Filter,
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
        let mut state = State {
            scene: SceneName::Quad,
            views: SceneName::ALL.map(|s| View::of(SceneRequest::default_for(s))),
            panel: Panel::Correct,
            filter: Filter::Nearest,
            help: false,
            pinned: None,
            drawn_by: DrawnBy::Cpu,
        };
        state.resize(width, height);
        state
    }
}

impl State {
    /// The view shown.
    pub fn view(&self) -> &View {
        &self.views[self.scene.index()]
    }

    /// The view shown, to move.
    pub fn view_mut(&mut self) -> &mut View {
        &mut self.views[self.scene.index()]
    }

    /// `view` shown, in place of its scene's view.
    pub fn show(&mut self, view: View) {
        self.scene = view.scene.name();
        *self.view_mut() = view;
    }

    /// The size of the picture, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        self.view().size()
    }

    /// Every scene drawn at `width x height` (a pinned pixel that falls
    /// outside is let go).
    pub fn resize(&mut self, width: u32, height: u32) {
        if self.pinned.is_some_and(|(i, j)| i >= width || j >= height) {
            self.pinned = None;
        }
        for view in &mut self.views {
            view.resize(width, height);
        }
    }

    /// The shading that applies to the scene (`None`: `skybox` and
    /// `mirror` show the cube map's texels).
    pub fn shade(&self) -> Option<Shade> {
        let view = self.view();
        (!view.shades().is_empty()).then_some(view.shade)
    }

    /// The filters the scene's texture offers ([`View::filters`]).
    pub fn filters(&self) -> &'static [Filter] {
        self.view().filters()
    }

    /// The filter that applies: the one asked for if the scene offers it, else nearest.
    pub fn filter(&self) -> Filter {
        if self.filters().contains(&self.filter) {
            self.filter
        } else {
            Filter::Nearest
        }
    }

    /// The viewer's own command line that opens this view again: the
    /// view's flags ([`command::args`]), `--panel` and `--filter`.
    pub fn viewer_args(&self) -> Vec<String> {
        let mut args = command::args(self.view());
        args.extend(["--panel".into(), name_of_panel(self.panel).into()]);
        args.extend(["--filter".into(), name_of_filter(self.filter()).into()]);
        args
    }

    /// The binary, and its arguments, that draws the picture on screen
    /// pixel for pixel: the scene's comparison binary ([`State::binary_args`]),
    /// or, drawn by OpenGL (`o`), the `opengl` binary with the same flags;
    /// `None` where none does (the split, the heat map, a filter, `x`'s map).
    pub fn drawn_by_args(&self) -> Option<(&'static str, Vec<String>)> {
        let (binary, args) = self.binary_args()?;
        match self.drawn_by {
            DrawnBy::Cpu => Some((binary, args)),
            DrawnBy::Apart => None,
            DrawnBy::OpenGl => Some(("opengl", args)),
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
        let mut args = command::args(self.view());
        args.extend(["--panel".into(), panel.into()]);
        Some((binary_of(self.scene), args))
    }
}

/// The comparison binary that draws `scene` through the pipeline.
pub fn binary_of(scene: SceneName) -> &'static str {
    opengl::cpu(scene).offer().binary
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
