//! `cargo run -p reflection`: the quad as a mirror (or `--material glass`)
//! in a cube map's environment. `cargo run -p reflection -- probe PHOTO
//! --out DIR`: a photograph of a mirror ball to a cube map folder.

mod probe_command;

use std::process::ExitCode;

fn main() -> ExitCode {
    if std::env::args_os().nth(1).is_some_and(|a| a == "probe") {
        // As the OS gave them: a file name need not be UTF-8.
        let args: Vec<std::ffi::OsString> = std::env::args_os().skip(2).collect();
        return match probe_command::run(args) {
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
    command::run(&reflection::demo::COMPARISON)
}
