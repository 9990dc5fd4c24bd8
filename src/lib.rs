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
//!
//! Run the lecture with `cargo run --release -p ch15`; run the exercises
//! with `cargo test -p <crate> --features exercise`.

pub use affine;
pub use canvas;
pub use scenes;
