//! # Texture mapping: the lecture as a workspace
//!
//! Chapter 15 of Gortler, *Foundations of 3D Computer Graphics*: texture
//! coordinates glued to a triangle's vertices must be interpolated as
//! functions that are affine in object coordinates, which OpenGL does by
//! interpolating `v/w` and `1/w` in window coordinates and dividing.
//!
//! This umbrella crate re-exports every crate of the workspace, in the order
//! the lecture teaches them:
//!
//! | crate | slides | what it teaches |
//! | --- | --- | --- |
//! | [`canvas`] | | support: images in window coordinates, the checkerboard, figures, PNG |
//! | [`scenes`] | 7-9 | support: the canonical scenes and the shared command line |
//! | [`affine`] | 10-17 | affine functions `v = a x + b y + c`, interpolants, incremental evaluation |
//! | [`barycentric`] | 12-17 | barycentric coordinates, edge functions, the watertight rasterizer |
//! | [`rational`] | 18-30 | rational-linear interpolation, `v = (v/w) / (1/w)` |
//! | [`clipping`] | 24 | clipping in clip space before the divide, varyings carried linearly |
//! | [`pipeline`] | 24-30 | the stages assembled: shaders, clipping, divide, viewport, rasterizer, interpolation, depth test |
//! | [`normals`] | 32-33 | normal maps: `n = 2 rgb - 1`, tangent frames, the two conventions |
//! | [`cubemap`] | 37-39 | cube maps looked up with a direction, `textureCube` |
//! | [`reflection`] | 34-43 | the mirror bounce `B(w) = 2 (w · n) n - w`, refraction, light probes |
//!
//! Run the lecture with `cargo run --release -p ch15`; run the exercises
//! with `cargo test -p <crate> --features exercise`.
//!
//! The lecture's first claim in a few lines: at tilt 0 every vertex of the
//! quad has the same `w`, and interpolating in window coordinates is then
//! right; tilt it, and it is not.
//!
//! ```
//! use texture_mapping::affine::demo::{Mode, render};
//! use texture_mapping::scenes::Quad;
//!
//! let flat = Quad { width: 64, height: 64, tilt_deg: 0.0, ..Quad::default() }.scene();
//! assert_eq!(render(&flat, Mode::Affine)?, render(&flat, Mode::Correct)?);
//!
//! let tilted = Quad { width: 64, height: 64, ..Quad::default() }.scene();
//! assert_ne!(render(&tilted, Mode::Affine)?, render(&tilted, Mode::Correct)?);
//! # Ok::<(), texture_mapping::scenes::NeedsClipping>(())
//! ```

pub use affine;
pub use barycentric;
pub use canvas;
pub use clipping;
pub use cubemap;
pub use normals;
pub use pipeline;
pub use rational;
pub use reflection;
pub use scenes;
