//! `cargo run -p affine`: the quad, with texture coordinates affine in
//! window coordinates (wrong) beside affine in object coordinates (correct).

fn main() -> std::process::ExitCode {
    command::run(&affine::demo::COMPARISON)
}
