//! `cargo run -p cubemap`: looking around inside a cube map.

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "cubemap",
    about: "The skybox: the eye inside a cube map, the direction varying noperspective (wrong) or smooth (correct)",
    scenes: &[SceneName::Skybox],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = cubemap::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
