//! `cargo run -p normals`: the `bumps` scene, a normal-mapped quad, lit.

fn main() -> std::process::ExitCode {
    command::run(&normals::demo::COMPARISON)
}
