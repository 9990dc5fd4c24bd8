//! An image in window coordinates: row 0 at the bottom.

/// A `width × height` grid of pixels `P`, addressed as OpenGL's window:
/// `(i, j)` is column `i` from the left, row `j` from the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Raster<P> {
    width: u32,
    height: u32,
    pixels: Vec<P>,
}

impl<P: Copy> Raster<P> {
    /// A raster with every pixel set to `fill`.
    pub fn new(width: u32, height: u32, fill: P) -> Self {
        let pixels = vec![fill; width as usize * height as usize];
        Raster {
            width,
            height,
            pixels,
        }
    }

    /// A raster of the given rows, bottom row first (`pixels.len()` must
    /// be `width height`).
    /// This raster made `width x height`, every pixel `fill`: the same
    /// raster as [`Raster::new`], in the memory this one holds where it is
    /// large enough (a frame's buffers, made again every frame, touch no
    /// new page of memory).
    pub fn refill(&mut self, width: u32, height: u32, fill: P) {
        self.pixels.clear();
        self.pixels.resize(width as usize * height as usize, fill);
        (self.width, self.height) = (width, height);
    }

    pub(crate) fn from_rows(width: u32, height: u32, pixels: Vec<P>) -> Self {
        assert_eq!(pixels.len(), width as usize * height as usize);
        Raster {
            width,
            height,
            pixels,
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixel in column `i`, row `j` (from the bottom).
    ///
    /// # Panics
    /// If `(i, j)` lies outside the raster.
    pub fn get(&self, i: u32, j: u32) -> P {
        self.pixels[self.index(i, j)]
    }

    /// Sets the pixel in column `i`, row `j` (from the bottom).
    ///
    /// # Panics
    /// If `(i, j)` lies outside the raster.
    pub fn set(&mut self, i: u32, j: u32, p: P) {
        let k = self.index(i, j);
        self.pixels[k] = p;
    }

    /// Every pixel, bottom row first, each row left to right, to change
    /// in place (pixel `(i, j)` at `j width + i`).
    pub fn pixels_mut(&mut self) -> &mut [P] {
        &mut self.pixels
    }

    /// Row `j` (from the bottom), left to right.
    pub fn row(&self, j: u32) -> &[P] {
        let start = self.index(0, j);
        &self.pixels[start..start + self.width as usize]
    }

    /// Row `j` (from the bottom), left to right, for writing.
    pub fn row_mut(&mut self, j: u32) -> &mut [P] {
        let start = self.index(0, j);
        let w = self.width as usize;
        &mut self.pixels[start..start + w]
    }

    /// Sets every pixel to `p`.
    pub fn fill(&mut self, p: P) {
        self.pixels.fill(p);
    }

    /// Every pixel, row by row from the bottom.
    pub fn pixels(&self) -> &[P] {
        &self.pixels
    }

    /// The raster with `f` applied to every pixel.
    pub fn map<Q: Copy>(&self, f: impl Fn(P) -> Q) -> Raster<Q> {
        Raster {
            width: self.width,
            height: self.height,
            pixels: self.pixels.iter().map(|&p| f(p)).collect(),
        }
    }

    /// The rows from the top (`j = height - 1`) down, as an image file stores them.
    pub fn rows_top_down(&self) -> impl Iterator<Item = &[P]> {
        (0..self.height).rev().map(|j| self.row(j))
    }

    fn index(&self, i: u32, j: u32) -> usize {
        assert!(
            i < self.width && j < self.height,
            "pixel ({i}, {j}) outside {}x{}",
            self.width,
            self.height
        );
        j as usize * self.width as usize + i as usize
    }
}

impl<T: Copy, const N: usize> Raster<[T; N]> {
    /// The channels, row by row from the top, as an image file stores
    /// them (a row copied at a time).
    pub fn channels_top_down(&self) -> Vec<T> {
        let mut data = Vec::with_capacity(self.pixels.len() * N);
        for row in self.rows_top_down() {
            data.extend_from_slice(row.as_flattened());
        }
        data
    }
}
