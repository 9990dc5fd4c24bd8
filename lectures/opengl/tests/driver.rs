//! The CPU pipeline held to the driver: every canonical panel drawn by
//! OpenGL and by the CPU, compared under the rules of the crate's notes.
//! Without OpenGL these tests say so in one line and pass; under CI
//! (`CI=true`) they fail.

use canvas::{Picture, UvBuffer};
use glam::DVec2;
use opengl::against::apart;
use scenes::{
    Comparison, Convention, Floor, GLASS_ETA, Interpolation, Material, Quad, SceneRequest, Shade,
    Skybox, View,
};

/// The renderer, or `None` after one line saying why the test is skipped
/// (a failure under CI, where `.ci/run` installs Mesa).
fn renderer() -> Option<String> {
    match opengl::draw::renderer() {
        Ok(r) => Some(r),
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("CI must have OpenGL: {e}")
        }
        Err(e) => {
            eprintln!("skipped: {e}");
            None
        }
    }
}

/// Rule 2 of the notes: `t` (a texture coordinate times the texels along
/// its axis) within `1e-3` texel of a boundary between two texels, where
/// f32 rounding in either pipeline may pick either texel.
fn near_a_texel_boundary(t: f32) -> bool {
    (t - t.round()).abs() < 1e-3
}

/// Rule 1: the pixel centre within `1e-3` pixel of an edge of one of
/// `scene`'s triangles (unclipped, in window coordinates), where the two
/// pipelines' rounding may cover it or not.
fn near_an_edge(scene: &scenes::Scene, (i, j): (u32, u32)) -> bool {
    let c = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
    let pm = scene.clip_from_object().as_dmat4();
    let window = |k: usize| {
        let clip = pm * scene.positions[k].as_dvec3().extend(1.0);
        scene.viewport.window(clip.truncate() / clip.w).truncate()
    };
    scene.triangles.iter().any(|t| {
        (0..3).any(|e| {
            let (a, b) = (window(t[e]), window(t[(e + 1) % 3]));
            let d = (b - a).perp_dot(c - a).abs() / (b - a).length();
            d < 1e-3
        })
    })
}

/// Holds a quad or floor panel drawn by GL to the CPU's: equal but at
/// pixels rule 1 or 2 explains, `texels` along each axis.
fn holds_uv_panel(view: &View, mode: Interpolation, texels: (u32, u32)) -> usize {
    let gl = opengl::COMPARISON.panel(view, mode).unwrap();
    let cpu = opengl::cpu(view.scene.name()).panel(view, mode).unwrap();
    let (a, _) = apart(&gl, &cpu, canvas::BACKGROUND.map(u16::from)).unwrap();
    let scene = scenes::comparison::uv_scene(view).unwrap();
    let uv: UvBuffer = pipeline::demo::render(&scene, mode).unwrap();
    let (w, h) = gl.dimensions();
    let mut explained = 0;
    for j in 0..h {
        for i in 0..w {
            if gl.channels(i, j) == cpu.channels(i, j) {
                continue;
            }
            let at_boundary = uv.get(i, j).is_some_and(|t| {
                near_a_texel_boundary(t.x * texels.0 as f32)
                    || near_a_texel_boundary(t.y * texels.1 as f32)
            });
            assert!(
                at_boundary || near_an_edge(&scene, (i, j)),
                "{:?} {mode:?}: pixel ({i}, {j}) is {:?} by GL, {:?} by the CPU, far from any edge and texel boundary",
                view.scene.name(),
                gl.channels(i, j),
                cpu.channels(i, j)
            );
            explained += 1;
        }
    }
    assert_eq!(explained, a.differ as usize);
    explained
}

#[test]
fn the_quad_and_the_floor_are_the_cpu_pipelines() {
    if renderer().is_none() {
        return;
    }
    let quad = View::of(SceneRequest::Quad(Quad::default()));
    let near = View::of(SceneRequest::Quad(Quad {
        distance: 1.2,
        ..Quad::default()
    }));
    let floor = View::of(SceneRequest::Floor(Floor::default()));
    let mut counts = Vec::new();
    for mode in Interpolation::BOTH {
        counts.push(holds_uv_panel(&quad, mode, (8, 8)));
    }
    // Clipped at the sides, and through the near plane: smooth only (the
    // noperspective panels are the departure below, and the floor's is
    // not canonical).
    counts.push(holds_uv_panel(&near, Interpolation::Smooth, (8, 8)));
    counts.push(holds_uv_panel(&floor, Interpolation::Smooth, (100, 100)));
    eprintln!("pixels explained by the rules: {counts:?}");
}

/// A photograph-like texture (every texel its own colour) on the quad.
#[test]
fn a_texture_is_fetched_as_the_cpu_fetches_it() {
    if renderer().is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("opengl-texture-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("t.png");
    let (w, h) = (37u32, 23u32);
    image::RgbImage::from_fn(w, h, |x, y| {
        image::Rgb([(x * 7) as u8, (y * 11) as u8, ((x + y) * 5) as u8])
    })
    .save(&path)
    .unwrap();
    let view = View {
        texture: Some(path),
        ..View::of(SceneRequest::Quad(Quad::default()))
    };
    for mode in Interpolation::BOTH {
        holds_uv_panel(&view, mode, (w, h));
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// The 16-bit uv panels: every channel within one code, where the
/// driver's float-to-unorm conversion may round the other way (GL 4.5
/// section 2.3.5.2 prefers, but does not require, rounding to nearest).
#[test]
fn the_uv_panels_agree_within_one_code() {
    if renderer().is_none() {
        return;
    }
    for scene in [
        SceneRequest::Quad(Quad::default()),
        SceneRequest::Floor(Floor::default()),
    ] {
        let view = View::of(scene).shaded(Shade::Uv);
        let modes: &[Interpolation] = match view.scene {
            SceneRequest::Floor(_) => &[Interpolation::Smooth],
            _ => &Interpolation::BOTH,
        };
        for &mode in modes {
            let gl = opengl::COMPARISON.panel(&view, mode).unwrap();
            let cpu = opengl::cpu(view.scene.name()).panel(&view, mode).unwrap();
            let (a, _) = apart(&gl, &cpu, canvas::UV_BACKGROUND).unwrap();
            assert_eq!(a.coverage, 0, "{:?} {mode:?}", view.scene.name());
            assert!(a.most <= 1, "{:?} {mode:?}: {a:?}", view.scene.name());
        }
    }
}

/// The skybox, the mirror, glass and the normal map: measured equal, pixel
/// for pixel, on Mesa 22.3.6's llvmpipe (their lookups are far from ties
/// at these sizes); a difference here is a finding to study, not noise.
#[test]
fn the_cube_map_and_normal_map_scenes_are_the_cpu_pipelines() {
    if renderer().is_none() {
        return;
    }
    let quad = Quad::default();
    let views = [
        (
            View::of(SceneRequest::Skybox(Skybox::default(), None)),
            false,
        ),
        (
            View::of(SceneRequest::Mirror(
                quad,
                Material::Mirror,
                GLASS_ETA,
                None,
            )),
            true,
        ),
        (
            View::of(SceneRequest::Mirror(quad, Material::Glass, GLASS_ETA, None)),
            true,
        ),
        (
            View::of(SceneRequest::Bumps(quad, None, Convention::Gl)),
            true,
        ),
        (
            View::of(SceneRequest::Bumps(quad, None, Convention::Gl)).shaded(Shade::Normal),
            true,
        ),
        (
            View::of(SceneRequest::Bumps(quad, None, Convention::Dx)).shaded(Shade::Normal),
            true,
        ),
    ];
    for (view, both) in views {
        let modes: &[Interpolation] = if both {
            &Interpolation::BOTH
        } else {
            &[Interpolation::Smooth]
        };
        for &mode in modes {
            let gl = opengl::COMPARISON.panel(&view, mode).unwrap();
            let cpu = opengl::cpu(view.scene.name()).panel(&view, mode).unwrap();
            let (a, _) = apart(&gl, &cpu, canvas::BACKGROUND.map(u16::from)).unwrap();
            assert_eq!(
                a.differ,
                0,
                "{:?} {:?} {mode:?}: {a:?}",
                view.scene.name(),
                view.shade
            );
        }
    }
}

/// Where llvmpipe departs from the specification: a `noperspective`
/// varying at a vertex that clipping makes. GL 4.5 core, section 13.5.1
/// ("Clipping Shader Outputs"), adjusts the clip parameter `t` so that
/// such a varying stays linear in window coordinates: clipping a triangle
/// that lies in front of the eye must not change its noperspective
/// picture. The quad at distance 1.2 overhangs the window's sides; its
/// noperspective panel without clipping (the `affine` crate, which never
/// clips) is the specification's picture. The CPU pipeline, which clips,
/// draws it bit for bit; llvmpipe, which clips too, bends it at the
/// vertices it makes. Its smooth panel is the CPU's (the test above).
#[test]
fn llvmpipe_bends_noperspective_varyings_at_the_vertices_clipping_makes() {
    if renderer().is_none() {
        return;
    }
    let quad = Quad {
        distance: 1.2,
        ..Quad::default()
    };
    let view = View::of(SceneRequest::Quad(quad));
    let spec = Picture::from(&canvas::shade_checker(
        &affine::demo::render(&quad.scene(), Interpolation::NoPerspective).unwrap(),
        quad.checks,
    ));
    let cpu = pipeline::demo::COMPARISON
        .panel(&view, Interpolation::NoPerspective)
        .unwrap();
    let gl = opengl::COMPARISON
        .panel(&view, Interpolation::NoPerspective)
        .unwrap();
    let background = canvas::BACKGROUND.map(u16::from);
    let (cpu_apart, _) = apart(&cpu, &spec, background).unwrap();
    let (gl_apart, _) = apart(&gl, &spec, background).unwrap();
    assert_eq!(
        cpu_apart.differ, 0,
        "the CPU pipeline keeps the window-linear picture"
    );
    assert_eq!(gl_apart.coverage, 0);
    assert!(
        gl_apart.differ > gl_apart.pixels / 20,
        "llvmpipe kept it too: {gl_apart:?} (the departure is gone: say so in the notes)"
    );
    eprintln!("llvmpipe's noperspective quad at distance 1.2: {gl_apart:?}");
}

/// The binary, as a student runs it: it writes raw panels of any size
/// (16-bit for uv), refuses bad flags in one line, and without OpenGL says
/// what to install, writing nothing.
#[test]
fn the_binary_draws_refuses_and_says_what_is_missing() {
    let binary = std::path::Path::new(env!("CARGO_BIN_EXE_opengl"));
    command::check::assert_refuses(
        binary,
        &[
            &["--scene", "nowhere"],
            &["--width", "-3"],
            &["--panel", "sideways"],
            &["--tilt", "90"],
            &["--checks", "0"],
        ],
    );
    let dir = command::check::scratch("opengl-missing");
    let out = dir.join("x.png");
    let r = std::process::Command::new(binary)
        .args(["--out", out.to_str().unwrap()])
        .env("OPENGL_LIBEGL", "/no/such/libEGL.so.1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("apt-get install libegl1"), "{stderr}");
    assert!(!out.exists());
    if renderer().is_none() {
        return;
    }
    command::check::assert_writes_raw_panel(
        binary,
        &["--scene", "floor", "--panel", "correct"],
        false,
    );
    command::check::assert_writes_raw_panel(binary, &["--panel", "affine", "--shade", "uv"], true);
    command::check::assert_writes_raw_panel(
        binary,
        &["--scene", "skybox", "--panel", "correct"],
        false,
    );
}

/// The viewer's three filters on the quad and the floor, the checkerboard
/// as the viewer makes it (a power-of-two texture of 8 texels a square,
/// with its mipmap), uploaded as its 8-bit levels: nearest equal but at
/// ties; bilinear within one code and trilinear within six (rule 5: the
/// driver blends 8-bit texels with its own fixed-point weights, and picks
/// its mipmap level from its own derivatives); the counts printed.
#[test]
fn the_viewer_s_filters_agree_within_the_stated_codes() {
    if renderer().is_none() {
        return;
    }
    use scenes::Filter;
    let views = [
        (
            View::of(SceneRequest::Quad(Quad::default())),
            canvas::Mipmap::checkerboard(64, 8),
        ),
        (
            View::of(SceneRequest::Floor(Floor::default())),
            canvas::Mipmap::checkerboard(1024, 100),
        ),
    ];
    for (view, mipmap) in &views {
        for filter in [Filter::Nearest, Filter::Bilinear, Filter::Mipmapped] {
            let mode = Interpolation::Smooth;
            let gl = opengl::draw::filtered_panel(view, mode, mipmap, filter).unwrap();
            let cpu = opengl::draw::cpu_filtered_panel(view, mode, mipmap, filter).unwrap();
            let (a, _) = apart(&gl, &cpu, canvas::BACKGROUND.map(u16::from)).unwrap();
            eprintln!("{:?} {filter:?}: {a:?}", view.scene.name());
            let (codes, share) = match filter {
                Filter::Nearest => (0, 0),
                Filter::Bilinear => (1, 20),
                Filter::Mipmapped => (6, 10),
            };
            assert_eq!(a.coverage, 0, "{filter:?}");
            // Nearest: rule 2's ties alone (the floor's two).
            if filter == Filter::Nearest {
                assert!(a.differ <= 2, "{:?} {filter:?}: {a:?}", view.scene.name());
            } else {
                assert!(a.most <= codes, "{:?} {filter:?}: {a:?}", view.scene.name());
                // And at most one pixel in `share` off at all.
                assert!(
                    a.differ <= a.pixels / share,
                    "{:?} {filter:?}: {a:?}",
                    view.scene.name()
                );
            }
        }
    }
}

/// The viewer's bilinear filter on a cube map: GL's `GL_LINEAR` with
/// seamless cube maps against the CPU's `CubeMap::sample_bilinear`,
/// within rule 5's one code.
#[test]
fn a_cube_map_read_bilinear_agrees_within_a_code() {
    if renderer().is_none() {
        return;
    }
    let sky = Skybox::default();
    let map = cubemap::demo::map_for(None).unwrap();
    let view = View::of(SceneRequest::Skybox(sky, None));
    let mode = Interpolation::Smooth;
    let prepared = opengl::draw::prepare(&view)
        .unwrap()
        .with_cube_filter(scenes::Filter::Bilinear);
    let gl = opengl::draw::panel(prepared, mode).unwrap();
    let cpu = Picture::from(&cubemap::demo::render_with(
        &sky,
        &map,
        mode,
        cubemap::CubeMap::sample_bilinear,
    ));
    let (a, _) = apart(&gl, &cpu, canvas::BACKGROUND.map(u16::from)).unwrap();
    eprintln!("skybox bilinear: {a:?}");
    assert_eq!(a.coverage, 0);
    assert!(a.differ <= a.pixels / 20, "{a:?}");
    // Off by more than a code only where the ray meets the cube within
    // two texels of an edge between faces: there both read the next face,
    // each by its own rule for the texels past the edge.
    let world_from_clip = cubemap::demo::clip_from_world(&sky).inverse();
    let texel = 2.0 / map.size() as f64;
    for j in 0..sky.height {
        for i in 0..sky.width {
            let (p, q) = (gl.channels(i, j).unwrap(), cpu.channels(i, j).unwrap());
            if (0..3).all(|c| p[c].abs_diff(q[c]) <= 1) {
                continue;
            }
            let ndc = scenes::Viewport {
                width: sky.width,
                height: sky.height,
            }
            .ndc(DVec2::new(i as f64 + 0.5, j as f64 + 0.5));
            let far = world_from_clip * glam::DVec4::new(ndc.x, ndc.y, 1.0, 1.0);
            let d = (far.truncate() / far.w).abs();
            let mut m = [d.x, d.y, d.z];
            m.sort_by(f64::total_cmp);
            // On the face of the largest component, the next one is within
            // two texels of that face's edge.
            assert!(
                m[2] - m[1] < 2.0 * texel * m[2],
                "pixel ({i}, {j}): {p:?} vs {q:?}, far from a seam"
            );
        }
    }
}
