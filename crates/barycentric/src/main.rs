//! `cargo run -p barycentric`: the quad through the rasterizer, with the
//! window barycentric weights (wrong) beside the 3D barycentric
//! coordinates of the point seen through each pixel (correct).

fn main() -> std::process::ExitCode {
    command::run(&barycentric::demo::COMPARISON)
}
