//! Every comparison binary's peak memory stays within what its offer
//! states ([`scenes::Memory`]), the number `command` refuses requests by,
//! so that no accepted request passes [`command::MAX_REQUEST_BYTES`]
//! (issue 19). Measured with `/usr/bin/time` (GNU time), as the numbers
//! were; where it is missing the test says so and checks nothing more.

use scenes::Comparison;
use std::path::PathBuf;
use std::process::Command;

/// The binaries `cargo test` built beside this test.
fn binary(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    let dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>");
    dir.join(name)
}

/// Peak resident memory of `binary` run with `args`, in bytes.
fn peak(binary: &PathBuf, args: &[&str]) -> Option<u64> {
    let out = Command::new("/usr/bin/time")
        .arg("-f")
        .arg("peak %M")
        .arg(binary)
        .args(args)
        .output()
        .ok()?;
    assert!(
        out.status.success(),
        "{binary:?} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    let kb: u64 = stderr
        .lines()
        .find_map(|l| l.strip_prefix("peak "))?
        .trim()
        .parse()
        .ok()?;
    Some(kb * 1024)
}

#[test]
fn each_binary_stays_within_its_stated_memory() {
    let comparisons: [&dyn Comparison; 8] = [
        &affine::demo::COMPARISON,
        &barycentric::demo::COMPARISON,
        &rational::demo::COMPARISON,
        &clipping::demo::COMPARISON,
        &pipeline::demo::COMPARISON,
        &normals::demo::COMPARISON,
        &cubemap::demo::COMPARISON,
        &reflection::demo::COMPARISON,
    ];
    let dir = std::env::temp_dir().join(format!("memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("x.png");
    let out = out.to_str().unwrap();
    let side = 1536u64;
    for comparison in comparisons {
        let offer = comparison.offer();
        let bin = binary(offer.binary);
        for (panel, per_pixel) in [
            ("both", offer.memory.figure),
            ("correct", offer.memory.panel),
        ] {
            let s = side.to_string();
            let args = [
                "--width", &s, "--height", &s, "--panel", panel, "--out", out,
            ];
            let Some(bytes) = peak(&bin, &args) else {
                eprintln!("no /usr/bin/time here: peak memory not measured");
                return;
            };
            // The program's own code and libraries, whatever the size.
            let base = 32 << 20;
            let stated = side * side * u64::from(per_pixel) + base;
            assert!(
                bytes <= stated,
                "{} --panel {panel} at {side} x {side}: peak {} MB, stated {} MB",
                offer.binary,
                bytes >> 20,
                stated >> 20
            );
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}
