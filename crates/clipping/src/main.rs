//! `cargo run -p clipping`: the floor that runs behind the eye, divided
//! before clipping (wrong), clipped and `noperspective` (wrong), clipped
//! and `smooth` (correct).

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "clipping",
    about: "The floor that runs behind the eye: clipped in clip space before the divide",
    scenes: &[SceneName::Floor],
};

fn main() -> ExitCode {
    let request = cli::parse_or_exit(&OFFER);
    let picture = clipping::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
