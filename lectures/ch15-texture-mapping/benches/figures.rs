//! `cargo bench -p ch15`: the whole lecture's figures, as a student runs
//! `cargo run --release -p ch15`: the process started, every figure, the
//! animation and the index drawn on every core and written (under
//! `out/ch15/` of a scratch folder). Goal: under 0.5 s.

use std::process::Command;

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 20)]
fn every_figure(bencher: divan::Bencher) {
    let dir = std::env::temp_dir().join(format!("ch15-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    bencher.bench_local(|| {
        let out = Command::new(env!("CARGO_BIN_EXE_ch15"))
            .current_dir(&dir)
            .output()
            .expect("ch15 runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    });
    let _ = std::fs::remove_dir_all(&dir);
}
