//! `cargo run -p reflection`: the quad as a mirror (or `--material glass`)
//! in a cube map's environment.

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "reflection",
    about: "The quad as a mirror or glass in a cube map: B(w) = 2 (w . n) n - w, or refract(-w, n, eta)",
    scenes: &[SceneName::Mirror],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = reflection::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
