//! One source compiled for every width of vector the processor may have,
//! the widest it has picked when the program runs ([`level`]): on x86-64
//! SSE2 as the baseline and AVX2's 256-bit registers where the processor
//! has them (`fearless_simd`'s levels, whose tokens prove the features are
//! there, so no `unsafe` here). The builds do the same operations, so
//! they give the same bits; the tests run the baseline too ([`baseline`]).

use fearless_simd::{Level, Simd};

thread_local! {
    /// Set by [`baseline`]: this thread runs the baseline build.
    static BASELINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `f` with this thread in the baseline build even where the processor
/// has wider vectors: the tests hold each build to the reference.
pub fn baseline<R>(f: impl FnOnce() -> R) -> R {
    /// Puts the setting back, even when `f` panics.
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            BASELINE.set(self.0);
        }
    }
    let _restore = Restore(BASELINE.replace(true));
    f()
}

/// The build this thread runs: the processor's widest, or the baseline
/// inside [`baseline`].
#[inline]
pub fn level() -> Level {
    if BASELINE.get() {
        Level::baseline()
    } else {
        Level::new()
    }
}

/// `f()` compiled for each [`level`] and run in this thread's. `f` and
/// what it calls must be inlined into it (`#[inline(always)]`) to be
/// compiled so.
#[inline(always)]
pub fn widest<R>(f: impl FnOnce() -> R) -> R {
    at(level(), f)
}

/// [`widest`] in the build of `level`: another thread's ([`level`] taken
/// there), for work it hands to threads of its own.
#[inline(always)]
pub fn at<R>(level: Level, f: impl FnOnce() -> R) -> R {
    fearless_simd::dispatch!(level, simd => simd.vectorize(f))
}
