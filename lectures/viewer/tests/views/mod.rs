//! The views of a viewer's state that the tests read and move: the
//! scene shown's quad, and the floor's and the sky's cameras.
// Each test file uses some of them.
#![allow(dead_code)]

use scenes::SceneName;
use viewer::State;

/// The quad of the view shown (`quad`, `mirror`, `bumps`), else the `quad` scene's.
pub fn quad(state: &State) -> scenes::Quad {
    let quad = state.view().quad().or(state.views[0].quad());
    *quad.expect("the quad scene has a quad")
}

/// The quad of the view shown, to change.
pub fn quad_mut(state: &mut State) -> &mut scenes::Quad {
    state.view_mut().quad_mut().expect("a scene with the quad")
}

/// The `floor` scene's camera.
pub fn floor(state: &State) -> scenes::Floor {
    *state.views[SceneName::Floor.index()]
        .floor()
        .expect("the floor")
}

/// The `skybox` scene's camera.
pub fn sky(state: &State) -> scenes::Skybox {
    *state.views[SceneName::Skybox.index()]
        .skybox()
        .expect("the sky")
}
