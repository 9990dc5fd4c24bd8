//! `cargo run -p cubemap`: looking around inside a cube map.

fn main() -> std::process::ExitCode {
    command::run(&cubemap::demo::COMPARISON)
}
