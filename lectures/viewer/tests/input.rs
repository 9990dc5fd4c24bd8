//! Input handling: every event the window can send, mapped to a state
//! change (or to saving, or quitting), without a window.

use scenes::{SceneName, Shade};
use viewer::input::{
    FOV_RANGE, KEYS, MAX_TILT, key_from_winit, key_with_ctrl, repeats, scroll_lines,
};
use viewer::{Action, Filter, Input, Key, Panel, Pointer, State, apply};
use winit::dpi::PhysicalPosition;
use winit::event::MouseScrollDelta;
use winit::keyboard::{Key as WinitKey, NamedKey, SmolStr};

mod views;
use views::{floor, quad, quad_mut, sky};

fn on(scene: SceneName) -> State {
    State {
        scene,
        ..State::default()
    }
}

fn key(c: char) -> Input {
    Input::Key(Key::Char(c))
}

#[test]
fn dragging_up_tips_the_quads_top_towards_the_eye_half_a_turn_a_window_height() {
    for scene in [SceneName::Quad, SceneName::Mirror, SceneName::Bumps] {
        let mut state = on(scene);
        let height = state.size().1 as f64;
        let action = apply(
            &mut state,
            Input::Drag {
                dx: 0.0,
                dy: -height / 6.0,
            },
        );
        assert_eq!(action, Action::Redraw);
        assert!(
            (quad(&state).tilt_deg - 30.0).abs() < 1e-4,
            "{}",
            quad(&state).tilt_deg
        );
        apply(
            &mut state,
            Input::Drag {
                dx: 0.0,
                dy: 10.0 * height,
            },
        );
        assert_eq!(quad(&state).tilt_deg, MAX_TILT, "held below 90 degrees");
        apply(
            &mut state,
            Input::Drag {
                dx: 0.0,
                dy: -10.0 * height,
            },
        );
        assert_eq!(quad(&state).tilt_deg, -MAX_TILT);
    }
}

#[test]
fn a_sideways_drag_does_not_redraw_the_quad() {
    let mut state = on(SceneName::Quad);
    let before = state.clone();
    assert_eq!(
        apply(&mut state, Input::Drag { dx: 40.0, dy: 0.0 }),
        Action::Nothing
    );
    assert_eq!(state, before);
}

#[test]
fn the_sky_follows_the_hand_and_yaw_wraps() {
    let mut state = on(SceneName::Skybox);
    let per_pixel = sky(&state).fov_deg / state.size().1 as f32;
    apply(
        &mut state,
        Input::Drag {
            dx: 100.0,
            dy: 50.0,
        },
    );
    assert!((sky(&state).yaw_deg - (30.0 - 100.0 * per_pixel)).abs() < 1e-3);
    assert!((sky(&state).pitch_deg - (20.0 - 50.0 * per_pixel)).abs() < 1e-3);
    for _ in 0..40 {
        apply(
            &mut state,
            Input::Drag {
                dx: 1000.0,
                dy: 0.0,
            },
        );
        assert!(sky(&state).yaw_deg > -180.0 && sky(&state).yaw_deg <= 180.0);
    }
    apply(&mut state, Input::Drag { dx: 0.0, dy: -1e6 });
    assert_eq!(sky(&state).pitch_deg, 90.0, "looking straight down at most");
}

#[test]
fn the_floor_pitches_with_the_hand() {
    let mut state = on(SceneName::Floor);
    apply(&mut state, Input::Drag { dx: 0.0, dy: 64.0 });
    assert!(floor(&state).pitch_deg < 20.0, "dragging down looks up");
    assert_eq!(
        quad(&state),
        quad(&State::default()),
        "other scenes untouched"
    );
}

#[test]
fn the_wheel_zooms_within_its_range() {
    let mut state = on(SceneName::Quad);
    apply(&mut state, Input::Scroll { lines: 2.0 });
    assert_eq!(quad(&state).fov_deg, 55.0);
    apply(&mut state, Input::Scroll { lines: 1e3 });
    assert_eq!(quad(&state).fov_deg, FOV_RANGE.0);
    apply(&mut state, Input::Scroll { lines: -1e3 });
    assert_eq!(quad(&state).fov_deg, FOV_RANGE.1);
    let mut sky = on(SceneName::Skybox);
    apply(&mut sky, key('+'));
    assert_eq!((self::sky(&sky).fov_deg, quad(&sky).fov_deg), (85.0, 60.0));
}

#[test]
fn scene_panel_shade_and_filter_keys() {
    let mut state = State::default();
    for (c, scene) in [
        ('2', SceneName::Floor),
        ('3', SceneName::Skybox),
        ('4', SceneName::Mirror),
        ('5', SceneName::Bumps),
        ('1', SceneName::Quad),
    ] {
        assert_eq!(apply(&mut state, key(c)), Action::Redraw);
        assert_eq!(state.scene, scene);
    }
    for (c, panel) in [
        ('a', Panel::Affine),
        ('c', Panel::Correct),
        ('b', Panel::Split),
        ('d', Panel::Difference),
    ] {
        apply(&mut state, key(c));
        assert_eq!(state.panel, panel);
    }
    apply(&mut state, Input::Key(Key::Space));
    assert_eq!(state.panel, Panel::Affine);
    apply(&mut state, Input::Key(Key::Space));
    assert_eq!(state.panel, Panel::Correct);

    apply(&mut state, key('t'));
    assert_eq!(state.shade(), Some(Shade::Uv));
    assert_eq!(
        state.filters(),
        &[Filter::Nearest],
        "the uv image is not filtered"
    );
    apply(&mut state, key('t'));
    assert_eq!(state.shade(), Some(Shade::Checker));

    let mut seen = Vec::new();
    for _ in 0..3 {
        apply(&mut state, key('f'));
        seen.push(state.filter());
    }
    assert_eq!(seen, [Filter::Bilinear, Filter::Mipmapped, Filter::Nearest]);
    apply(&mut state, key('f'));
    apply(&mut state, key('f'));
    assert_eq!(state.filter(), Filter::Mipmapped);
    apply(&mut state, key('3'));
    assert_eq!(
        state.filter(),
        Filter::Nearest,
        "a cube map is not mipmapped here"
    );
    apply(&mut state, key('f'));
    assert_eq!(state.filter(), Filter::Bilinear);

    let mut bumps = on(SceneName::Bumps);
    let mut shades = Vec::new();
    for _ in 0..4 {
        apply(&mut bumps, key('t'));
        shades.push(bumps.shade().expect("bumps is shaded"));
    }
    assert_eq!(
        shades,
        [Shade::Normal, Shade::Checker, Shade::Uv, Shade::Lit]
    );
}

#[test]
fn keys_that_belong_to_another_scene_do_nothing() {
    let mut state = on(SceneName::Quad);
    for c in ['m', 'g', 'z', '9'] {
        assert_eq!(apply(&mut state, key(c)), Action::Nothing, "{c}");
    }
    assert_eq!(apply(&mut on(SceneName::Skybox), key('t')), Action::Nothing);
}

#[test]
fn save_quit_help_and_reset() {
    let mut state = on(SceneName::Quad);
    assert_eq!(apply(&mut state, key('s')), Action::Save);
    assert_eq!(apply(&mut state, key('q')), Action::Quit);
    assert_eq!(apply(&mut state, Input::Key(Key::Escape)), Action::Quit);
    apply(&mut state, key('h'));
    assert!(state.help);
    apply(&mut state, Input::Key(Key::F1));
    assert!(!state.help);
    apply(&mut state, Input::Drag { dx: 0.0, dy: 99.0 });
    apply(&mut state, Input::Scroll { lines: 3.0 });
    apply(&mut state, key('r'));
    assert_eq!(state, on(SceneName::Quad));
}

#[test]
fn arrows_step_a_degree() {
    let mut state = on(SceneName::Quad);
    apply(&mut state, Input::Key(Key::Down));
    assert_eq!(quad(&state).tilt_deg, 61.0);
    let mut sky = on(SceneName::Skybox);
    apply(&mut sky, Input::Key(Key::Right));
    apply(&mut sky, Input::Key(Key::Up));
    let s = self::sky(&sky);
    assert_eq!((s.yaw_deg, s.pitch_deg), (29.0, 21.0));
}

#[test]
fn resizing_resizes_every_scene_and_ignores_a_minimised_window() {
    let mut state = State::default();
    assert_eq!(
        apply(
            &mut state,
            Input::Resize {
                width: 0,
                height: 300
            }
        ),
        Action::Nothing
    );
    apply(
        &mut state,
        Input::Resize {
            width: 640,
            height: 480,
        },
    );
    assert_eq!(state.size(), (640, 480));
    assert_eq!((floor(&state).width, sky(&state).height), (640, 480));
    apply(
        &mut state,
        Input::Resize {
            width: 100_000,
            height: 480,
        },
    );
    assert_eq!(state.size().0, command::MAX_SIZE);
    // A window too large for memory draws a smaller picture in its corner.
    apply(
        &mut state,
        Input::Resize {
            width: 8000,
            height: 8000,
        },
    );
    let (w, h) = state.size();
    let bytes = u64::from(w) * u64::from(h) * u64::from(viewer::cli::VIEW_BYTES_PER_PIXEL);
    assert!(w == h && w < 8000, "{w} x {h}");
    assert!(bytes + command::INPUT_BYTES <= command::MAX_REQUEST_BYTES);
}

#[test]
fn every_key_in_the_help_does_something() {
    let keys: Vec<(Input, SceneName)> = vec![
        (key('1'), SceneName::Floor),
        (key('2'), SceneName::Quad),
        (key('3'), SceneName::Quad),
        (key('4'), SceneName::Quad),
        (key('5'), SceneName::Quad),
        (Input::Key(Key::Space), SceneName::Quad),
        (key('a'), SceneName::Quad),
        (key('b'), SceneName::Quad),
        (key('c'), SceneName::Floor),
        (key('d'), SceneName::Quad),
        (key('t'), SceneName::Quad),
        (key('f'), SceneName::Quad),
        (key('m'), SceneName::Mirror),
        (key('g'), SceneName::Bumps),
        (key('o'), SceneName::Quad),
        (key('x'), SceneName::Quad),
        (key('r'), SceneName::Quad),
        (key('h'), SceneName::Quad),
        (Input::Key(Key::F1), SceneName::Quad),
        (key('+'), SceneName::Quad),
        (key('-'), SceneName::Quad),
        (Input::Key(Key::Left), SceneName::Skybox),
        (Input::Key(Key::Right), SceneName::Skybox),
        (Input::Key(Key::Up), SceneName::Quad),
        (Input::Key(Key::Down), SceneName::Quad),
    ];
    for (input, scene) in keys {
        let mut state = on(scene);
        if input == key('r') {
            quad_mut(&mut state).tilt_deg = 10.0;
        }
        if input == key('c') {
            state.panel = Panel::Affine;
        }
        assert_eq!(
            apply(&mut state, input),
            Action::Redraw,
            "{input:?} on {scene:?}"
        );
    }
    let listed: String = KEYS.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(" ");
    for name in [
        "drag",
        "wheel",
        "arrows",
        "1 2 3 4 5",
        "space",
        "a c b d",
        "t",
        "f",
        "m",
        "g",
        "r",
        "s",
        "h",
        "q",
    ] {
        assert!(listed.contains(name), "the help lists {name}");
    }
}

#[test]
fn window_keys_map_to_the_viewers_keys() {
    let ch = |s: &str| WinitKey::Character(SmolStr::new(s));
    assert_eq!(key_from_winit(&ch("a")), Some(Key::Char('a')));
    assert_eq!(
        key_from_winit(&ch("A")),
        Some(Key::Char('a')),
        "shift does not matter"
    );
    assert_eq!(key_from_winit(&ch(" ")), Some(Key::Space));
    assert_eq!(key_from_winit(&ch("ab")), None);
    assert_eq!(
        key_from_winit(&WinitKey::Named(NamedKey::Space)),
        Some(Key::Space)
    );
    assert_eq!(
        key_from_winit(&WinitKey::Named(NamedKey::Escape)),
        Some(Key::Escape)
    );
    assert_eq!(
        key_from_winit(&WinitKey::Named(NamedKey::ArrowUp)),
        Some(Key::Up)
    );
    assert_eq!(key_from_winit(&WinitKey::Named(NamedKey::Tab)), None);
    assert!(repeats(Key::Up) && repeats(Key::Char('+')));
    assert!(
        !repeats(Key::Char('s')) && !repeats(Key::Space),
        "holding S saves once"
    );
}

#[test]
fn the_wheel_in_lines_or_pixels() {
    assert_eq!(scroll_lines(MouseScrollDelta::LineDelta(0.0, 2.0)), 2.0);
    assert_eq!(
        scroll_lines(MouseScrollDelta::PixelDelta(PhysicalPosition::new(
            0.0, -80.0
        ))),
        -2.0
    );
}

#[test]
fn the_pointer_drags_only_with_the_button_held() {
    let mut p = Pointer::default();
    assert_eq!(p.moved(10.0, 10.0), None);
    assert_eq!(p.moved(20.0, 5.0), None, "no button: no drag");
    p.button(true);
    assert_eq!(p.moved(25.0, 12.0), Some(Input::Drag { dx: 5.0, dy: 7.0 }));
    assert_eq!(p.moved(25.0, 12.0), None, "no motion: no drag");
    p.left();
    assert_eq!(p.moved(300.0, 300.0), None, "back in the window: no jump");
    assert_eq!(
        p.moved(301.0, 300.0),
        Some(Input::Drag { dx: 1.0, dy: 0.0 })
    );
    p.button(false);
    assert_eq!(p.moved(310.0, 300.0), None);
}

/// `[` and `]`: the exposure of an HDR environment, a stop a press, in
/// the scenes that show one; the textures are loaded again (`Reload`).
#[test]
fn brackets_expose_the_environment() {
    let mut state = State {
        scene: SceneName::Skybox,
        ..State::default()
    };
    assert_eq!(
        apply(&mut state, Input::Key(Key::Char(']'))),
        Action::Reload
    );
    assert_eq!(
        apply(&mut state, Input::Key(Key::Char(']'))),
        Action::Reload
    );
    assert_eq!(
        apply(&mut state, Input::Key(Key::Char('['))),
        Action::Reload
    );
    assert_eq!(state.view().exposure, 1.0);
    assert!(
        state
            .viewer_args()
            .windows(2)
            .any(|w| w == ["--exposure", "1"])
    );
    let mut quad = State::default();
    assert_eq!(
        apply(&mut quad, Input::Key(Key::Char(']'))),
        Action::Nothing
    );
    assert_eq!(quad.view().exposure, 0.0);
}

/// A press and release without motion is a click where the pointer is;
/// one with motion between is a drag, not a click.
#[test]
fn a_click_is_a_press_and_release_in_place() {
    let mut p = Pointer::default();
    assert_eq!(p.moved(40.0, 30.0), None);
    assert_eq!(p.button(true), None);
    assert_eq!(p.button(false), Some((40.0, 30.0)), "clicked in place");
    assert_eq!(p.button(true), None);
    assert!(p.moved(45.0, 30.0).is_some(), "a drag");
    assert_eq!(p.button(false), None, "a drag is not a click");
    assert_eq!(p.button(false), None, "a release alone is not a click");
    // Window (x, y) with y down to the picture's (column, row from the bottom).
    assert_eq!(Pointer::pixel(10.7, 0.2, 768), Some((10, 767)));
    assert_eq!(Pointer::pixel(0.0, 767.9, 768), Some((0, 0)));
    assert_eq!(Pointer::pixel(-1.0, 5.0, 768), None);
    assert_eq!(Pointer::pixel(5.0, 768.0, 768), None);
}

/// Pinning: a click pins its pixel, `i` over the pinned pixel lets it
/// go, a pixel outside the picture changes nothing, a resize that leaves
/// the pixel outside lets it go; drags keep the same pixel pinned.
#[test]
fn pins_follow_clicks_and_stay_through_drags() {
    let mut state = State::default();
    let pin = |i, j, toggle| Input::Pin { i, j, toggle };
    assert_eq!(apply(&mut state, pin(600, 367, false)), Action::Redraw);
    assert_eq!(state.pinned, Some((600, 367)));
    assert_eq!(
        apply(&mut state, Input::Drag { dx: 0.0, dy: -50.0 }),
        Action::Redraw
    );
    assert_eq!(
        state.pinned,
        Some((600, 367)),
        "the same pixel after a drag"
    );
    assert_eq!(apply(&mut state, pin(600, 367, false)), Action::Nothing);
    assert_eq!(apply(&mut state, pin(5000, 3, false)), Action::Nothing);
    assert_eq!(state.pinned, Some((600, 367)));
    assert_eq!(apply(&mut state, pin(600, 367, true)), Action::Redraw);
    assert_eq!(state.pinned, None, "i over the pinned pixel lets it go");
    apply(&mut state, pin(900, 700, true));
    assert_eq!(state.pinned, Some((900, 700)), "i over another pins it");
    apply(
        &mut state,
        Input::Resize {
            width: 800,
            height: 600,
        },
    );
    assert_eq!(state.pinned, None, "outside the smaller picture");
    assert_eq!(apply(&mut state, Input::Key(Key::Copy)), Action::Copy);
}

/// Ctrl+C copies (and is not also `c`, the correct panel); Ctrl with any
/// other key means nothing.
#[test]
fn ctrl_c_copies() {
    let ch = |s: &str| WinitKey::Character(SmolStr::new(s));
    assert_eq!(key_with_ctrl(&ch("c")), Some(Key::Copy));
    assert_eq!(key_with_ctrl(&ch("C")), Some(Key::Copy));
    assert_eq!(key_with_ctrl(&ch("a")), None);
    assert_eq!(key_with_ctrl(&WinitKey::Named(NamedKey::Space)), None);
}

#[test]
fn o_draws_by_opengl_and_x_shows_where_it_differs() {
    use viewer::state::DrawnBy;
    let mut state = on(SceneName::Quad);
    assert_eq!(state.drawn_by, DrawnBy::Cpu);
    assert_eq!(apply(&mut state, key('o')), Action::Redraw);
    assert_eq!(state.drawn_by, DrawnBy::OpenGl);
    assert_eq!(apply(&mut state, key('x')), Action::Redraw);
    assert_eq!(state.drawn_by, DrawnBy::Apart);
    assert_eq!(apply(&mut state, key('o')), Action::Redraw);
    assert_eq!(state.drawn_by, DrawnBy::Cpu);
    assert_eq!(apply(&mut state, key('x')), Action::Redraw);
    assert_eq!(apply(&mut state, key('x')), Action::Redraw);
    assert_eq!(state.drawn_by, DrawnBy::Cpu);
}

#[test]
fn i_pins_the_pixel_under_the_pointer_and_other_keys_are_themselves() {
    use viewer::input::pressed;
    assert_eq!(
        pressed(Key::Char('i'), Some((3, 4))),
        Some(Input::Pin {
            i: 3,
            j: 4,
            toggle: true
        })
    );
    assert_eq!(pressed(Key::Char('i'), None), None, "away from the picture");
    assert_eq!(
        pressed(Key::Char('t'), None),
        Some(Input::Key(Key::Char('t')))
    );
    let mut state = State::default();
    for _ in 0..2 {
        if let Some(input) = pressed(Key::Char('i'), Some((10, 20))) {
            apply(&mut state, input);
        }
    }
    assert_eq!(state.pinned, None, "i twice over one pixel lets it go");
}
