//! # opengl: the lecture's shaders run by a real OpenGL
//!
//! *Floor: top, beside the lecture's programs. Draws the canonical scenes of `SCENES.md` from the GLSL files in `shaders/`; holds the CPU pipeline to the driver's pictures.*
//!
//! Everything else in the workspace draws on the CPU, and says "as OpenGL
//! draws it". This crate lets OpenGL say it: the same scenes, the same
//! flags, drawn by the driver from the slides' GLSL (version 330 core),
//! headless, with no GPU and no display: EGL's surfaceless platform on
//! Mesa's software rasterizer, llvmpipe, a 3.3 core context made current
//! without a surface, drawing into a framebuffer object that is read back
//! ([`context`]).
//!
//! ```text
//! cargo run -p opengl -- --scene floor --panel both --out floor.png
//! cargo run -p opengl -- --scene quad --panel correct --against-cpu
//! ```
//!
//! ## The shaders, beside their Rust twins
//!
//! | file | slides | what it computes | Rust twin |
//! | --- | --- | --- | --- |
//! | `uv.vert` | 24-25 | `gl_Position = P M p`, `(u, v)` as a `smooth` or `noperspective` varying | [`pipeline::demo`] |
//! | `checker.frag` | 4-9 | `k = floor(u n) + floor(v n)`, light where even | [`canvas::checker`] |
//! | `texture.frag` | 4-6 | the texel at `(u, v)`, nearest | [`canvas::sample_nearest`] |
//! | `uv.frag` | | `(u, v)` into a 16-bit frame buffer | [`canvas::uv_rgb16`] |
//! | `normal_map.frag` | 32-33 | `n = 2 c - 1`, the tangent frame, `n / 2 + 0.5` or lit | [`normals::decode`], [`normals::demo::lit_colour`] |
//! | `position.vert` | 37-43 | the position as the varying | [`cubemap::demo`], [`reflection::demo`] |
//! | `skybox.frag` | 37-39 | `texture(samplerCube, p)` | [`cubemap::CubeMap::sample_nearest`] |
//! | `mirror.frag` | 40-42 | slide 41's shader corrected: `B(w) = 2 (w . n) n - w` | [`reflection::bounce`] |
//! | `glass.frag` | 43 | `refract(-w, n, eta)`, `B(w)` where it is impossible | [`reflection::refract`] |
//! | `slide41.frag` | 41 | slide 41's shader as printed: three bugs, kept to be read | |
//!
//! The interpolation qualifier is the program's: it writes `#define
//! INTERPOLATION smooth` (or `noperspective`) after each file's
//! `#version` line ([`shaders::with_interpolation`]), so the affine and the
//! correct panel are the same two files.
//!
//! ## The CPU pipeline held to the driver
//!
//! `tests/driver.rs` draws every canonical panel by GL and by the CPU
//! comparison of its scene ([`cpu`]), and each filter the viewer offers
//! ([`draw::filtered_panel`] beside [`draw::cpu_filtered_panel`]), and
//! holds them to five rules. Where
//! two pictures differ, the difference must be one of these:
//!
//! 1. **Coverage** may differ only where a pixel centre lies within
//!    `1e-3` pixel of a triangle's edge: the driver puts the vertices in
//!    the window in f32, the CPU in f64, and a centre that close may fall
//!    on either side.
//! 2. **A texel** may differ only where the texel coordinate `u W` (or
//!    `v H`) lies within `1e-3` of an integer: `SCENES.md` leaves such
//!    ties to f32 rounding, and the two pipelines round differently.
//! 3. **The 16-bit uv image** may differ by one code in a channel: GL
//!    turns a float into a normalized integer by "rounding to nearest
//!    preferred", not required (GL 4.5 core, "Conversion from
//!    Floating-Point to Normalized Fixed-Point", section 2.3.5.2).
//! 4. **The cube-map and normal-map scenes** (skybox, mirror, glass,
//!    bumps lit and normal, both conventions) must be equal: on llvmpipe
//!    they are, pixel for pixel, so any difference is a finding.
//! 5. **Filtered colours** (the viewer's `F`: bilinear, and trilinear
//!    from the mipmap) may differ by one code a channel for bilinear and
//!    six for trilinear (measured: at most 4 on the 512 x 512 floor, 5 on
//!    the viewer's 640 x 480 one), on at most a twentieth and a tenth of
//!    the pixels: the driver stores the levels as 8-bit texels (the CPU blends
//!    its float levels, which [`canvas::Mipmap::level_rgb8`] rounds for the
//!    upload), blends with its own fixed-point weights, and takes its level
//!    of detail from its own derivatives of each 2 x 2 quad. A cube map
//!    read bilinear (seamless across the faces, as the CPU's is) may differ
//!    by more only within two texels of an edge between faces, where both
//!    read the next face's texels, each by its own rule.
//!
//! Measured on `llvmpipe (LLVM 15.0.6, 256 bits)`, Mesa 22.3.6, 512 x 512
//! panels (`cargo run -p opengl -- --against-cpu` prints the same counts):
//!
//! | panel | pixels that differ | why |
//! | --- | --- | --- |
//! | quad, checker, both panels | 0 | |
//! | quad, a 37 x 23 texture, both panels | 0 | |
//! | quad at distance 1.2 (clipped at the sides), smooth | 0 | |
//! | floor, smooth (clipped at the near plane) | 2 | texel ties (rule 2) |
//! | quad, uv, both panels | 640 and 481 | one code (rule 3) |
//! | floor, uv, smooth | 2,759 | one code (rule 3) |
//! | skybox, smooth; mirror and glass, both; bumps, both | 0 | |
//! | quad, 64-texel mipmap, bilinear or trilinear (magnified: level 0) | 2,122 | one code (rule 5) |
//! | floor, 1024-texel mipmap, bilinear | 9,367 | one code (rule 5) |
//! | floor, trilinear | 21,528 | four codes at most (rule 5) |
//! | the viewer's floor, 640 x 480, trilinear (`o`, then `x`) | 24,620 of 307,200 | five codes at most (rule 5) |
//! | skybox, bilinear | 17 | up to 8 codes, all at the faces' seams (rule 5) |
//!
//! ## Where llvmpipe departs from the specification
//!
//! A `noperspective` varying at a vertex that clipping makes: GL 4.5
//! core, section 13.5.1 ("Clipping Shader Outputs"), adjusts the clip
//! parameter so that the varying stays linear in window coordinates, so
//! clipping a triangle in front of the eye never changes its
//! noperspective picture (the `clipping` crate's notes derive it). The
//! quad at distance 1.2 overhangs the window's sides: the CPU pipeline,
//! which clips, draws its noperspective panel bit for bit as the `affine`
//! crate, which never clips; llvmpipe bends it at the vertices it makes,
//! 29,164 of its 262,144 pixels another check. The CPU pipeline follows
//! the specification; a test keeps the departure in view. (The floor's
//! and the skybox's noperspective panels reach behind the eye, where
//! there is no window-linear picture to keep: `SCENES.md` makes only
//! their smooth panels canonical, and llvmpipe's differ from the CPU's in
//! 104,407 and 134,997 pixels.)
//!
//! ## Without OpenGL
//!
//! libEGL is opened at run time, so the crate builds anywhere. Where no
//! OpenGL can be had (no libEGL, no surfaceless platform, no 3.3 core
//! context) every drawing returns one line saying what is missing and
//! what to install ([`context::INSTALL`]); the binary prints it and exits
//! with status 2, and the tests skip with that line (under CI, `CI=true`,
//! they fail).

pub mod against;
pub mod context;
pub mod draw;
pub mod live;
mod prepare;
mod registry;
mod resident;
pub mod shaders;
mod textures;

pub use registry::{EXERCISES, STUDENT_FILES};

use canvas::{Picture, Raster};
use scenes::{Comparison, DrawError, Interpolation, Memory, Offer, SceneName, View};

/// The scenes' CPU comparison: the one whose picture the driver's is held to.
pub fn cpu(scene: SceneName) -> &'static dyn Comparison {
    match scene {
        SceneName::Quad | SceneName::Floor => &pipeline::demo::COMPARISON,
        SceneName::Skybox => &cubemap::demo::COMPARISON,
        SceneName::Mirror => &reflection::demo::COMPARISON,
        SceneName::Bumps => &normals::demo::COMPARISON,
    }
}

/// Every scene, drawn by OpenGL.
pub struct GlComparison;

/// What `cargo run -p opengl` draws.
pub const COMPARISON: GlComparison = GlComparison;

impl Comparison for GlComparison {
    fn offer(&self) -> Offer {
        Offer {
            binary: "opengl",
            about: "The canonical scenes drawn by OpenGL from the lecture's GLSL (headless, EGL surfaceless)",
            scenes: &[
                SceneName::Quad,
                SceneName::Floor,
                SceneName::Skybox,
                SceneName::Mirror,
                SceneName::Bumps,
            ],
            // The largest of the CPU comparisons' measured figures (the
            // bumps'), which `--against-cpu` also draws, plus GL's RGBA16
            // colour, 24-bit depth and the read-back copy: 16 bytes a pixel,
            // counted, not measured.
            memory: Memory {
                panel: 54 + 16,
                figure: 64 + 16,
            },
            inspects: false,
        }
    }

    fn panel(&self, view: &View, interpolation: Interpolation) -> Result<Picture, DrawError> {
        draw::panel(draw::prepare(view)?, interpolation)
    }

    fn figure(&self, view: &View) -> Result<Picture, DrawError> {
        let prepared = draw::prepare(view)?;
        let renderer = draw::renderer().map_err(|e| DrawError::Refused(e.to_string()))?;
        let panels: Vec<Raster<[u8; 3]>> = Interpolation::BOTH
            .iter()
            .map(|&mode| draw::panel(prepared.clone(), mode).map(|p| eight_bit(&p)))
            .collect::<Result<_, _>>()?;
        let title = format!(
            "{}, drawn by OpenGL ({renderer})",
            scenes::comparison::quad_title(view, view.scene.name().name())
        );
        Ok(Picture::Rgb8(canvas::figure(
            &title,
            &[
                ("noperspective (wrong)", &panels[0]),
                ("smooth (correct)", &panels[1]),
            ],
        )))
    }
}

/// A panel as 8-bit colours (a 16-bit one by its high bytes):
/// [`Picture::eight_bit`].
pub fn eight_bit(picture: &Picture) -> Raster<[u8; 3]> {
    picture.eight_bit()
}
