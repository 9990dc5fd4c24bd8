//! The comparison's pictures: what they show, not their hashes.

// In exercise mode only tests/exercises.rs runs: it judges each exercise alone.
#![cfg(not(feature = "exercise"))]

#[test]
fn the_comparison_shows_what_the_lecture_says() {
    scenes::check::assert_comparison_facts(affine::demo::render);
}
