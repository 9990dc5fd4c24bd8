//! `cargo run -p barycentric`: the quad through the rasterizer, with the
//! window barycentric weights (wrong) beside the 3D barycentric
//! coordinates of the point seen through each pixel (correct).

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "barycentric",
    about: "The tilted checkerboard through the rasterizer: window weights (wrong) or 3D barycentric coordinates (correct)",
    scenes: &[SceneName::Quad],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = barycentric::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
