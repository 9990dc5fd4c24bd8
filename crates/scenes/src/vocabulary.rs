//! The lecture's words for what a picture shows, each written once: how a
//! varying is interpolated, which scene, how a panel is coloured, what the
//! mirror is made of, how a normal map stores `y`; and a [`View`], all of
//! them together with the files a scene reads.
//!
//! With the `clap` feature each enum is also a command-line value
//! (`clap::ValueEnum`), so the flag's values are these names and no other.

use crate::{Floor, Quad, Skybox};
use std::path::PathBuf;

/// How a varying is interpolated across a triangle: GLSL's qualifiers,
/// and the two panels of every comparison (slides 24-30).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// `noperspective`: linear in window coordinates, the affine panel
    /// (the wrong picture for texture coordinates).
    NoPerspective,
    /// `smooth` (GLSL's default): rational-linear, `v = (v/w) / (1/w)`,
    /// equal to the interpolant that is affine in object coordinates: the
    /// correct panel.
    Smooth,
}

impl Interpolation {
    /// Both, in the order a figure shows them: wrong, then right.
    pub const BOTH: [Interpolation; 2] = [Interpolation::NoPerspective, Interpolation::Smooth];
}

/// The canonical scenes of `SCENES.md`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum SceneName {
    /// The tilted checkerboard (slides 7-9).
    Quad,
    /// The ground plane that runs behind the eye (clipping).
    Floor,
    /// Looking around inside a cube map (slides 37-39).
    Skybox,
    /// The quad as a mirror or glass in a cube map (slides 34, 40-43).
    Mirror,
    /// The quad with a normal map (slides 32-33).
    Bumps,
}

impl SceneName {
    /// The five, in `SCENES.md`'s order (the viewer's keys `1` to `5`).
    pub const ALL: [SceneName; 5] = [
        SceneName::Quad,
        SceneName::Floor,
        SceneName::Skybox,
        SceneName::Mirror,
        SceneName::Bumps,
    ];

    /// Its name in `SCENES.md` (and on the command line).
    pub fn name(self) -> &'static str {
        match self {
            SceneName::Quad => "quad",
            SceneName::Floor => "floor",
            SceneName::Skybox => "skybox",
            SceneName::Mirror => "mirror",
            SceneName::Bumps => "bumps",
        }
    }

    /// Its place in [`SceneName::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The varying whose interpolation its two panels compare: the
    /// texture coordinates, the sky's direction, the mirror's position.
    pub fn varying(self) -> &'static str {
        match self {
            SceneName::Skybox => "direction",
            SceneName::Mirror => "position",
            _ => "uv",
        }
    }
}

/// How a raw panel is coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Shade {
    /// The checkerboard's light and dark squares (or the `--texture`).
    Checker,
    /// The 16-bit image `R = round(u 65535)`, `G = round(v 65535)`.
    Uv,
    /// `bumps`: the eye-space normal as `round((n / 2 + 0.5) 255)`.
    Normal,
    /// `bumps`: the binary's own lighting.
    Lit,
}

impl Shade {
    /// Its name in `SCENES.md` (and on the command line).
    pub fn name(self) -> &'static str {
        match self {
            Shade::Checker => "checker",
            Shade::Uv => "uv",
            Shade::Normal => "normal",
            Shade::Lit => "lit",
        }
    }

    /// The shading a scene is drawn with when none is asked for.
    pub fn default_for(scene: SceneName) -> Shade {
        match scene {
            SceneName::Bumps => Shade::Lit,
            _ => Shade::Checker,
        }
    }
}

/// How the fragment shader reads its texture (`SCENES.md`: nearest,
/// unless a program offers the others; the viewer does).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The texel the point falls in (`SCENES.md`; what every binary draws).
    Nearest,
    /// The four texel centres around the point, blended by distance.
    Bilinear,
    /// Trilinear from a mipmap, the level chosen from the uv differences
    /// between neighbouring pixels (the checkerboard only).
    Mipmapped,
}

impl Filter {
    /// Its name (on the viewer's command line and in its overlay).
    pub fn name(self) -> &'static str {
        match self {
            Filter::Nearest => "nearest",
            Filter::Bilinear => "bilinear",
            Filter::Mipmapped => "mipmapped",
        }
    }
}

/// `mirror`: what the quad is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Material {
    /// Reflects: the direction `B(w) = 2 (w . n) n - w`.
    Mirror,
    /// Refracts: GLSL's `refract(-w, n, eta)`.
    Glass,
}

impl Material {
    /// Its name in `SCENES.md` (and on the command line).
    pub fn name(self) -> &'static str {
        match self {
            Material::Mirror => "mirror",
            Material::Glass => "glass",
        }
    }
}

/// `eta` of glass when none is given: air to glass, `1 / 1.5` (`SCENES.md`).
pub const GLASS_ETA: f32 = 0.6667;

/// `bumps`: how the normal map stores `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Convention {
    /// OpenGL and glTF: green stores `+y` (up).
    Gl,
    /// DirectX: green stores `-y`.
    Dx,
}

impl Convention {
    /// Its name in `SCENES.md` (and on the command line).
    pub fn name(self) -> &'static str {
        match self {
            Convention::Gl => "gl",
            Convention::Dx => "dx",
        }
    }
}

/// One of the scenes with every parameter that applies to it, and the
/// files it reads (`None`: the procedural texture of `SCENES.md`).
#[derive(Clone, Debug, PartialEq)]
pub enum SceneRequest {
    /// `quad`.
    Quad(Quad),
    /// `floor`.
    Floor(Floor),
    /// `skybox`, with a folder of six faces (or a cross) for its cube map.
    Skybox(Skybox, Option<PathBuf>),
    /// `mirror`: the quad's geometry, its material, `eta`, and the cube map.
    Mirror(Quad, Material, f32, Option<PathBuf>),
    /// `bumps`: the quad's geometry, a normal map file, its convention.
    Bumps(Quad, Option<PathBuf>, Convention),
}

impl SceneRequest {
    /// `scene` with `SCENES.md`'s defaults and its procedural textures.
    pub fn default_for(scene: SceneName) -> SceneRequest {
        let quad = crate::Quad::default();
        match scene {
            SceneName::Quad => SceneRequest::Quad(quad),
            SceneName::Floor => SceneRequest::Floor(crate::Floor::default()),
            SceneName::Skybox => SceneRequest::Skybox(crate::Skybox::default(), None),
            SceneName::Mirror => SceneRequest::Mirror(quad, Material::Mirror, GLASS_ETA, None),
            SceneName::Bumps => SceneRequest::Bumps(quad, None, Convention::Gl),
        }
    }

    /// The panel's size in pixels, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        match self {
            SceneRequest::Quad(q) | SceneRequest::Mirror(q, ..) | SceneRequest::Bumps(q, ..) => {
                (q.width, q.height)
            }
            SceneRequest::Floor(f) => (f.width, f.height),
            SceneRequest::Skybox(s, _) => (s.width, s.height),
        }
    }

    /// Which scene it is.
    pub fn name(&self) -> SceneName {
        match self {
            SceneRequest::Quad(_) => SceneName::Quad,
            SceneRequest::Floor(_) => SceneName::Floor,
            SceneRequest::Skybox(..) => SceneName::Skybox,
            SceneRequest::Mirror(..) => SceneName::Mirror,
            SceneRequest::Bumps(..) => SceneName::Bumps,
        }
    }
}

/// What one picture shows: the scene, how its panels are coloured, the
/// 2D texture in place of the checkerboard and the exposure of an HDR
/// environment. Everything a comparison needs, and nothing about where
/// the picture goes.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// The scene and its parameters.
    pub scene: SceneRequest,
    /// How the panels are coloured.
    pub shade: Shade,
    /// `quad`, `floor`: the 2D texture the checker shading samples in place
    /// of the checkerboard.
    pub texture: Option<PathBuf>,
    /// `skybox`, `mirror`: the exposure in stops of an HDR cube map
    /// (its light times `2^exposure` before the tone map).
    pub exposure: f32,
}

impl View {
    /// `scene` as `SCENES.md`'s defaults draw it: its own shading, the
    /// procedural textures, no exposure.
    pub fn of(scene: SceneRequest) -> View {
        View {
            shade: Shade::default_for(scene.name()),
            scene,
            texture: None,
            exposure: 0.0,
        }
    }

    /// The same view, coloured by `shade`.
    pub fn shaded(self, shade: Shade) -> View {
        View { shade, ..self }
    }
}
