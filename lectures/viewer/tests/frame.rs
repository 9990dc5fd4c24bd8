//! The frame is a pure function of the state: a state with one panel and
//! the nearest filter gives the same PNG, byte for byte, as the comparison
//! binary given the command line the viewer prints for it.

use canvas::Picture;
use command as cli;
use scenes::{Comparison, Convention, Material, SceneName, SceneRequest, Shade};
use viewer::frame::{self, Assets};
use viewer::{Filter, Input, Key, Panel, State, apply};

mod views;
use views::{floor, quad, quad_mut};

/// The binary's picture for the arguments the state prints: parsed by the
/// binary's own parser, drawn by the function its `main` calls.
/// Every scene the viewer shows.
const SCENES: [SceneName; 5] = SceneName::ALL;

/// The comparison whose binary the viewer's printed line names.
fn comparison_of(binary: &str) -> &'static dyn Comparison {
    match binary {
        "pipeline" => &pipeline::demo::COMPARISON,
        "cubemap" => &cubemap::demo::COMPARISON,
        "reflection" => &reflection::demo::COMPARISON,
        "normals" => &normals::demo::COMPARISON,
        other => panic!("unknown binary {other}"),
    }
}

fn binary_picture(state: &State) -> Picture {
    let (binary, args) = state
        .binary_args()
        .expect("one panel, nearest: a binary draws it");
    let comparison = comparison_of(binary);
    let request =
        cli::parse(&comparison.offer(), &args).unwrap_or_else(|e| panic!("{binary} {args:?}: {e}"));
    cli::draw(comparison, &request).expect("the binary draws it")
}

fn small(scene: SceneName) -> State {
    let mut state = State {
        scene,
        ..State::default()
    };
    state.resize(150, 110);
    state
}

fn assert_same_as_binary(state: &State) {
    let assets = Assets::load(state).expect("procedural textures");
    for panel in [Panel::Affine, Panel::Correct] {
        let state = State {
            panel,
            ..state.clone()
        };
        let viewer = frame::picture(&state, &assets).expect("the viewer draws it");
        let binary = binary_picture(&state);
        assert_eq!(
            viewer.dimensions(),
            binary.dimensions(),
            "{:?}",
            state.viewer_args()
        );
        assert!(
            viewer == binary,
            "the viewer and `{:?}` differ",
            state.binary_args()
        );
    }
}

#[test]
fn quad_after_a_drag_is_the_pipeline_binarys_picture() {
    let mut state = small(SceneName::Quad);
    apply(&mut state, Input::Drag { dx: 3.0, dy: -17.0 });
    apply(&mut state, Input::Scroll { lines: 1.5 });
    assert_ne!(quad(&state).tilt_deg, 60.0);
    assert_same_as_binary(&state);
    state.view_mut().shade = Shade::Uv; // the 16-bit uv image, as the binary writes it
    assert_same_as_binary(&state);
}

#[test]
fn floor_looked_down_is_the_pipeline_binarys_picture() {
    let mut state = small(SceneName::Floor);
    apply(&mut state, Input::Drag { dx: 0.0, dy: -9.0 });
    assert_same_as_binary(&state);
}

#[test]
fn skybox_looked_around_is_the_cubemap_binarys_picture() {
    let mut state = small(SceneName::Skybox);
    apply(&mut state, Input::Drag { dx: 41.0, dy: 12.0 });
    assert_same_as_binary(&state);
}

#[test]
fn glass_is_the_reflection_binarys_picture() {
    let mut state = small(SceneName::Mirror);
    apply(&mut state, Input::Key(Key::Char('m')));
    assert!(matches!(
        state.view().scene,
        SceneRequest::Mirror(_, Material::Glass, ..)
    ));
    assert_same_as_binary(&state);
}

#[test]
fn bumps_in_every_shading_is_the_normals_binarys_picture() {
    let mut state = small(SceneName::Bumps);
    apply(&mut state, Input::Key(Key::Char('g')));
    assert!(matches!(
        state.view().scene,
        SceneRequest::Bumps(_, _, Convention::Dx)
    ));
    for shade in [Shade::Lit, Shade::Normal, Shade::Checker, Shade::Uv] {
        state.view_mut().shade = shade;
        assert_same_as_binary(&state);
    }
}

#[test]
fn bumps_frames_after_a_tilt_or_a_convention_changes_are_the_binarys_pictures() {
    // One set of textures for the whole run, as the viewer keeps them:
    // the texel colours its normal map keeps must follow the tilt, the
    // convention and the shading (a frame drawn with the last ones is
    // another picture).
    let mut state = small(SceneName::Bumps);
    let assets = Assets::load(&state).expect("procedural textures");
    let (tilt, flip) = (|dy| Input::Drag { dx: 0.0, dy }, Input::Key(Key::Char('g')));
    let steps = [
        (tilt(0.0), Shade::Lit),
        (tilt(23.0), Shade::Lit),
        (flip, Shade::Lit),
        (tilt(-23.0), Shade::Lit),
        (flip, Shade::Lit),
        (tilt(0.0), Shade::Normal),
        (tilt(11.0), Shade::Normal),
        (flip, Shade::Normal),
        (tilt(0.0), Shade::Lit),
        (tilt(0.0), Shade::Checker),
        (tilt(0.0), Shade::Normal),
    ];
    let mut pictures = Vec::new();
    for (input, shade) in steps {
        apply(&mut state, input);
        state.view_mut().shade = shade;
        assert!(assets.serve(&state), "the same textures serve the view");
        // The frame on screen (`frame::picture` of one panel at nearest
        // is the panel, drawn without the kept colours).
        let viewer = Picture::from(&frame::render(&state, &assets).expect("the viewer draws it"));
        assert!(
            viewer == binary_picture(&state),
            "the viewer and `{:?}` differ",
            state.binary_args()
        );
        pictures.push(viewer);
    }
    // Each change is seen: no two frames in a row alike.
    assert!(pictures.windows(2).all(|p| p[0] != p[1]));
}

#[test]
fn the_viewers_own_line_opens_the_same_view() {
    let mut state = small(SceneName::Quad);
    let inputs = [
        Input::Drag { dx: 0.0, dy: 7.3 },
        Input::Key(Key::Char('2')),
        Input::Key(Key::Char('f')),
        Input::Key(Key::Char('b')),
        Input::Scroll { lines: -2.0 },
        Input::Key(Key::Char('3')),
        Input::Drag { dx: -30.5, dy: 4.0 },
        Input::Key(Key::Char('d')),
        Input::Key(Key::Char('5')),
        Input::Key(Key::Char('t')),
    ];
    for input in inputs {
        apply(&mut state, input);
        let args = state.viewer_args();
        let mut again = viewer::cli::parse(&args).expect("the printed line parses");
        // Only the scene shown is on the line: compare that scene's numbers.
        let (a, b) = (state.view().fov_deg(), again.view().fov_deg());
        assert_eq!(a, b, "{args:?}");
        assert_eq!(again.scene, state.scene);
        assert_eq!(again.panel, state.panel);
        assert_eq!(again.filter(), state.filter());
        assert_eq!(again.shade(), state.shade());
        again.help = state.help;
        let assets = Assets::load(&state).expect("procedural textures");
        assert!(
            frame::render(&again, &assets) == frame::render(&state, &assets),
            "{args:?} draws another picture"
        );
    }
}

#[test]
fn split_is_affine_on_the_left_and_correct_on_the_right_in_every_scene() {
    // Drawn as two scissored passes into one frame buffer: each half must
    // be its own panel, bit for bit.
    let cases = [
        (SceneName::Quad, Filter::Nearest),
        (SceneName::Quad, Filter::Bilinear),
        (SceneName::Floor, Filter::Nearest),
        (SceneName::Skybox, Filter::Nearest),
        (SceneName::Skybox, Filter::Bilinear),
        (SceneName::Mirror, Filter::Bilinear),
        (SceneName::Bumps, Filter::Nearest),
    ];
    for (scene, filter) in cases {
        let mut state = small(scene);
        state.resize(151, 110); // an odd width: the right half is the wider
        state.panel = Panel::Split;
        state.filter = filter;
        let assets = Assets::load(&state).expect("procedural textures");
        let split = frame::render(&state, &assets).expect("drawn");
        let panel = |panel| {
            let state = State {
                panel,
                ..state.clone()
            };
            frame::render(&state, &assets).expect("drawn")
        };
        let (affine, correct) = (panel(Panel::Affine), panel(Panel::Correct));
        let half = split.width() / 2;
        assert_ne!(affine, correct, "{scene:?}: the two panels differ");
        for j in 0..split.height() {
            for i in 0..split.width() {
                let want = if i < half { &affine } else { &correct };
                assert_eq!(
                    split.get(i, j),
                    want.get(i, j),
                    "{scene:?} {filter:?} pixel ({i}, {j})"
                );
            }
        }
    }
}

/// The heat map of `scene`'s quad: black on every covered pixel at tilt 0
/// (every vertex has the same `w`, so both panels look up the same
/// texels), and more than 100 bright pixels at tilt 70.
fn assert_heat_map_black_flat_and_bright_tilted(scene: SceneName) {
    let mut state = small(scene);
    state.panel = Panel::Difference;
    let assets = Assets::load(&state).expect("procedural textures");
    quad_mut(&mut state).tilt_deg = 0.0;
    let flat = frame::render(&state, &assets).expect("drawn");
    let covered: Vec<[u8; 3]> = flat
        .pixels()
        .iter()
        .copied()
        .filter(|&p| p != canvas::BACKGROUND)
        .collect();
    assert!(covered.len() > 1000, "{scene:?}: the quad covers pixels");
    assert!(
        covered.iter().all(|&p| p == [0, 0, 0]),
        "{scene:?}, tilt 0: no difference"
    );
    quad_mut(&mut state).tilt_deg = 70.0;
    let tilted = frame::render(&state, &assets).expect("drawn");
    let bright = tilted
        .pixels()
        .iter()
        .filter(|&&p| p != canvas::BACKGROUND && p != frame::ONE_PANEL_ONLY)
        .filter(|p| p.iter().map(|&c| c as u32).sum::<u32>() > 300)
        .count();
    assert!(
        bright > 100,
        "{scene:?}, tilt 70: the panels part ({bright} bright pixels)"
    );
}

#[test]
fn the_heat_map_is_black_at_tilt_0_and_bright_where_the_quad_bends() {
    assert_heat_map_black_flat_and_bright_tilted(SceneName::Quad); // uv apart, in checks
    assert_heat_map_black_flat_and_bright_tilted(SceneName::Mirror); // directions apart, in degrees
}

#[test]
fn mipmapping_greys_the_far_floor_and_nearest_does_not() {
    let mut state = small(SceneName::Floor);
    state.resize(200, 200);
    state.view_mut().floor_mut().expect("the floor").pitch_deg = 5.0;
    let assets = Assets::load(&state).expect("procedural textures");
    // Rows just below the horizon, where a pixel spans many checks.
    let far_rows = |state: &State| -> Vec<[u8; 3]> {
        let picture = frame::render(state, &assets).expect("drawn");
        let horizon = (0..picture.height())
            .rev()
            .find(|&j| picture.row(j).iter().all(|&p| p != canvas::BACKGROUND))
            .expect("the floor reaches up");
        (horizon.saturating_sub(6)..=horizon)
            .flat_map(|j| picture.row(j).to_vec())
            .collect()
    };
    let grey = |p: &[u8; 3]| (60..=220).contains(&p[0]);
    state.filter = Filter::Nearest;
    let nearest = far_rows(&state);
    state.filter = Filter::Mipmapped;
    let mipmapped = far_rows(&state);
    let share = |v: &[[u8; 3]]| v.iter().filter(|p| grey(p)).count() as f64 / v.len() as f64;
    assert_eq!(
        share(&nearest),
        0.0,
        "nearest shows only the two check colours"
    );
    assert!(share(&mipmapped) > 0.9, "mipmapped: {}", share(&mipmapped));
}

#[test]
fn a_quad_through_the_near_plane_is_an_error_not_a_panic() {
    // mirror and bumps are defined only in front of the near plane (SCENES.md).
    for scene in [SceneName::Mirror, SceneName::Bumps] {
        let mut state = small(scene);
        quad_mut(&mut state).distance = 0.5;
        quad_mut(&mut state).tilt_deg = 80.0;
        let assets = Assets::load(&state).expect("procedural textures");
        for panel in Panel::ALL {
            state.panel = panel;
            let drawn = frame::render(&state, &assets);
            assert!(drawn.is_err(), "{scene:?} {panel:?}");
            assert!(frame::picture(&state, &assets).is_err());
        }
    }
}

/// `--texture`: the viewer's nearest panels of a user's picture are the
/// pipeline binary's, given the command line it prints (which names the
/// texture), on the quad and the floor; the filters read it too.
#[test]
fn a_texture_file_is_the_pipeline_binarys_picture() {
    let dir = std::env::temp_dir().join(format!("viewer-texture-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("photo.png");
    // Not square, not a power of two, no two neighbours alike.
    image::RgbImage::from_fn(37, 23, |x, y| {
        image::Rgb([(x * 7) as u8, (y * 11) as u8, ((x + y) * 3) as u8])
    })
    .save(&path)
    .unwrap();
    for scene in [SceneName::Quad, SceneName::Floor] {
        let mut state = small(scene);
        state.view_mut().texture = Some(path.clone());
        let (_, args) = state.binary_args().unwrap();
        assert!(args.windows(2).any(|w| w[0] == "--texture"), "{args:?}");
        assert_same_as_binary(&state);
        let assets = Assets::load(&state).unwrap();
        // The frame on screen at nearest (the texels read four pixels a
        // step) is the binary's panel too.
        for panel in [Panel::Affine, Panel::Correct] {
            let state = State {
                panel,
                ..state.clone()
            };
            let shown = Picture::from(&frame::render(&state, &assets).unwrap());
            assert!(shown == binary_picture(&state), "{scene:?} {panel:?}");
        }
        let nearest = frame::picture(&state, &assets).unwrap();
        for filter in [Filter::Bilinear, Filter::Mipmapped] {
            let filtered = frame::picture(
                &State {
                    filter,
                    ..state.clone()
                },
                &assets,
            )
            .unwrap();
            assert_ne!(filtered, nearest, "{scene:?} {filter:?} reads no texture");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// Dropping files on the window: a picture becomes the quad's texture, a
/// cross (4 x 3) the environment, each switching to a scene that shows it;
/// a file that cannot be read changes nothing and says why in one line.
#[test]
fn dropped_files_become_the_texture_or_the_environment() {
    use viewer::dropped::dropped;
    let dir = std::env::temp_dir().join(format!("viewer-drop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let photo = dir.join("photo.jpg");
    image::RgbImage::from_fn(40, 30, |x, y| image::Rgb([x as u8 * 6, y as u8 * 8, 90]))
        .save(&photo)
        .unwrap();
    let cross = dir.join("cross.png");
    cubemap::CubeMap::procedural(16)
        .to_cross([0, 0, 0])
        .save(&cross)
        .unwrap();
    let broken = dir.join("broken.png");
    std::fs::write(&broken, b"not a picture").unwrap();

    let state = small(SceneName::Bumps);
    let (state, _) = dropped(&state, &photo).unwrap();
    assert_eq!(
        (state.scene, state.view().texture.as_deref()),
        (SceneName::Quad, Some(photo.as_path()))
    );
    let (state, _) = dropped(&state, &cross).unwrap();
    assert_eq!(
        (state.scene, state.view().environment()),
        (SceneName::Skybox, Some(cross.as_path()))
    );
    let e = dropped(&state, &broken)
        .err()
        .expect("a broken file is refused");
    assert_eq!(e.lines().count(), 1, "{e}");
    let _ = std::fs::remove_dir_all(dir);
}

/// The pinned pixel's panel shows, for every scene, what the scene's
/// comparison binary prints for `--inspect` at that pixel (the same
/// values), with the colour each panel has on screen.
#[test]
fn the_inspector_shows_the_binarys_inspection_and_the_colour_on_screen() {
    for scene in SCENES {
        let mut state = small(scene);
        state.pinned = Some((70, 40));
        let assets = Assets::load(&state).expect("procedural textures");
        for panel in [Panel::Affine, Panel::Correct] {
            state.panel = panel;
            let picture = frame::render(&state, &assets).expect("drawn");
            let shown = frame::inspect(&state, &assets, Some(&picture))
                .expect("pinned")
                .expect("inspected");
            let (binary, args) = state.binary_args().expect("a binary draws it");
            let comparison = comparison_of(binary);
            let request = cli::parse(&comparison.offer(), &args).expect("parses");
            let printed = comparison
                .inspect(&request.view, (70, 40))
                .unwrap()
                .unwrap();
            let key = if panel == Panel::Affine {
                "noperspective"
            } else {
                "smooth"
            };
            let without_colour = |i: &scenes::inspection::Inspection| {
                let mut s = i.section(key).unwrap().clone();
                s.lines
                    .iter_mut()
                    .for_each(|l| l.retain(|l| l.key != "colour"));
                s
            };
            assert_eq!(
                without_colour(&shown),
                without_colour(&printed),
                "{scene:?}"
            );
            let colour = shown.value(key, "colour").expect("a colour line");
            let at = picture.get(70, 40).map(u64::from).to_vec();
            assert_eq!(colour, &scenes::inspection::Value::Address(at), "{scene:?}");
        }
    }
}

/// Mipmapped, the panel adds the uv steps across the pixel's 2x2 quad and
/// the level they give; far down the floor the level is high, near it low.
#[test]
fn mipmapped_the_inspector_shows_the_level_of_detail() {
    let mut state = small(SceneName::Floor);
    state.filter = Filter::Mipmapped;
    let assets = Assets::load(&state).expect("procedural textures");
    let mut level = |j| {
        state.pinned = Some((75, j));
        let i = frame::inspect(&state, &assets, None).unwrap().unwrap();
        match i.value("smooth", "mip_level") {
            Some(scenes::inspection::Value::Number(x)) => Some(*x),
            _ => None,
        }
    };
    let (near, far) = (level(10), level(85));
    assert_eq!(
        near,
        Some(0.0),
        "near the eye a pixel steps less than a texel"
    );
    assert!(far.unwrap() > 5.0, "at the horizon: {far:?}");
    assert_eq!(level(100), None, "the sky: no triangle, no level");
    // The filter's own level there, from the whole panel's uv and steps.
    let scene = floor(&state).scene();
    let uv = pipeline::demo::render_steps(&scene, scenes::Interpolation::Smooth).unwrap();
    let filtered = uv.get(75, 85).unwrap().lod(assets.checker.size());
    assert_eq!(far, Some(f64::from(filtered)));
}

/// Every scene, panel and filter draws the same bytes on 1, 2 and 7
/// threads (the rows shaded on several cores, the heat map's two panels
/// on two): the picture never depends on how many cores drew it.
#[test]
fn every_view_is_the_same_whatever_the_thread_count() {
    for scene in SCENES {
        let mut state = small(scene);
        let assets = Assets::load(&state).expect("procedural textures");
        for panel in Panel::ALL {
            for filter in state.filters().to_vec() {
                (state.panel, state.filter) = (panel, filter);
                let [one, two, seven] = [1, 2, 7].map(|n| {
                    canvas::parallel::with_threads(n, || frame::render(&state, &assets))
                        .expect("drawn")
                });
                let view = format!("{scene:?} {panel:?} {filter:?}");
                assert!(one == two, "{view}: 1 and 2 threads differ");
                assert!(one == seven, "{view}: 1 and 7 threads differ");
            }
        }
    }
}

/// `o`: every scene drawn by OpenGL is the CPU pipeline's picture, but
/// for the pixels the opengl crate's rules allow (ties at edges and
/// texels); `x`: the map of where, with its count. Skipped in one line
/// without OpenGL (failed under CI).
#[test]
fn opengl_draws_the_cpu_pipelines_picture() {
    use viewer::state::DrawnBy;
    if let Err(e) = opengl::draw::renderer() {
        assert!(
            std::env::var("CI").map_or(true, |v| v != "true"),
            "CI must have OpenGL: {e}"
        );
        eprintln!("skipped: {e}");
        return;
    }
    for scene in SCENES {
        for panel in [Panel::Correct, Panel::Split] {
            let state = State {
                panel,
                ..small(scene)
            };
            let assets = Assets::load(&state).unwrap();
            let cpu = frame::render(&state, &assets).unwrap();
            let gl = frame::render(
                &State {
                    drawn_by: DrawnBy::OpenGl,
                    ..state.clone()
                },
                &assets,
            )
            .unwrap();
            let (map, line) = viewer::gl::apart(&gl, &cpu).unwrap();
            let all = cpu
                .pixels()
                .iter()
                .zip(gl.pixels())
                .filter(|(a, b)| a != b)
                .count();
            let white = map
                .pixels()
                .iter()
                .filter(|p| **p == [255, 255, 255])
                .count();
            eprintln!("{scene:?} {panel:?}: {line}");
            assert_eq!(
                white + all,
                map.pixels().len(),
                "the map shows each pixel that differs"
            );
            // The floor's and the skybox's affine panels reach behind the
            // eye, where no noperspective picture is canonical and
            // llvmpipe's differs (the opengl crate's notes): their split is
            // held on its correct half.
            let behind =
                matches!(scene, SceneName::Floor | SceneName::Skybox) && panel == Panel::Split;
            let half = if behind { cpu.width() / 2 } else { 0 };
            let differ = (0..cpu.height())
                .flat_map(|j| (half..cpu.width()).map(move |i| (i, j)))
                .filter(|&(i, j)| cpu.get(i, j) != gl.get(i, j))
                .count();
            // At most one pixel in 500 is a tie.
            assert!(
                differ <= cpu.pixels().len() / 500,
                "{scene:?} {panel:?}: {line}"
            );
        }
    }
    // What S prints under `o`: the opengl binary's line, the same pixels.
    for (scene, shade) in SCENES
        .map(|s| (s, Shade::Checker))
        .into_iter()
        .chain([(SceneName::Floor, Shade::Uv)])
    {
        let mut state = State {
            panel: Panel::Correct,
            drawn_by: DrawnBy::OpenGl,
            ..small(scene)
        };
        if state.view().has_texture() {
            state.view_mut().shade = shade;
        }
        let assets = Assets::load(&state).unwrap();
        let (binary, args) = state.drawn_by_args().expect("one panel, nearest");
        assert_eq!(binary, "opengl");
        let request = cli::parse(&scenes::Comparison::offer(&opengl::COMPARISON), &args).unwrap();
        let written = cli::draw(&opengl::COMPARISON, &request).unwrap();
        let shown = frame::picture(&state, &assets).unwrap();
        assert!(written == shown, "{scene:?}: {args:?}");
    }
    let mut state = small(SceneName::Quad);
    state.panel = Panel::Difference;
    let assets = Assets::load(&state).unwrap();
    let gl = frame::render(
        &State {
            drawn_by: DrawnBy::OpenGl,
            ..state
        },
        &assets,
    );
    assert!(gl.unwrap_err().contains("heat map"));
}
