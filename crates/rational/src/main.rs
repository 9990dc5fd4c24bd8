//! `cargo run -p rational`: the quad as OpenGL draws it, texture
//! coordinates `noperspective` (wrong) beside `smooth` (correct).

fn main() -> std::process::ExitCode {
    command::run(&rational::demo::COMPARISON)
}
