//! The viewer's frames drawn in bands on every core against the same
//! pictures drawn whole: the heat map, the textured frame through each
//! filter, on 1, 2 and 7 threads.

use canvas::Mipmap;
use canvas::parallel::with_threads;
use glam::Vec2;
use pipeline::demo;
use pipeline::live::{Live, LiveUv, Nearest, Pass, Texture, heat_map};
use scenes::{Filter, Floor, Interpolation, Quad, Scene, Shade};

fn scenes() -> [Scene; 3] {
    let pitched = Floor {
        pitch_deg: 35.0,
        ..Floor::default()
    };
    [
        Quad::default().scene(),
        Floor::default().scene(),
        pitched.scene(),
    ]
}

#[test]
fn the_banded_heat_map_is_the_heat_map_of_the_whole_panels() {
    let mipmap = Mipmap::checkerboard(64, 8);
    for scene in scenes() {
        let texture = Texture {
            nearest: Nearest::Checks(scene.checks),
            mipmap: Some(&mipmap),
        };
        let live = LiveUv {
            scene: scene.clone(),
            shade: Shade::Checker,
            texture,
        };
        let [a, c] = Interpolation::BOTH.map(|i| demo::render(&scene, i).expect("drawn"));
        let unit = texture.unit();
        let whole = heat_map(&a, &c, |p: Vec2, q: Vec2| (p - q).length() * unit);
        for threads in [1, 2, 7] {
            let banded = with_threads(threads, || live.difference()).expect("drawn");
            assert!(banded == whole, "{threads} threads");
        }
    }
}

/// Every filter and shading, the frame drawn in bands is the whole uv
/// buffer shaded; nearest is `SCENES.md`'s picture, the comparison
/// binaries' `display`, and the `(u, v)` under the steps are
/// [`demo::render`]'s.
#[test]
fn banded_frames_are_the_whole_buffer_shaded() {
    let mipmap = Mipmap::checkerboard(128, 8);
    for scene in scenes() {
        let steps = demo::render_steps(&scene, Interpolation::Smooth).expect("drawn");
        let uv = demo::render(&scene, Interpolation::Smooth).expect("drawn");
        assert!(steps.map(|p| p.map(|s| s.uv)) == uv);
        for shade in [Shade::Checker, Shade::Uv] {
            let texture = Texture {
                nearest: Nearest::Checks(scene.checks),
                mipmap: Some(&mipmap),
            };
            let display = scenes::comparison::display(&uv, shade, scene.checks);
            assert!(
                texture.shade(&steps, shade, Filter::Nearest) == display,
                "{shade:?}"
            );
            let live = LiveUv {
                scene: scene.clone(),
                shade,
                texture,
            };
            let passes = [Pass::whole(scene.viewport, Interpolation::Smooth)];
            for filter in [Filter::Nearest, Filter::Bilinear, Filter::Mipmapped] {
                let whole = texture.shade(&steps, shade, filter);
                for threads in [1, 2, 7] {
                    let frame = with_threads(threads, || live.frame(&passes, filter));
                    assert!(
                        frame.expect("drawn") == whole,
                        "{filter:?} {threads} threads"
                    );
                }
            }
        }
    }
}

/// The filters' shading is, at each pixel, the mipmap's read there with
/// each channel `(x.clamp(0, 255) + 1/2)` truncated, written out a pixel
/// and a channel at a time: the loops' vector steps change no byte.
#[test]
fn filtered_shading_is_each_pixels_read_a_channel_at_a_time() {
    let byte = |x: f32| (x.clamp(0.0, 255.0) + 0.5) as u8;
    let bytes = |c: [f32; 3]| c.map(byte);
    for (size, checks) in [(128, 8), (64, 3), (8, 1)] {
        let mipmap = Mipmap::checkerboard(size, checks);
        let texture = Texture {
            nearest: Nearest::Checks(checks),
            mipmap: Some(&mipmap),
        };
        for scene in scenes() {
            let steps = demo::render_steps(&scene, Interpolation::Smooth).expect("drawn");
            let read = |filter: Filter| {
                steps.map(|p| {
                    p.map_or(canvas::BACKGROUND, |s| match filter {
                        Filter::Bilinear => bytes(mipmap.bilinear(0, s.uv)),
                        _ => bytes(mipmap.trilinear(s.lod(mipmap.size()), s.uv)),
                    })
                })
            };
            for filter in [Filter::Bilinear, Filter::Mipmapped] {
                let shaded = texture.shade(&steps, Shade::Checker, filter);
                assert!(shaded == read(filter), "{filter:?} on {size} texels");
            }
        }
    }
}

/// A band made in an earlier band's memory ([`Framebuffer::into_band`],
/// what the frames' kept buffers are) is the band made fresh, whatever
/// the earlier one held and whatever its size.
#[test]
fn a_band_in_kept_memory_is_a_fresh_band() {
    use pipeline::Framebuffer;
    let big = Quad::default().scene().viewport;
    let small = scenes::Viewport {
        width: 37,
        height: 23,
    };
    let mut used = Framebuffer::band(big, 40..90, Some(Vec2::ONE));
    used.color.set(3, 4, None);
    used.depth.set(5, 6, 0.25);
    used.scissor.width = 7;
    for (viewport, rows) in [(small, 5..19), (big, 0..big.height), (small, 20..40)] {
        let fresh = Framebuffer::band(viewport, rows.clone(), Some(Vec2::X));
        used = used.into_band(viewport, rows, Some(Vec2::X));
        assert!(used == fresh, "{viewport:?}");
    }
}

/// Frames drawn one after another, of other sizes and pixel types between
/// (the kept band buffers and pixel vectors passed from frame to frame),
/// are each the frame drawn first.
#[test]
fn frames_drawn_after_other_frames_are_the_same_frames() {
    let mipmap = Mipmap::checkerboard(64, 8);
    let lives: Vec<LiveUv> = scenes()
        .into_iter()
        .map(|scene| LiveUv {
            scene,
            shade: Shade::Checker,
            texture: Texture {
                nearest: Nearest::Checks(8),
                mipmap: Some(&mipmap),
            },
        })
        .collect();
    let draw = |live: &LiveUv, filter| {
        let passes = Pass::split(live.scene.viewport);
        live.frame(&passes, filter).expect("drawn")
    };
    let filters = [Filter::Nearest, Filter::Mipmapped, Filter::Bilinear];
    let first: Vec<_> = lives
        .iter()
        .flat_map(|l| filters.map(|f| draw(l, f)))
        .collect();
    for threads in [1, 2] {
        let again: Vec<_> = with_threads(threads, || {
            let heat = lives[0].difference().expect("drawn"); // another pixel type between
            assert!(heat.width() > 0);
            lives
                .iter()
                .rev()
                .flat_map(|l| filters.map(|f| draw(l, f)))
                .collect()
        });
        let again: Vec<_> = again.chunks(3).rev().flatten().cloned().collect();
        assert!(again == first, "{threads} threads");
    }
}
