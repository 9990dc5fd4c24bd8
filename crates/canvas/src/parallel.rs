//! Both cores: a picture's rows shared out among threads.
//!
//! A pixel's colour here is a pure function of what the pipeline left at
//! that pixel (its varyings, its texture coordinates), so the rows can be
//! shaded in any order on any number of threads and the picture is the
//! same, byte for byte. The rows are cut into bands, several per thread,
//! which the threads take one at a time as they finish the last (a
//! band of sky costs less than a band of mipmapped floor): threads of a
//! pool kept for the program's life (rayon's), so that a frame starts
//! none.

use crate::Raster;
use std::cell::Cell;
use std::ops::Range;

thread_local! {
    static THREADS: Cell<Option<usize>> = const { Cell::new(None) };
}

/// The threads a picture is shaded on: this thread's setting
/// ([`with_threads`]), else the machine's cores (at most 16).
pub fn threads() -> usize {
    THREADS
        .with(Cell::get)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get().min(16)))
}

/// `f` run with pictures shaded on `n` threads (at least one) on this
/// thread: the tests' way to hold the output to the same bytes whatever
/// the thread count.
pub fn with_threads<R>(n: usize, f: impl FnOnce() -> R) -> R {
    /// Puts the setting back, even when `f` panics.
    struct Restore(Option<usize>);
    impl Drop for Restore {
        fn drop(&mut self) {
            THREADS.with(|t| t.set(self.0));
        }
    }
    let _restore = Restore(THREADS.with(|t| t.replace(Some(n.max(1)))));
    f()
}

/// `a()` and `b()`, on two threads where there are two cores (a panic in
/// either is passed on).
pub fn join<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B) -> (A, B) {
    if threads() < 2 {
        return (a(), b());
    }
    std::thread::scope(|s| {
        let first = s.spawn(a);
        let second = b();
        match first.join() {
            Ok(first) => (first, second),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}

/// `f(0)`, ..., `f(jobs - 1)`, the jobs shared out among [`threads`]
/// threads of a pool kept for the program's life (one for each number
/// of threads, started when first asked for), a thread
/// that finishes a job taking another; the results in job order (a panic
/// in a job is passed on).
pub fn each<T: Send>(jobs: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = threads().min(jobs);
    if threads < 2 {
        return (0..jobs).map(f).collect();
    }
    use rayon::prelude::*;
    let f = &f; // shared by reference: `f` is Sync
    pool(threads).install(|| (0..jobs).into_par_iter().with_max_len(1).map(f).collect())
}

/// The pool of `threads` threads, started the first time it is asked for
/// and kept: starting two threads for each call (std's scoped threads)
/// cost 95 us a call on two cores, twice a frame.
fn pool(threads: usize) -> std::sync::Arc<rayon::ThreadPool> {
    static POOLS: std::sync::Mutex<Vec<(usize, std::sync::Arc<rayon::ThreadPool>)>> =
        std::sync::Mutex::new(Vec::new());
    let mut pools = POOLS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, pool)) = pools.iter().find(|(n, _)| *n == threads) {
        return pool.clone();
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|k| format!("band-{k}"))
        .build()
        .map(std::sync::Arc::new)
        .unwrap_or_else(|e| panic!("cannot start {threads} threads: {e}"));
    pools.push((threads, pool.clone()));
    pool
}

/// Rows `0..height` cut into bands, bottom first: about sixteen for each
/// of [`threads`] threads, so that one that finishes a cheap band takes
/// another, and a band's frame buffer stays in a core's cache between the
/// pass that fills it and the shading that reads it (24 rows of 1024
/// directions and depths, 0.6 MB, on two threads; four bands a thread
/// made the sky's heat map 20.3 ms a frame, sixteen 16.0 ms).
pub fn bands(height: u32) -> Vec<Range<u32>> {
    let band = height.div_ceil(16 * threads() as u32).max(1);
    (0..height.div_ceil(band))
        .map(|b| b * band..((b + 1) * band).min(height))
        .collect()
}

/// A `width` x `height` raster made a band of rows at a time ([`bands`])
/// on [`threads`] threads: `band(rows)` gives those rows' pixels, bottom
/// row first (one that gives the wrong number of pixels is a bug: it
/// panics).
pub fn par_bands<Q: Copy + Send + 'static>(
    width: u32,
    height: u32,
    band: impl Fn(Range<u32>) -> Vec<Q> + Sync,
) -> Raster<Q> {
    let Ok(raster) = try_par_bands(width, height, |rows| {
        Ok::<_, std::convert::Infallible>(band(rows))
    });
    raster
}

/// [`par_bands`] for bands that may fail: the first band's error, in
/// row order, if any fails.
pub fn try_par_bands<Q: Copy + Send + 'static, E: Send>(
    width: u32,
    height: u32,
    band: impl Fn(Range<u32>) -> Result<Vec<Q>, E> + Sync,
) -> Result<Raster<Q>, E> {
    let rows = bands(height);
    let made = each(rows.len(), |b| {
        let pixels = band(rows[b].clone())?;
        assert_eq!(
            pixels.len(),
            rows[b].len() * width as usize,
            "a band's pixels"
        );
        Ok(pixels)
    });
    let pixels: Vec<Vec<Q>> = made.into_iter().collect::<Result<_, E>>()?;
    let frame = pixels.concat();
    pixels.into_iter().for_each(keep_pixels);
    Ok(Raster::from_rows(width, height, frame))
}

/// Bands' pixel vectors whose frame is made, kept for the next frame's
/// bands ([`band_pixels`]), the newest last: memory freed at the end of a
/// frame went back to the system, so the next frame's came back a page at
/// a time, a fault each 4 KiB (BENCHMARKS.md, issue 30).
static SPARE: std::sync::Mutex<Vec<Box<dyn std::any::Any + Send>>> =
    std::sync::Mutex::new(Vec::new());

/// At most this many kept, the oldest let go first: sixteen bands a
/// thread on up to 16 threads.
const MOST_KEPT: usize = 256;

/// An empty vector for a band's `len` pixels, in the memory of a kept one
/// where there is one ([`try_par_bands`] keeps them): what a band closure
/// fills.
pub fn band_pixels<Q: Send + 'static>(len: usize) -> Vec<Q> {
    let kept = {
        let mut spare = SPARE
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        let k = spare.iter().rposition(|b| b.is::<Vec<Q>>());
        k.map(|k| spare.remove(k))
    };
    let mut pixels = kept
        .and_then(|b| b.downcast::<Vec<Q>>().ok())
        .map_or_else(Vec::new, |b| *b);
    pixels.clear();
    pixels.reserve(len);
    pixels
}

/// `pixels` kept for a band of a later frame.
fn keep_pixels<Q: Send + 'static>(pixels: Vec<Q>) {
    let mut spare = SPARE
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if spare.len() >= MOST_KEPT {
        spare.remove(0);
    }
    spare.push(Box::new(pixels));
}

impl<P: Copy + Sync> Raster<P> {
    /// The raster with pixel `(i, j)` made `f(i, j, p)`, its rows in
    /// bands shaded on [`threads`] threads ([`par_bands`]): the same
    /// raster whatever their number.
    pub fn par_map<Q: Copy + Send + 'static>(
        &self,
        f: impl Fn(u32, u32, P) -> Q + Sync,
    ) -> Raster<Q> {
        par_bands(self.width(), self.height(), |rows| {
            let mut pixels = band_pixels(rows.len() * self.width() as usize);
            for j in rows {
                let row = self.row(j).iter().enumerate();
                pixels.extend(row.map(|(i, &p)| f(i as u32, j, p)));
            }
            pixels
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn par_map_is_map_on_any_number_of_threads() {
        let source = Raster::new(37, 101, 3u32);
        let expected = {
            let mut r = Raster::new(37, 101, 0u64);
            for j in 0..101 {
                for i in 0..37 {
                    r.set(i, j, u64::from(i + 1000 * j + source.get(i, j)));
                }
            }
            r
        };
        for n in [1, 2, 3, 7, 64, 200] {
            let got = with_threads(n, || source.par_map(|i, j, p| u64::from(i + 1000 * j + p)));
            assert!(got == expected, "{n} threads");
        }
        assert_eq!(with_threads(5, threads), 5);
        let one_row = Raster::new(4, 1, 1u8);
        assert!(with_threads(4, || one_row.par_map(|_, _, p| p)) == one_row);
    }

    /// The pool's jobs: every one run once, the results in job order,
    /// on 1, 2 and 7 threads and again on a pool already started; a panic
    /// in a job reaches the caller, and the pool still works after it.
    #[test]
    fn each_runs_every_job_once_in_order_and_passes_a_panic_on() {
        for threads in [1, 2, 7, 2] {
            let runs = std::sync::atomic::AtomicUsize::new(0);
            let done = with_threads(threads, || {
                each(100, |k| {
                    runs.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    k * k
                })
            });
            assert_eq!(done, (0..100).map(|k| k * k).collect::<Vec<_>>());
            assert_eq!(runs.into_inner(), 100, "{threads} threads");
        }
        let caught = std::panic::catch_unwind(|| {
            with_threads(2, || each(8, |k| if k == 5 { panic!("job 5") } else { k }))
        });
        assert!(caught.is_err());
        assert_eq!(with_threads(2, || each(3, |k| k)), [0, 1, 2]);
    }

    #[test]
    fn join_runs_both_and_passes_a_panic_on() {
        assert_eq!(with_threads(2, || join(|| 1, || 2)), (1, 2));
        assert_eq!(with_threads(1, || join(|| 1, || 2)), (1, 2));
        let caught = std::panic::catch_unwind(|| with_threads(2, || join(|| panic!("in a"), || 2)));
        assert!(caught.is_err());
    }
}
