//! `cargo run -p clipping`: the floor that runs behind the eye, divided
//! before clipping (wrong), clipped and `noperspective` (wrong), clipped
//! and `smooth` (correct).

fn main() -> std::process::ExitCode {
    command::run(&clipping::demo::COMPARISON)
}
