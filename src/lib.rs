//! # Texture mapping: the lecture as a workspace
//!
//! *Floor: top. The umbrella: re-exports every crate, and owns the workspace-wide tests in `tests/`.*
//!
//! Chapter 15 of Gortler, *Foundations of 3D Computer Graphics*: texture
//! coordinates glued to a triangle's vertices must be interpolated as
//! functions that are affine in object coordinates, which OpenGL does by
//! interpolating `v/w` and `1/w` in window coordinates and dividing.
//!
//! This umbrella crate re-exports every crate of the workspace. Read it
//! as the table of contents: slides, the crate that teaches them, and the
//! figures of `cargo run --release -p ch15` (under `out/ch15/`, shown in
//! order by `out/ch15/index.html`).
//!
//! | slides | crate | what it teaches | figures |
//! | --- | --- | --- | --- |
//! | 4-9 | [`scenes`], [`canvas`] | the scenes, texture coordinates, the wrong and the right picture | 01-04 |
//! | 10-17 | [`affine`] | affine functions `v = a x + b y + c`, interpolants, incremental evaluation, 3D, any varying | 05, 07-08 |
//! | 12-17 | [`barycentric`] | barycentric coordinates, edge functions, the watertight rasterizer | 06 |
//! | 18-30 | [`rational`] | `v/w` and `1/w` are affine in window coordinates: `v = (v/w) / (1/w)` | 09-13 |
//! | 24 | [`clipping`] | clipping in clip space before the divide, varyings carried linearly | 14 |
//! | 24-30 | [`pipeline`] | the stages assembled: shaders, clipping, divide, viewport, rasterizer, interpolation, depth test, filtering | 15-18 |
//! | 32-33 | [`normals`] | normal maps: `n = 2 rgb - 1`, tangent frames, the two conventions | 19-20 |
//! | 34-36, 40-43 | [`reflection`] | the mirror bounce `B(w) = 2 (w · n) n - w`, refraction, light probes | 21, 24-27 |
//! | 37-39 | [`cubemap`] | cube maps looked up with a direction, `textureCube` | 22-23 |
//!
//! Run the lecture with `cargo run --release -p ch15`; run the exercises
//! with `cargo test -p <crate> --features exercise`; tilt the quad
//! yourself, in a window, with `cargo run --release -p viewer` (the
//! `viewer` package in `lectures/viewer`: every scene above, live, through
//! the same render functions; not re-exported here, so that this crate
//! builds without a window system).
//!
//! The lecture's first claim in a few lines: at tilt 0 every vertex of the
//! quad has the same `w`, and interpolating in window coordinates is then
//! right; tilt it, and it is not.
//!
//! ```
//! use texture_mapping::affine::demo::render;
//! use texture_mapping::scenes::{Interpolation::{NoPerspective, Smooth}, Quad};
//!
//! let small = Quad { width: 64, height: 64, ..Quad::default() };
//! let flat = Quad { tilt_deg: 0.0, ..small }.scene();
//! assert_eq!(render(&flat, NoPerspective)?, render(&flat, Smooth)?);
//!
//! let tilted = small.scene(); // 60 degrees
//! assert_ne!(render(&tilted, NoPerspective)?, render(&tilted, Smooth)?);
//! # Ok::<(), texture_mapping::scenes::NeedsClipping>(())
//! ```

pub use affine;
pub use barycentric;
pub use canvas;
pub use clipping;
pub use command;
pub use cubemap;
pub use normals;
pub use pipeline;
pub use rational;
pub use reflection;
pub use scenes;
