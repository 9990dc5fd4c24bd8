//! The picture into the window's buffer: flipped to the window's top row
//! first, cut or padded with black; a window of no columns left alone.

use canvas::Raster;
use viewer::overlay::{pack, present};

#[test]
fn present_flips_cuts_and_pads() {
    let mut picture = Raster::new(7, 5, [0; 3]);
    for j in 0..5 {
        for i in 0..7 {
            picture.set(i, j, [i as u8, j as u8, 9]);
        }
    }
    for (w, h) in [(7, 5), (9, 6), (4, 3), (7, 1), (1, 7), (0, 4)] {
        let mut expected = vec![0u32; (w * h) as usize];
        for y in 0..h {
            for x in 0..w {
                let j = h - 1 - y; // the window's top row is the picture's last
                if x < 7 && j < 5 {
                    expected[(y * w + x) as usize] = pack([x as u8, j as u8, 9]);
                }
            }
        }
        let mut buffer = vec![u32::MAX; (w * h) as usize];
        present(&picture, &mut buffer, w, h);
        assert_eq!(buffer, expected, "{w} x {h}");
    }
}
