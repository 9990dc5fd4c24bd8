//! # scenes: the canonical scenes and the lecture's vocabulary
//!
//! Support for every comparison. Each scene of `SCENES.md` is built
//! here, once, with OpenGL's conventions, so that a picture drawn by one
//! crate can be compared pixel for pixel with the same picture drawn by any
//! other crate (or by OpenGL given the same numbers):
//!
//! - the eye at the origin looking down `-z`, `+y` up (eye coordinates);
//! - `P` is `gluPerspective(fov_y, width / height, 0.1, 100)` ([`perspective`]);
//! - clip to NDC by `x_n = x_c / w_c` (and `y`, `z`); NDC to window by the
//!   [`Viewport`]: `x_w = (x_n + 1) width / 2`, `y_w = (y_n + 1) height / 2`,
//!   `z_w = (z_n + 1) / 2`, window `y` growing upward;
//! - pixel `(i, j)` is sampled at its centre `(i + 0.5, j + 0.5)`.
//!
//! The scenes: [`Quad`], the tilted checkerboard of slides 7-9 (also the
//! geometry of `mirror` and `bumps`), [`Floor`], the ground plane that runs
//! behind the eye (it needs clipping), and the camera of [`Skybox`].
//! Each parameter struct builds a [`Scene`]: object-space positions with
//! their texture coordinates, the triangles, the model-view matrix, `P`
//! and the viewport.
//!
//! ## Slides 4-6: a texture glued to triangles
//!
//! A [`Scene`] is the lecture's starting point in data: every vertex
//! carries, beside its position `(x_o, y_o, z_o)`, the texture coordinates
//! `(u, v)` of the image point glued to it ([`Scene::tex_coords`]). The
//! vertex shader passes `(u, v)` on as a varying; at each pixel the
//! fragment shader reads the texel at `(floor(u W), floor(v H))` of a
//! `W x H` image ([`canvas::sample_nearest`]; [`canvas::checker`] is the
//! procedural board's rule). What it does with the texel is its
//! choice: send it to the frame buffer as it is (slide 5), or use it as
//! the surface's diffuse colour and light it (slide 6). Figure 01 of
//! `cargo run --release -p ch15` shows both; everything after slide 6 is
//! about which `(u, v)` a pixel should get.
//!
//! [`vocabulary`] holds the lecture's words, each written once
//! ([`Interpolation`], [`SceneName`], [`Shade`], [`Material`],
//! [`Convention`]) and a [`View`], which is all of them with the files a
//! scene reads; its methods are the moves a student makes live (turn,
//! zoom, reset, the next shading: `camera.rs`). [`comparison`] is the one
//! seam between a concept crate and the programs: the [`Comparison`]
//! interface each crate's demonstration offers, and the one error,
//! [`DrawError`].
//!
//! Floor: ground (support). It depends on `canvas` only; every concept
//! crate depends on it. The command line, the binaries' `main` and their
//! test harness are the `command` crate's, on the top floor.

mod camera;
pub mod comparison;
pub mod inspection;
mod scene;
pub mod vocabulary;

pub use camera::{FOV_RANGE, MAX_TILT};
pub use comparison::{Comparison, DrawError, Memory, Offer};
pub use scene::{
    FAR, Floor, NEAR, NeedsClipping, Projected, Quad, Scene, Skybox, Viewport, perspective,
};
pub use vocabulary::{
    Convention, Filter, GLASS_ETA, Interpolation, Material, SceneName, SceneRequest, Shade, View,
};
