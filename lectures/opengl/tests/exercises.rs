//! The shader exercises, each judged alone: the student's GLSL (under
//! `exercise/`, read when judged) drawn by OpenGL on a few views beside the
//! reference shader's pictures. Equal (but at ties, below) passes; a
//! wrong picture is named after a classic mistake only when it is that
//! mistake's picture on every view; a compile error is the driver's first
//! message, cut to the student's file and line.
//!
//! `cargo test -p opengl --features exercise --test exercises` judges the
//! student's files; without the feature the same tests judge the reference
//! shaders, and one test per mistake checks that the judge names it.

use opengl::shaders::{self, Shader};
use scenes::{Convention, GLASS_ETA, Interpolation, Material, Quad, SceneRequest, Shade, View};

/// At most this share of a view's pixels may differ for two pictures to
/// count as the same: a student's correct formula (`reflect(-w, n)` for
/// `2 (w . n) n - w`, say) rounds differently in f32, and a pixel whose
/// texel coordinate lies at a tie between two texels may then read the
/// other one. Measured on llvmpipe: exercise 1's by-hand interpolation
/// gives smooth's checkerboard, and `reflect(-w, n)` the mirror of
/// `2 (w . n) n - w`, with not one pixel apart on any view here; one in
/// 2000 is the margin left for other correct formulations.
const TIES: u32 = 2000;

/// A classic mistake: its name, why it is wrong, and its shaders (the
/// mistaken answer itself), `None` for the reference's own stage.
struct Mistake {
    name: &'static str,
    why: &'static str,
    vertex: Option<Shader>,
    fragment: Option<Shader>,
}

/// One exercise's task: the reference's two shaders, which of them are the
/// student's files, the views it is drawn on, and the mistakes it knows.
struct Task {
    number: usize,
    vertex: Shader,
    fragment: Shader,
    student: (Option<&'static str>, Option<&'static str>),
    views: Vec<View>,
    mistakes: Vec<Mistake>,
}

fn shader(file: &'static str, text: &'static str) -> Shader {
    Shader {
        file: file.to_string(),
        text: text.to_string(),
    }
}

macro_rules! mistake {
    ($file:literal) => {
        Some(shader(
            $file,
            include_str!(concat!("../shaders/mistakes/", $file)),
        ))
    };
}

fn quad(tilt_deg: f32, checks: u32) -> Quad {
    Quad {
        tilt_deg,
        checks,
        ..Quad::default()
    }
}

fn task(number: usize) -> Task {
    let bumps = Quad {
        tilt_deg: 40.0,
        distance: 1.9,
        checks: 4,
        ..Quad::default()
    };
    match number {
        1 => Task {
            number,
            vertex: shaders::PERSPECTIVE_VERT.into(),
            fragment: shaders::PERSPECTIVE_FRAG.into(),
            student: (
                Some("exercise/1-perspective.vert"),
                Some("exercise/1-perspective.frag"),
            ),
            views: [quad(60.0, 8), quad(75.0, 16), quad(30.0, 4)]
                .map(|q| View::of(SceneRequest::Quad(q)))
                .to_vec(),
            mistakes: vec![
                Mistake {
                    name: "the texture coordinates passed as they are",
                    why: "blended in the window without the divide by w, they are affine in the window: the bent picture of slides 7-9; pass aTexCoord / w and 1 / w",
                    vertex: mistake!("affine-uv.vert"),
                    fragment: None,
                },
                Mistake {
                    name: "the divide left out",
                    why: "vUvOverW is v/w, not v: divide it by the interpolated 1/w (slide 29)",
                    vertex: None,
                    fragment: mistake!("no-divide.frag"),
                },
            ],
        },
        2 => Task {
            number,
            vertex: shaders::UV_VERT.into(),
            fragment: shaders::NORMAL_MAP_FRAG.into(),
            student: (None, Some("exercise/2-normal-map.frag")),
            views: vec![
                View::of(SceneRequest::Bumps(bumps, None, Convention::Gl)),
                View::of(SceneRequest::Bumps(bumps, None, Convention::Dx)),
                View::of(SceneRequest::Bumps(bumps, None, Convention::Gl)).shaded(Shade::Normal),
            ],
            mistakes: vec![
                Mistake {
                    name: "2 c - 1 left out",
                    why: "a channel stores n / 2 + 0.5 in [0, 1]: the normal is 2 c - 1, or every normal tips towards +x +y +z and the relief goes dim and flat (slide 33)",
                    vertex: None,
                    fragment: mistake!("no-2c-minus-1.frag"),
                },
                Mistake {
                    name: "green read in the other convention",
                    why: "an OpenGL map stores +y in green, a DirectX map -y: negate n_t.y when uDirectX is set, and only then (slide 33)",
                    vertex: None,
                    fragment: mistake!("green-flipped.frag"),
                },
            ],
        },
        3 | 4 => {
            let glass = number == 4;
            let material = if glass {
                Material::Glass
            } else {
                Material::Mirror
            };
            Task {
                number,
                vertex: shaders::POSITION_VERT.into(),
                fragment: if glass {
                    shaders::GLASS_FRAG.into()
                } else {
                    shaders::MIRROR_FRAG.into()
                },
                student: (
                    None,
                    Some(if glass {
                        "exercise/4-glass.frag"
                    } else {
                        "exercise/3-mirror.frag"
                    }),
                ),
                views: [quad(60.0, 8), quad(30.0, 8)]
                    .map(|q| View::of(SceneRequest::Mirror(q, material, GLASS_ETA, None)))
                    .to_vec(),
                mistakes: if glass {
                    vec![Mistake {
                        name: "eta inverted",
                        why: "refract's eta is n1 / n2, the medium the ray leaves over the one it enters: air into glass is 1 / 1.5 (uEta), not 1.5 (slide 43)",
                        vertex: None,
                        fragment: mistake!("eta-inverted.frag"),
                    }]
                } else {
                    vec![Mistake {
                        name: "the bounce pointing the wrong way",
                        why: "B(w) = 2 (w . n) n - w with w = normalize(-q) towards the eye; GLSL's reflect(I, N) = I - 2 (N . I) N wants the incident direction I = -w, and reflect(w, n) is -B(w) (slides 34, 41)",
                        vertex: None,
                        fragment: mistake!("reflect-sign.frag"),
                    }]
                },
            }
        }
        _ => unreachable!("four exercises"),
    }
}

/// The renderer, or `None` after one line saying why the test is skipped
/// (outside exercise mode and outside CI).
fn opengl_here() -> Result<bool, String> {
    match opengl::draw::renderer() {
        Ok(_) => Ok(true),
        Err(e) if cfg!(feature = "exercise") || std::env::var("CI").is_ok_and(|v| v == "true") => {
            Err(e.to_string())
        }
        Err(e) => {
            eprintln!("skipped: {e}");
            Ok(false)
        }
    }
}

/// The student's file at `path` (under the crate), read now.
fn student_file(path: &str) -> Result<Shader, String> {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    match std::fs::metadata(&full) {
        Ok(m) if m.is_file() && m.len() < 1 << 20 => {}
        Ok(_) => {
            return Err(format!(
                "{path}: not a regular file under 1 MB (the student file must be one)"
            ));
        }
        Err(e) => return Err(format!("{path}: {e}")),
    }
    let text = std::fs::read_to_string(&full).map_err(|e| format!("{path}: {e}"))?;
    let file = path.rsplit('/').next().unwrap_or(path).to_string();
    Ok(Shader { file, text })
}

/// The first `#error not written: ...` line of a shader, if it has one.
fn not_written(shader: &Shader) -> Option<String> {
    shader.text.lines().find_map(|l| {
        l.trim()
            .strip_prefix("#error not written: ")
            .map(|rest| format!("not written: {rest}"))
    })
}

/// Pictures of `vertex` and `fragment` on every view of `task`.
fn pictures(
    task: &Task,
    vertex: &Shader,
    fragment: &Shader,
) -> Result<Vec<canvas::Picture>, String> {
    task.views
        .iter()
        .map(|view| {
            let prepared = opengl::draw::prepare(view).map_err(|e| e.to_string())?;
            opengl::draw::panel(
                prepared.with_shaders(vertex.clone(), fragment.clone()),
                Interpolation::Smooth,
            )
            .map_err(|e| e.to_string())
        })
        .collect()
}

/// Pixels of `a` and `b` that differ.
fn differ(a: &canvas::Picture, b: &canvas::Picture) -> (u32, u32, Option<(u32, u32)>) {
    let (w, h) = a.dimensions();
    let mut first = None;
    let mut n = 0;
    for j in 0..h {
        for i in 0..w {
            if a.channels(i, j) != b.channels(i, j) {
                n += 1;
                first.get_or_insert((i, j));
            }
        }
    }
    (n, w * h, first)
}

fn same(a: &canvas::Picture, b: &canvas::Picture) -> bool {
    let (n, all, _) = differ(a, b);
    n <= all / TIES
}

fn describe(view: &View) -> String {
    match &view.scene {
        SceneRequest::Quad(q) => format!("the quad at tilt {}, {} checks", q.tilt_deg, q.checks),
        SceneRequest::Bumps(q, _, c) => format!(
            "the bumps at tilt {}, {} map, --shade {}",
            q.tilt_deg,
            match c {
                Convention::Gl => "an OpenGL",
                Convention::Dx => "a DirectX",
            },
            view.shade.name()
        ),
        SceneRequest::Mirror(q, m, ..) => format!("the {} at tilt {}", m.name(), q.tilt_deg),
        other => other.name().name().to_string(),
    }
}

/// The judgement of `vertex` and `fragment` as task's answer: `Ok` when
/// their pictures are the reference's, else the report.
fn judge(task: &Task, vertex: &Shader, fragment: &Shader) -> Result<(), String> {
    for shader in [vertex, fragment] {
        if let Some(line) = not_written(shader) {
            return Err(line);
        }
    }
    let theirs = pictures(task, vertex, fragment)?;
    let reference = pictures(task, &task.vertex, &task.fragment)?;
    let Some(k) = (0..theirs.len()).find(|&k| !same(&theirs[k], &reference[k])) else {
        return Ok(());
    };
    let (n, all, first) = differ(&theirs[k], &reference[k]);
    let mut report = format!(
        "exercise {}: wrong: on {}, {n} of {all} pixels differ from the reference's picture",
        task.number,
        describe(&task.views[k])
    );
    if let Some((i, j)) = first {
        report += &format!(
            " (the first at pixel ({i}, {j}): yours {:?}, the reference's {:?})",
            theirs[k].channels(i, j).unwrap_or_default(),
            reference[k].channels(i, j).unwrap_or_default()
        );
    }
    for m in &task.mistakes {
        let (mv, mf) = (
            m.vertex.as_ref().unwrap_or(&task.vertex),
            m.fragment.as_ref().unwrap_or(&task.fragment),
        );
        let model = pictures(task, mv, mf)?;
        let is_it = theirs.iter().zip(&model).all(|(a, b)| same(a, b));
        let differs = model.iter().zip(&reference).any(|(a, b)| !same(a, b));
        if is_it && differs {
            return Err(format!(
                "{report}.\nIt is the picture of a classic mistake, {}: {}.",
                m.name, m.why
            ));
        }
    }
    Err(format!(
        "{report}.\nIt is none of the mistakes this exercise knows; `cargo run -p ch15 -- hint opengl {}` gives a hint.",
        task.number
    ))
}

/// A judgement's report, printed by the test harness as it is (its
/// `Debug` is the text): what `cargo run -p ch15 -- exercises` reads.
struct Report(String);

impl std::fmt::Debug for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Judges exercise `number`: the student's files in exercise mode, the
/// reference's otherwise.
fn judge_exercise(number: usize) -> Result<(), Report> {
    let ex = &opengl::EXERCISES[number - 1];
    assert_eq!(ex.test_name(), format!("exercise_{number}_{}", ex.function));
    match opengl_here() {
        Ok(true) => {}
        Ok(false) => return Ok(()),
        Err(e) => return Err(Report(format!("exercise {number}: {e}"))),
    }
    let task = task(number);
    let (vertex, fragment) = if cfg!(feature = "exercise") {
        let read = |path: Option<&str>, reference: &Shader| match path {
            Some(p) => student_file(p),
            None => Ok(reference.clone()),
        };
        match (
            read(task.student.0, &task.vertex),
            read(task.student.1, &task.fragment),
        ) {
            (Ok(v), Ok(f)) => (v, f),
            (Err(e), _) | (_, Err(e)) => return Err(Report(e)),
        }
    } else {
        (task.vertex.clone(), task.fragment.clone())
    };
    judge(&task, &vertex, &fragment).map_err(Report)
}

#[test]
fn exercise_1_perspective_by_hand() -> Result<(), Report> {
    judge_exercise(1)
}

#[test]
fn exercise_2_normal_map() -> Result<(), Report> {
    judge_exercise(2)
}

#[test]
fn exercise_3_mirror() -> Result<(), Report> {
    judge_exercise(3)
}

#[test]
fn exercise_4_glass() -> Result<(), Report> {
    judge_exercise(4)
}

/// The judge itself: each mistake's model is named as that mistake; a
/// student file as it comes is "not written"; a shader that does not
/// compile is the driver's first message at the student's line.
#[cfg(not(feature = "exercise"))]
#[test]
fn the_judge_names_each_mistake_and_reads_the_driver() {
    if !opengl_here().unwrap() {
        return;
    }
    for number in 1..=4 {
        let task = task(number);
        for m in &task.mistakes {
            let v = m.vertex.as_ref().unwrap_or(&task.vertex);
            let f = m.fragment.as_ref().unwrap_or(&task.fragment);
            let report = judge(&task, v, f).unwrap_err();
            assert!(
                report.contains(&format!("classic mistake, {}:", m.name)),
                "{report}"
            );
        }
        let read = |p: Option<&str>, r: &Shader| p.map_or(Ok(r.clone()), student_file).unwrap();
        let (v, f) = (
            read(task.student.0, &task.vertex),
            read(task.student.1, &task.fragment),
        );
        let report = judge(&task, &v, &f).unwrap_err();
        assert!(
            report.starts_with(&format!("not written: exercise {number}: ")),
            "{report}"
        );
    }
    // Slide 41's shader as printed: `vNormal` undeclared, at its own line.
    let task = task(3);
    let slide = Shader::from(shaders::SLIDE_41_FRAG);
    let report = judge(&task, &task.vertex, &slide).unwrap_err();
    let line = slide
        .text
        .lines()
        .position(|l| l.contains("normalize(vNormal)"))
        .unwrap()
        + 1;
    assert!(report.starts_with(shaders::DOES_NOT_COMPILE), "{report}");
    assert!(
        report.contains(&format!("slide41.frag:{line}:")),
        "{report} (line {line})"
    );
    assert_eq!(report.lines().count(), 1, "{report}");
    // A wrong answer the catalogue does not know is told so.
    let mut odd = task.fragment.clone();
    odd.text = odd.text.replace("bounce(w, uNormal)", "uNormal");
    let report = judge(&task, &task.vertex, &odd).unwrap_err();
    assert!(report.contains("none of the mistakes"), "{report}");
}
