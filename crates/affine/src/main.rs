//! `cargo run -p affine`: the quad, with texture coordinates affine in
//! window coordinates (wrong) beside affine in object coordinates (correct).

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "affine",
    about: "The tilted checkerboard: u, v affine in window coordinates (wrong) or in object coordinates (correct)",
    scenes: &[SceneName::Quad],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = affine::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
