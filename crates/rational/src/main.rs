//! `cargo run -p rational`: the quad as OpenGL draws it, texture
//! coordinates `noperspective` (wrong) beside `smooth` (correct).

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "rational",
    about: "The tilted checkerboard: noperspective (wrong) or smooth, v = (v/w)/(1/w) (correct)",
    scenes: &[SceneName::Quad],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = rational::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
