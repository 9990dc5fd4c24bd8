//! The picture into the window's buffer: flipped to the window's top row
//! first, cut or padded with black; a window of no columns left alone;
//! in both builds ([`canvas::widest`]), its rows on 1, 2 and 7 threads.

use canvas::Raster;
use viewer::overlay::{pack, present};

#[test]
fn present_flips_cuts_and_pads() {
    // Wider than a few of the AVX2 build's eight-pixel steps, and not a
    // multiple of them, so that each row has a tail.
    let (pw, ph) = (37, 5);
    let mut picture = Raster::new(pw, ph, [0; 3]);
    for j in 0..ph {
        for i in 0..pw {
            picture.set(i, j, [i as u8, j as u8, (i * 7 + j) as u8]);
        }
    }
    for (w, h) in [(37, 5), (41, 6), (16, 3), (37, 1), (1, 7), (0, 4)] {
        let mut expected = vec![0u32; (w * h) as usize];
        for y in 0..h {
            for x in 0..w {
                let j = h - 1 - y; // the window's top row is the picture's last
                if x < pw && j < ph {
                    expected[(y * w + x) as usize] = pack([x as u8, j as u8, (x * 7 + j) as u8]);
                }
            }
        }
        for (build, threads) in ["widest", "baseline"]
            .into_iter()
            .flat_map(|b| [1, 2, 7].map(|t| (b, t)))
        {
            let mut buffer = vec![u32::MAX; (w * h) as usize];
            let mut draw = || present(&picture, &mut buffer, w, h);
            canvas::parallel::with_threads(threads, || match build {
                "baseline" => canvas::widest::baseline(draw),
                _ => draw(),
            });
            assert_eq!(buffer, expected, "{w} x {h}, {build}, {threads} threads");
        }
    }
}
