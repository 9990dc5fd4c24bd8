//! The command line every comparison binary shares (`SCENES.md`, last table).
//!
//! A binary states what it offers in an [`Offer`]; [`parse`] reads the
//! arguments against it and returns a [`Request`], or a [`CliError`]. A flag
//! that the chosen scene does not use, or a value out of range, is an error
//! of one line; [`parse_or_exit`] prints it and ends the program with status 2
//! before anything is drawn or written.

use crate::budget::within_memory;
use crate::grammar::{Flags, applies, defaults, first_line, for_scenes};
use crate::request::{Request, request};

use clap::{CommandFactory, FromArgMatches, ValueEnum};
use scenes::{Offer, SceneName, Shade};
use std::fmt;

/// Why a command line was refused, or `--help`.
#[derive(Clone, Debug, PartialEq)]
pub enum CliError {
    /// `--help` was asked for: the text to print, then exit 0.
    Help(String),
    /// A bad flag or value: one line, then exit 2.
    Invalid(String),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Help(text) => f.write_str(text),
            CliError::Invalid(line) => f.write_str(line),
        }
    }
}

/// Reads `args` (without the program name) against `offer`.
pub fn parse<I, S>(offer: &Offer, args: I) -> Result<Request, CliError>
where
    I: IntoIterator<Item = S>,
    S: Into<std::ffi::OsString> + Clone,
{
    let bin = offer.binary;
    let mut cmd = Flags::command().name(bin).about(offer.about);
    let offered = |flag: &str| offer.scenes.iter().any(|&s| applies(flag, s));
    let hidden: Vec<String> = Flags::command()
        .get_arguments()
        .filter_map(|a| a.get_long().map(str::to_string))
        .filter(|f| !offered(f) || (f == "scene" && offer.scenes.len() < 2))
        .filter(|f| !offer.inspects || (f != "inspect" && f != "json"))
        .collect();
    for flag in &hidden {
        cmd = cmd.mut_arg(flag.replace('-', "_"), |a| a.hide(true));
    }
    let longs: Vec<String> = Flags::command()
        .get_arguments()
        .filter_map(|a| a.get_long().map(str::to_string))
        .collect();
    for flag in longs {
        cmd = cmd.mut_arg(flag.replace('-', "_"), |a| {
            let help = a
                .get_help()
                .map(|h| for_scenes(&h.to_string(), offer.scenes));
            match help {
                Some(h) => a.help(h),
                None => a,
            }
        });
    }
    for (flag, default) in defaults(offer.scenes) {
        cmd = cmd.mut_arg(flag, |a| {
            let help = format!("{} [default: {default}]", a.get_help().unwrap_or_default());
            a.help(help)
        });
    }
    // Without the bumps scene, `--shade` is the checker or the uv image only.
    if !offer.scenes.contains(&SceneName::Bumps) {
        cmd = cmd.mut_arg("shade", |a| {
            a.help("Checker colours or the 16-bit uv image [default: checker]")
                .value_parser(clap::builder::TypedValueParser::map(
                    clap::builder::PossibleValuesParser::new(["checker", "uv"]),
                    |n: String| Shade::from_str(&n, false).expect("a possible value"),
                ))
        });
    }
    // `--scene` takes only the scenes this binary draws (its help lists them).
    let scenes = offer.scenes;
    let names: Vec<&'static str> = scenes.iter().map(|s| s.name()).collect();
    cmd = cmd.mut_arg("scene", move |a| {
        a.value_parser(clap::builder::TypedValueParser::map(
            clap::builder::PossibleValuesParser::new(names),
            |n: String| SceneName::from_str(&n, false).expect("a possible value"),
        ))
    });
    let argv =
        std::iter::once(std::ffi::OsString::from(bin)).chain(args.into_iter().map(Into::into));
    let matches = cmd.try_get_matches_from(argv).map_err(|e| match e.kind() {
        clap::error::ErrorKind::DisplayHelp => CliError::Help(e.to_string()),
        _ => CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))),
    })?;
    let flags = Flags::from_arg_matches(&matches)
        .map_err(|e| CliError::Invalid(format!("{bin}: {}", first_line(&e.to_string()))))?;
    let request = request(offer, &flags).map_err(|m| CliError::Invalid(format!("{bin}: {m}")))?;
    within_memory(offer, &request).map_err(|m| CliError::Invalid(format!("{bin}: {m}")))?;
    Ok(request)
}

/// [`parse`] on the process's arguments; on an error prints its one line
/// (or the help text) and exits with status 2 (0 after `--help`).
pub fn parse_or_exit(offer: &Offer) -> Request {
    match parse(offer, std::env::args_os().skip(1)) {
        Ok(r) => r,
        Err(CliError::Help(text)) => {
            print!("{text}");
            std::process::exit(0)
        }
        Err(CliError::Invalid(line)) => {
            eprintln!("{line}");
            std::process::exit(2)
        }
    }
}
