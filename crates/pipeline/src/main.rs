//! `cargo run -p pipeline -- --scene quad|floor`: the scene through the
//! assembled pipeline, with a figure that walks its stages.

fn main() -> std::process::ExitCode {
    command::run(&pipeline::demo::COMPARISON)
}
