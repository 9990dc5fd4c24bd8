//! The same flags give the same bytes: every comparison binary's picture,
//! drawn twice, is written as the very same PNG file.

use canvas::Picture;
use scenes::cli::{Offer, Request, SceneName, parse};

fn png_bytes(picture: &Picture, name: &str) -> Vec<u8> {
    let path = std::env::temp_dir().join(format!("determinism-{}-{name}.png", std::process::id()));
    picture.save(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    bytes
}

fn request(scene: SceneName, args: &[&str]) -> Request {
    let scenes: &'static [SceneName] = match scene {
        SceneName::Quad => &[SceneName::Quad],
        SceneName::Floor => &[SceneName::Floor, SceneName::Quad],
        SceneName::Skybox => &[SceneName::Skybox],
        SceneName::Mirror => &[SceneName::Mirror],
        SceneName::Bumps => &[SceneName::Bumps],
    };
    parse(
        &Offer {
            binary: "test",
            about: "",
            scenes,
        },
        args.iter()
            .copied()
            .chain(["--width", "96", "--height", "80"]),
    )
    .unwrap()
}

#[test]
fn the_same_flags_give_the_same_bytes() {
    type Draw = Box<dyn Fn(&Request) -> Picture>;
    let cases: Vec<(&str, SceneName, &[&str], Draw)> = vec![
        (
            "affine",
            SceneName::Quad,
            &["--shade", "uv"],
            Box::new(|r| affine::demo::comparison(r).unwrap()),
        ),
        (
            "barycentric",
            SceneName::Quad,
            &[],
            Box::new(|r| barycentric::demo::comparison(r).unwrap()),
        ),
        (
            "rational",
            SceneName::Quad,
            &["--panel", "correct", "--shade", "uv"],
            Box::new(|r| rational::demo::comparison(r).unwrap()),
        ),
        (
            "clipping",
            SceneName::Floor,
            &[],
            Box::new(|r| clipping::demo::comparison(r).unwrap()),
        ),
        (
            "pipeline",
            SceneName::Floor,
            &["--panel", "affine"],
            Box::new(|r| pipeline::demo::comparison(r).unwrap()),
        ),
        (
            "normals",
            SceneName::Bumps,
            &["--shade", "normal"],
            Box::new(|r| normals::demo::comparison(r).unwrap()),
        ),
        (
            "cubemap",
            SceneName::Skybox,
            &[],
            Box::new(|r| cubemap::demo::comparison(r).unwrap()),
        ),
        (
            "reflection",
            SceneName::Mirror,
            &["--material", "glass"],
            Box::new(|r| reflection::demo::comparison(r).unwrap()),
        ),
    ];
    for (name, scene, args, draw) in cases {
        let r = request(scene, args);
        let (a, b) = (
            png_bytes(&draw(&r), &format!("{name}-a")),
            png_bytes(&draw(&r), &format!("{name}-b")),
        );
        assert!(a == b, "{name}: two runs wrote different bytes");
    }
}
