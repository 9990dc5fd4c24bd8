//! `cargo run -p reflection`: the quad as a mirror (or `--material glass`)
//! in a cube map's environment. `cargo run -p reflection -- probe PHOTO
//! --out DIR`: a photograph of a mirror ball to a cube map folder.

mod probe_command;

use scenes::cli::{self, Offer, SceneName};
use std::process::ExitCode;

const OFFER: Offer = Offer {
    binary: "reflection",
    about: "The quad as a mirror or glass in a cube map: B(w) = 2 (w . n) n - w, or refract(-w, n, eta)",
    scenes: &[SceneName::Mirror],
};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("probe") {
        return match probe_command::run(args[1..].to_vec()) {
            Ok(paths) => {
                for p in paths {
                    println!("{}", p.display());
                }
                ExitCode::SUCCESS
            }
            Err(e) if e.is_empty() => ExitCode::SUCCESS, // --help
            Err(e) => {
                eprintln!("reflection probe: {e}");
                ExitCode::from(2)
            }
        };
    }
    let request = cli::parse_or_exit(&OFFER);
    let picture = reflection::demo::comparison(&request);
    cli::write(&OFFER, &request, picture)
}
