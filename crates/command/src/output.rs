//! The end of a comparison binary: the picture written and its path
//! printed, or the one-line error and exit status 2.

use crate::request::Request;

use scenes::Offer;
use std::fmt;
use std::process::ExitCode;

/// Ends a comparison binary: writes `picture` to the request's `--out`
/// and prints the path, or prints the one-line error; the exit status is 0
/// or 2.
pub fn write<E: fmt::Display>(
    offer: &Offer,
    request: &Request,
    picture: Result<canvas::Picture, E>,
) -> ExitCode {
    let saved = picture.map_err(|e| e.to_string()).and_then(|p| {
        let out = request.prepare_out()?;
        p.save(out).map_err(|e| e.to_string())
    });
    match saved {
        Ok(()) => {
            use std::io::Write;
            let _ = writeln!(std::io::stdout(), "{}", request.out.display()); // no panic on a closed pipe
            ExitCode::SUCCESS
        }
        Err(e) => fail(offer.binary, e),
    }
}

/// Prints `binary: message` on standard error and gives exit status 2.
pub fn fail(binary: &str, message: impl fmt::Display) -> ExitCode {
    eprintln!("{binary}: {message}");
    ExitCode::from(2)
}

impl Request {
    /// The path to write, creating the default `out/` folder when the path
    /// is the binary's own default (a folder named by `--out` must exist).
    pub fn prepare_out(&self) -> Result<&std::path::Path, String> {
        if let (true, Some(dir)) = (self.default_out, self.out.parent()) {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", canvas::quoted(dir)))?;
        }
        Ok(&self.out)
    }
}
