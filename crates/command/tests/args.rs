//! `command::args` is the inverse of `command::parse`: every view the
//! command line makes is made again from its flags written out, and a
//! view moved live (turned, zoomed, reset, reshaded) is one the command
//! line takes back.

use command::{args, parse};
use proptest::prelude::*;
use scenes::{Memory, Offer, SceneName, View};

/// An offer of every scene, as the viewer's.
const ALL: Offer = Offer {
    binary: "all",
    about: "",
    scenes: &SceneName::ALL,
    memory: Memory {
        panel: 1,
        figure: 1,
    },
    inspects: false,
};

fn view(flags: &[String]) -> View {
    match parse(&ALL, flags) {
        Ok(request) => request.view,
        Err(e) => panic!("{flags:?}: {e}"),
    }
}

/// The flags a student may give each scene, each with values in range.
fn flags() -> impl Strategy<Value = Vec<String>> {
    let scene = prop::sample::select(SceneName::ALL.to_vec());
    (
        scene,
        1u32..2000,
        1u32..2000,
        -89.9f32..89.9,
        0.01f32..179.0,
        0.1f32..50.0,
        1u32..64,
        -90f32..90.0,
        -3600f32..3600.0,
        0.01f32..10.0,
        -20f32..20.0,
        any::<[bool; 4]>(),
    )
        .prop_map(
            |(scene, w, h, tilt, fov, distance, checks, pitch, yaw, eta, exposure, pick)| {
                let mut f: Vec<String> = vec!["--scene".into(), scene.name().into()];
                let mut flag = |n: &str, v: String| f.extend([format!("--{n}"), v]);
                flag("width", w.to_string());
                flag("height", h.to_string());
                flag("fov", fov.to_string());
                match scene {
                    SceneName::Quad | SceneName::Mirror | SceneName::Bumps => {
                        flag("tilt", tilt.to_string());
                        flag("distance", distance.to_string());
                    }
                    SceneName::Floor => flag("pitch", pitch.to_string()),
                    SceneName::Skybox => {
                        flag("pitch", pitch.to_string());
                        flag("yaw", yaw.to_string());
                    }
                }
                if matches!(scene, SceneName::Quad | SceneName::Floor | SceneName::Bumps) {
                    flag("checks", checks.to_string());
                }
                match scene {
                    SceneName::Quad | SceneName::Floor if pick[0] => flag("shade", "uv".into()),
                    SceneName::Quad | SceneName::Floor if pick[1] => {
                        flag("texture", "a picture.png".into())
                    }
                    SceneName::Mirror => {
                        flag("eta", eta.to_string());
                        flag("material", if pick[0] { "glass" } else { "mirror" }.into());
                    }
                    SceneName::Bumps => {
                        flag("convention", if pick[0] { "dx" } else { "gl" }.into());
                        flag("shade", if pick[1] { "normal" } else { "lit" }.into());
                        if pick[2] {
                            flag("normal-map", "bumps/n.png".into());
                        }
                    }
                    _ => {}
                }
                if matches!(scene, SceneName::Skybox | SceneName::Mirror) {
                    flag("exposure", exposure.to_string());
                    if pick[3] {
                        flag("cubemap", "probes/St Peter's".into());
                    }
                }
                f
            },
        )
}

proptest! {
    #[test]
    fn a_views_flags_parse_back_to_the_view(flags in flags()) {
        let v = view(&flags);
        prop_assert_eq!(view(&args(&v)), v);
    }

    #[test]
    fn a_view_moved_live_is_one_the_command_line_takes(
        flags in flags(),
        turns in prop::collection::vec((-400f32..400.0, -400f32..400.0, -200f32..200.0), 0..6),
        reset in any::<bool>(),
        shades in 0usize..5,
    ) {
        let mut v = view(&flags);
        for (right, down, zoom) in turns {
            v.turn(right, down);
            v.set_fov_deg(v.fov_deg() + zoom);
        }
        if reset {
            v.reset_camera();
        }
        for _ in 0..shades {
            v.next_shade();
        }
        v.toggle_material();
        v.toggle_convention();
        let back = parse(&ALL, args(&v)).map(|r| r.view).map_err(|e| e.to_string());
        // The uv shading shows no texture, so its flags name none.
        if v.shade == scenes::Shade::Uv {
            v.texture = None;
        }
        prop_assert_eq!(back, Ok(v.clone()), "{:?}", args(&v));
    }
}

#[test]
fn the_defaults_write_every_flag_that_applies() {
    let quad = view(&[]);
    assert_eq!(
        args(&quad).join(" "),
        "--scene quad --width 512 --height 512 --tilt 60 --distance 3 --fov 60 --checks 8 --shade checker"
    );
    let sky = view(&["--scene".into(), "skybox".into()]);
    assert_eq!(
        args(&sky).join(" "),
        "--scene skybox --width 512 --height 512 --yaw 30 --pitch 20 --fov 90"
    );
}
