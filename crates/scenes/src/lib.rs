//! # scenes: the canonical scenes and the shared command line
//!
//! Support for every comparison binary. Each scene of `SCENES.md` is built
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
//! [`cli`] is the one command-line parser of `SCENES.md`'s table; every
//! comparison binary calls it with an [`cli::Offer`] saying which scenes and
//! shadings it draws.

pub mod check;
pub mod cli;
pub mod comparison;
mod scene;

pub use scene::{
    FAR, Floor, NEAR, NeedsClipping, Projected, Quad, Scene, Skybox, Viewport, perspective,
};
