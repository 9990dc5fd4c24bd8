//! The same flags give the same bytes: every comparison binary's picture,
//! drawn twice, is written as the very same PNG file.

use canvas::Picture;
use scenes::Comparison;

fn png_bytes(picture: &Picture, name: &str) -> Vec<u8> {
    let path = std::env::temp_dir().join(format!("determinism-{}-{name}.png", std::process::id()));
    picture.save(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    bytes
}

#[test]
fn the_same_flags_give_the_same_bytes() {
    let cases: [(&dyn Comparison, &[&str]); 8] = [
        (&affine::demo::COMPARISON, &["--shade", "uv"]),
        (&barycentric::demo::COMPARISON, &[]),
        (
            &rational::demo::COMPARISON,
            &["--panel", "correct", "--shade", "uv"],
        ),
        (&clipping::demo::COMPARISON, &[]),
        (
            &pipeline::demo::COMPARISON,
            &["--scene", "floor", "--panel", "affine"],
        ),
        (&normals::demo::COMPARISON, &["--shade", "normal"]),
        (&cubemap::demo::COMPARISON, &[]),
        (&reflection::demo::COMPARISON, &["--material", "glass"]),
    ];
    for (comparison, args) in cases {
        let offer = comparison.offer();
        let sized = args
            .iter()
            .copied()
            .chain(["--width", "96", "--height", "80"]);
        let request = command::parse(&offer, sized).unwrap();
        let draw = || command::draw(comparison, &request).unwrap();
        let name = offer.binary;
        let (a, b) = (
            png_bytes(&draw(), &format!("{name}-a")),
            png_bytes(&draw(), &format!("{name}-b")),
        );
        assert!(a == b, "{name}: two runs wrote different bytes");
    }
}
