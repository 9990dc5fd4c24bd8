//! # The viewer: the lecture's scenes under your hands
//!
//! *Floor: top. Draws every scene through the crates' [`pipeline::live::Live`]; reads its flags with `command`.*
//!
//! ```text
//! cargo run --release -p viewer                      # the tilted quad, correct
//! cargo run --release -p viewer -- --scene floor --panel split
//! cargo run --release -p viewer -- --texture photo.jpg  # your picture on the quad
//! ```
//!
//! Drop a picture (PNG or JPEG) on the window to put it on the quad, or a
//! cube map (a horizontal cross, a Radiance `.hdr` cross, a folder of six
//! faces) to make it the environment ([`dropped`]); a file it cannot read
//! shows its one-line reason in the overlay and changes nothing.
//!
#![doc = include_str!("../doc/figure.md")]
//!
//! Every figure of the lecture is a still; this is the same pictures
//! moving. Drag the tilted checkerboard and watch the affine panel (`a`)
//! bend at the diagonal while the correct one (`c`) foreshortens; the
//! space bar flips between them at the same tilt, `b` shows both halves
//! at once, `d` the heat map of how far apart the two look their texture
//! up. At tilt 0 every vertex has the same `w` and the heat map goes
//! black: the two interpolations differ only where `w` varies across the
//! triangle (slides 18-23).
//!
//! ## What is drawn
//!
//! Each frame is drawn on the CPU by the same prepared scene the scene's
//! comparison binary draws its panel with ([`pipeline::live::Live`], from
//! `pipeline`, `cubemap`, `reflection`, `normals`; [`frame::prepared`]),
//! through the workspace's pipeline: vertex shader, clipping
//! in clip space, the divide, the rasterizer, `smooth` or
//! `noperspective` varyings, the fragment shader, the depth test. winit
//! opens the window and softbuffer hands it the finished frame buffer; no
//! GPU is involved, so what you see is exactly the code you read.
//!
//! The split view is drawn as OpenGL would draw it: one frame buffer,
//! two passes, the scissor rectangle (`glScissor`,
//! [`pipeline::Framebuffer::scissor`]) on the left half for the affine
//! pass and on the right half for the correct one ([`frame::drawn`]).
//!
//! The frame is a pure function of a [`State`] (and the textures,
//! [`Assets`]): [`frame::render`]. Input only changes the state
//! ([`input::apply`]). Both are tested without a window: a state
//! with a nearest filter and one panel gives the same pixels as the
//! command line [`State::binary_args`] prints for it.
//!
//! ## Keys
//!
//! | key | what it does |
//! | --- | --- |
//! | drag | tilt the quad (`quad`, `mirror`, `bumps`); look around (`floor`: pitch, `skybox`: yaw and pitch) |
//! | wheel, `+` `-` | field of view |
//! | arrows | tilt or look, one degree a press |
//! | `1`-`5` | scene: `quad`, `floor`, `skybox`, `mirror`, `bumps` (each keeps its own view: its camera, shading and files as you left them) |
//! | space | flip between affine and correct |
//! | `a` `c` `b` `d` | affine, correct, both halves split, difference heat map |
//! | `t` | shading: checker, uv (`bumps`: lit, normal, checker, uv) |
//! | `f` | filter: nearest, bilinear, mipmapped (trilinear) |
//! | `m` | `mirror`: mirror or glass |
//! | `g` | `bumps`: the normal map's green, OpenGL or DirectX |
//! | click, `i` | inspect the pixel under the pointer (`i` over the pinned pixel lets it go) |
//! | Ctrl+C | copy the inspected pixel's values |
//! | `r` | reset the scene's camera |
//! | `s` | save the picture under `out/viewer/`, print the command lines that draw it again |
//! | `h`, F1 | the keys, over the picture |
//! | `q`, esc | quit |
//!
//! `s` prints two lines: the viewer's own command line that opens the
//! same view, and, where one exists (one panel, nearest filter), the
//! comparison binary's command whose raw panel is the saved PNG, byte for
//! byte.
//!
//! ## One pixel, inspected
//!
//! A click pins a pixel (it stays the same pixel while you drag, and its
//! numbers follow): a square ring marks it, and a panel on the other half
//! of the window shows what the scene's comparison binary prints for
//! `--inspect X,Y` there, for the panel on screen (both for the heat map):
//! the triangle and its piece after clipping, the vertices in clip, NDC and
//! window coordinates, the window weights, `1/w` and `v/w` and their
//! quotient, `(u, v)` and the texel; the direction, face and `(s, t)` of a
//! cube-map lookup; `w`, `n` and `B(w)` or the refracted direction for the
//! mirror; `c`, `n = 2c - 1` and the tangent frame for the bumps; with the
//! mipmapped filter, the `(u, v)` steps across the pixel's 2 x 2 quad and
//! the mip level they give; and the colour on screen. The values come from the
//! code that draws the frame ([`frame::inspect`]). Ctrl+C copies them
//! with both panels (`c` alone shows the correct panel).
//!
//! ## On your own functions
//!
//! `cargo run --release -p viewer --features rational/exercise` draws
//! every frame with your `crates/rational/src/exercise.rs` instead of the
//! reference solution (likewise `barycentric/exercise`,
//! `clipping/exercise`, `normals/exercise`, `cubemap/exercise`,
//! `reflection/exercise`): tilt the quad and see whether your
//! interpolation bends. An exercise not written yet (its `todo!` still in
//! place) stops the viewer with one line naming it.
//!
//! ## What the filters show
//!
//! Nearest is `SCENES.md`'s checkerboard, `floor(u checks) + floor(v checks)`.
//! Bilinear reads a texture of the checkerboard (8 texels a square) and
//! blends four texels: edges soften up close, and far away it aliases as
//! badly as nearest. Mipmapped reads the level whose texels are about a
//! pixel big, chosen from the uv differences across each 2 x 2 quad of
//! pixels, as a GPU takes them, helper pixels included
//! ([`pipeline::FragmentInput::dfdx`]): the far floor fades
//! to grey instead of shimmering. The cube-map scenes
//! offer nearest and seamless bilinear.
//!
//! ## Speed
//!
//! The overlay shows each frame's time (drawing it, and handing it to the
//! window system) and says when 60 frames per second are not kept. Every
//! core draws the frame, a band of rows at a time, pipeline and shading
//! ([`pipeline::live::banded`]: the same bytes as one core);
//! `cargo bench -p viewer` measures every scene, panel and filter at
//! 1024 x 768 on one core and on two (`BENCHMARKS.md`): on two cores all
//! 26 views kept 60 fps on the project's machine, the slowest the skybox
//! bilinear, the floor mipmapped and the skybox's heat map (drawn in both
//! modes from one rasterization, [`pipeline::both::draw_both`]), 12 to
//! 14 ms; the machine is shared, and on a busy hour they come closer to
//! the 16.7 ms a frame that 60 fps allows.
//! Without a display the viewer says so in one line and exits with
//! status 2.

pub mod cli;
pub mod dropped;
pub mod frame;
pub mod gl;
pub mod input;
pub mod overlay;
pub mod save;
pub mod state;

pub use frame::Assets;
pub use input::{Action, Input, Key, Pointer, apply};
pub use state::{Filter, Panel, State};
