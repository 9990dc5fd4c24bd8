//! The comparison's pictures: what they show, not their hashes.

#[test]
fn the_comparison_shows_what_the_lecture_says() {
    scenes::check::assert_comparison_facts(rational::demo::render);
}
