//! The fuzz target's claim (fuzz/fuzz_targets/pipeline.rs) as a property
//! that runs in every `cargo test`: arbitrary triangles, NaN, infinities,
//! 1e30, `w = 0`, `w < 0`, zero area, never panic, never write outside the
//! frame buffer, and leave every depth in `[0, 1]`.

use clipping::ClipVertex;
use glam::DVec4;
use pipeline::{FragmentInput, Framebuffer, draw};
use proptest::prelude::*;
use rational::Interpolation;
use scenes::Viewport;

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e30),
        Just(-1e30),
        Just(0.0),
        -3.0..3.0f64,
        -1e4..1e4f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn hostile_triangles_never_break_the_pipeline(
        raw in prop::collection::vec((coordinate(), coordinate(), coordinate(), coordinate()), 3..12),
        size in (1u32..40, 1u32..30), noperspective in any::<bool>(),
    ) {
        let vertices: Vec<ClipVertex<1>> = raw
            .iter()
            .enumerate()
            .map(|(k, &(x, y, z, w))| ClipVertex { clip: DVec4::new(x, y, z, w), varyings: [k as f64] })
            .collect();
        let triangles: Vec<[usize; 3]> = (0..vertices.len() / 3).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
        let mode = if noperspective { Interpolation::NoPerspective } else { Interpolation::Smooth };
        let mut fb = Framebuffer::new(Viewport { width: size.0, height: size.1 }, 0u8);
        draw(&mut fb, mode, &vertices, &triangles, |v| *v, |f: &FragmentInput<1>| Some(f.value[0].clamp(1.0, 255.0) as u8), None);
        prop_assert!(fb.depth.pixels().iter().all(|d| (0.0..=1.0).contains(d)));
    }
}
