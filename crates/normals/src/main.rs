//! `cargo run -p normals`: the `bumps` scene, a normal-mapped quad, lit.

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "normals",
    about: "The tilted quad with a normal map: n = 2 rgb - 1, in the quad's tangent frame, lit",
    scenes: &[SceneName::Bumps],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = normals::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
