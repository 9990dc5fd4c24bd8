//! The precision table of the crate's front page: mean and largest angle
//! between a unit normal and its round trip through a texel, over 10⁶
//! directions spread evenly over the sphere (a Fibonacci lattice).
//!
//! ```text
//! cargo run --release -p normals --example encoding_table > crates/normals/doc/table.md
//! ```

use glam::DVec3;
use normals::{decode, decode_octahedral, encode, encode_octahedral};

const COUNT: usize = 1_000_000;

/// The `k`-th of `COUNT` directions on the Fibonacci lattice.
fn direction(k: usize) -> DVec3 {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let z = 1.0 - 2.0 * (k as f64 + 0.5) / COUNT as f64;
    let r = (1.0 - z * z).sqrt();
    let phi = golden * k as f64;
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

fn measure(round_trip: impl Fn(DVec3) -> DVec3) -> (f64, f64) {
    let (mut sum, mut max) = (0.0f64, 0.0f64);
    for k in 0..COUNT {
        let n = direction(k);
        let angle = n.dot(round_trip(n)).clamp(-1.0, 1.0).acos().to_degrees();
        sum += angle;
        max = max.max(angle);
    }
    (sum / COUNT as f64, max)
}

/// An encoding: its name, its bits, and the round trip through it.
type Row = (&'static str, u32, Box<dyn Fn(DVec3) -> DVec3>);

fn main() {
    let rows: [Row; 5] = [
        (
            "`2 rgb - 1`, 8 bits a channel",
            24,
            Box::new(|n| decode(encode(n, 255).unwrap(), 255).unwrap()),
        ),
        (
            "`2 rgb - 1`, 16 bits a channel",
            48,
            Box::new(|n| decode(encode(n, 65535).unwrap(), 65535).unwrap()),
        ),
        (
            "octahedral, 8 + 8",
            16,
            Box::new(|n| decode_octahedral(encode_octahedral(n, 8).unwrap(), 8)),
        ),
        (
            "octahedral, 12 + 12",
            24,
            Box::new(|n| decode_octahedral(encode_octahedral(n, 12).unwrap(), 12)),
        ),
        (
            "octahedral, 16 + 16",
            32,
            Box::new(|n| decode_octahedral(encode_octahedral(n, 16).unwrap(), 16)),
        ),
    ];
    println!("| encoding | bits | mean error | largest error |");
    println!("| --- | --- | --- | --- |");
    for (name, bits, round_trip) in &rows {
        let (mean, max) = measure(round_trip);
        println!("| {name} | {bits} | {mean:.4}° | {max:.4}° |");
    }
}
