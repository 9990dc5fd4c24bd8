//! `cargo run -p pipeline -- --scene quad|floor`: the scene through the
//! assembled pipeline, with a figure that walks its stages.

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "pipeline",
    about: "The quad or the floor through OpenGL's pipeline: vertex shader, clipping, divide, viewport, rasterizer, interpolation, fragment shader, depth test",
    scenes: &[SceneName::Quad, SceneName::Floor],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = pipeline::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
