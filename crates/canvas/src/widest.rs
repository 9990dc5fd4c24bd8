//! One source compiled twice: for the baseline processor (on x86-64,
//! SSE2) and for AVX2, the build picked when the program runs
//! ([`widest`]). The two builds do the same operations, so they give the
//! same bits; the AVX2 build only has wider registers, more of them, and
//! instructions the baseline lacks (byte shuffles, three-operand forms).
//! The tests run both ([`baseline`]).

thread_local! {
    /// Set by [`baseline`]: this thread runs the baseline build.
    static BASELINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `f` with this thread in the baseline build even where AVX2 is there:
/// the tests hold each build to the reference.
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

/// `f()` compiled for AVX2 too, and run in that build where the processor
/// has AVX2 (and [`baseline`] does not say otherwise). `f` and what it
/// calls must be inlined into it (`#[inline(always)]`) to be compiled so.
#[inline(always)]
pub fn widest<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && !BASELINE.get() {
        // SAFETY: `avx2` needs AVX2, and the processor has it (checked just above).
        return unsafe { avx2(f) };
    }
    f()
}

/// `f()` compiled with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn avx2<R>(f: impl FnOnce() -> R) -> R {
    f()
}
