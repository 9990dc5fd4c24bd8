//! `cargo bench -p viewer`: one frame of every scene, panel and filter at
//! 1024 x 768, on one core and on two, as the viewer draws it (overlay and
//! packing into the window's buffer included); and the correct panel of
//! every scene with every filter at 1920 x 1080 on two (`hd_*`). 60 fps
//! needs a frame under 16.7 ms.

use scenes::{SceneName, Shade};
use viewer::frame::{self, Assets};
use viewer::state::DEFAULT_SIZE;
use viewer::{Filter, Panel, State, overlay};

fn main() {
    divan::main();
}

fn frame(state: &State, assets: &Assets, buffer: &mut [u32]) {
    let (w, h) = state.size();
    let picture = frame::render(state, assets).expect("drawn");
    overlay::present(&picture, buffer, w, h);
    let status = overlay::status(state, None, None);
    overlay::draw(buffer, w, h, state, &status);
}

/// Each view on one core and on two (`THREADS`), side by side in one run.
const THREADS: [usize; 2] = [1, 2];

fn bench<const T: usize>(
    bencher: divan::Bencher,
    scene: SceneName,
    panel: Panel,
    filter: Filter,
    shade: Shade,
) {
    sized::<T>(bencher, scene, panel, filter, shade, DEFAULT_SIZE);
}

/// [`bench`] at `size`, `(width, height)`.
fn sized<const T: usize>(
    bencher: divan::Bencher,
    scene: SceneName,
    panel: Panel,
    filter: Filter,
    shade: Shade,
    (width, height): (u32, u32),
) {
    let mut state = State {
        scene,
        panel,
        filter,
        ..State::default()
    };
    state.resize(width, height);
    if state.view().has_texture() {
        state.view_mut().shade = shade; // bumps keeps its lit shading
    }
    let assets = Assets::load(&state).expect("procedural textures");
    let (w, h) = state.size();
    let mut buffer = vec![0u32; (w * h) as usize];
    canvas::parallel::with_threads(T, || {
        bencher.bench_local(|| frame(&state, &assets, &mut buffer));
    });
}

const SCENES: [SceneName; 5] = SceneName::ALL;

#[divan::bench(args = SCENES, consts = THREADS)]
fn correct<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Nearest,
        Shade::Checker,
    );
}

#[divan::bench(args = SCENES, consts = THREADS)]
fn affine<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Affine,
        Filter::Nearest,
        Shade::Checker,
    );
}

#[divan::bench(args = SCENES, consts = THREADS)]
fn split<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Split,
        Filter::Nearest,
        Shade::Checker,
    );
}

#[divan::bench(args = SCENES, consts = THREADS)]
fn difference<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Difference,
        Filter::Nearest,
        Shade::Checker,
    );
}

#[divan::bench(args = [SceneName::Quad, SceneName::Floor, SceneName::Skybox, SceneName::Mirror], consts = THREADS)]
fn bilinear<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Bilinear,
        Shade::Checker,
    );
}

#[divan::bench(args = [SceneName::Quad, SceneName::Floor], consts = THREADS)]
fn mipmapped<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    bench::<T>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Mipmapped,
        Shade::Checker,
    );
}

/// 1920 x 1080, the window of issue 30's goal.
const HD: (u32, u32) = (1920, 1080);

#[divan::bench(args = SCENES)]
fn hd_correct(bencher: divan::Bencher, scene: SceneName) {
    sized::<2>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Nearest,
        Shade::Checker,
        HD,
    );
}

#[divan::bench(args = [SceneName::Quad, SceneName::Floor, SceneName::Skybox, SceneName::Mirror])]
fn hd_bilinear(bencher: divan::Bencher, scene: SceneName) {
    sized::<2>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Bilinear,
        Shade::Checker,
        HD,
    );
}

#[divan::bench(args = [SceneName::Quad, SceneName::Floor])]
fn hd_mipmapped(bencher: divan::Bencher, scene: SceneName) {
    sized::<2>(
        bencher,
        scene,
        Panel::Correct,
        Filter::Mipmapped,
        Shade::Checker,
        HD,
    );
}

#[divan::bench(args = SCENES)]
fn hd_difference(bencher: divan::Bencher, scene: SceneName) {
    sized::<2>(
        bencher,
        scene,
        Panel::Difference,
        Filter::Nearest,
        Shade::Checker,
        HD,
    );
}

/// The quad tipped a degree further every frame, as a drag does: what
/// the scenes keep from frame to frame for one tilt (the bumps' eye
/// normals) worked out again each frame. Beside `correct`, which redraws
/// an unchanged view.
#[divan::bench(args = [SceneName::Quad, SceneName::Mirror, SceneName::Bumps], consts = THREADS)]
fn tilting<const T: usize>(bencher: divan::Bencher, scene: SceneName) {
    let state = State {
        scene,
        panel: Panel::Correct,
        ..State::default()
    };
    let assets = Assets::load(&state).expect("procedural textures");
    let (w, h) = state.size();
    let mut buffer = vec![0u32; (w * h) as usize];
    let mut tilted = state.clone();
    let mut step = 0;
    canvas::parallel::with_threads(T, || {
        bencher.bench_local(|| {
            step = (step + 1) % 20;
            let quad = tilted.view_mut().quad_mut().expect("a scene with the quad");
            quad.tilt_deg = 40.0 + step as f32;
            frame(&tilted, &assets, &mut buffer);
        });
    });
}

/// The inspector's cost: the correct panel with a pixel pinned (the
/// frame, then the inspection at the pixel and its panel drawn), beside
/// `correct` without one. Mipmapped also draws the pixel's `dFdx(uv)` and
/// `dFdy(uv)` for the mip level (the scene again, scissored to the pixel).
#[divan::bench(args = SCENES)]
fn correct_inspected(bencher: divan::Bencher, scene: SceneName) {
    inspected(bencher, scene, Filter::Nearest);
}

/// [`correct_inspected`], mipmapped (`quad` and `floor`).
#[divan::bench(args = [SceneName::Quad, SceneName::Floor])]
fn correct_mipmapped_inspected(bencher: divan::Bencher, scene: SceneName) {
    inspected(bencher, scene, Filter::Mipmapped);
}

fn inspected(bencher: divan::Bencher, scene: SceneName, filter: Filter) {
    let state = State {
        scene,
        panel: Panel::Correct,
        filter,
        pinned: Some((600, 300)),
        ..State::default()
    };
    let assets = Assets::load(&state).expect("procedural textures");
    let (w, h) = state.size();
    let mut buffer = vec![0u32; (w * h) as usize];
    bencher.bench_local(|| {
        frame(&state, &assets, &mut buffer);
        let shown = frame::inspect(&state, &assets, None)
            .expect("pinned")
            .expect("inspected");
        let lines = shown.wrapped(&["smooth"], overlay::INSPECTOR_COLS);
        overlay::draw_inspector(&mut buffer, (w, h), &lines, 600, 150);
        overlay::draw_marker(&mut buffer, w, h, (600, 300));
    });
}
