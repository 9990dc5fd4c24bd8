//! `out/ch15/index.html` as a browser shows it: headless Chromium opens
//! the page at 1400, 1920 and 390 pixels wide and reports where each
//! figure lands. Every figure lies whole inside the window, the page never
//! scrolls sideways, and at 1400 pixels no figure is shown below half its
//! own size. Without Chromium the test says so in one line and passes;
//! under CI (`CI=true`) a missing Chromium fails it (`.ci/run` installs
//! Debian's `chromium` first).
#![cfg(unix)]

use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_ch15");

/// Appended to the page: once every image has loaded, one line a figure
/// (`img NAME SHOWN NATURAL LEFT RIGHT`) and the page's widths, written
/// into the document for `--dump-dom` to print.
const MEASURE: &str = r#"<script>
window.addEventListener('load', () => {
  const lines = [];
  for (const img of document.images) {
    const r = img.getBoundingClientRect();
    lines.push(['img', img.getAttribute('src'), r.width.toFixed(1), img.naturalWidth,
                r.left.toFixed(1), r.right.toFixed(1)].join(' '));
  }
  lines.push(['page', window.innerWidth, document.documentElement.scrollWidth].join(' '));
  // Into the page that holds this one in a frame (headless Chromium's
  // window is never narrower than 500 px, a frame is as narrow as asked).
  const host = window.parent.document;
  const out = host.createElement('pre');
  out.textContent = '\nMEASURED\n' + lines.join('\n') + '\nEND\n';
  host.body.appendChild(out);
});
</script>"#;

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|c| {
            Command::new(c)
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        })
}

/// What Chromium measured of `page` (in `dir`) shown in a frame `width`
/// pixels wide.
fn measure(browser: &str, dir: &Path, page: &str, width: u32) -> String {
    let frame = dir.join(format!("frame-{width}.html"));
    std::fs::write(
        &frame,
        format!(
            "<!doctype html><body style=\"margin:0\"><iframe src=\"{page}\" \
             style=\"border:0;width:{width}px;height:900px\"></iframe>"
        ),
    )
    .unwrap();
    let out = Command::new(browser)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--allow-file-access-from-files",
            "--virtual-time-budget=20000",
            &format!("--window-size={},1000", width + 40),
            "--dump-dom",
        ])
        .arg(format!("file://{}", frame.display()))
        .output()
        .expect("chromium runs");
    let dom = String::from_utf8_lossy(&out.stdout).into_owned();
    let Some((_, rest)) = dom.split_once("MEASURED\n") else {
        panic!(
            "no measurement at {width} px: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    rest.split("END").next().unwrap_or_default().to_string()
}

#[test]
fn every_figure_is_whole_on_the_page_at_every_width() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "no Chromium under CI: .ci/run installs Debian's chromium first"
        );
        eprintln!("skipped: no headless Chromium here (apt-get install chromium)");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let made = Command::new(BIN)
        .arg("figures")
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    let figures = dir.path().join("out/ch15");
    let index = std::fs::read_to_string(figures.join("index.html")).unwrap();
    std::fs::write(figures.join("measured.html"), format!("{index}{MEASURE}")).unwrap();
    let images = index.matches("<img ").count();
    assert!(images >= 27, "{images} images on the page");
    for width in [1400, 1920, 390] {
        let measured = measure(browser, &figures, "measured.html", width);
        let mut seen = 0;
        for line in measured.lines() {
            let f: Vec<&str> = line.split(' ').collect();
            match f[..] {
                ["img", name, shown, natural, left, right] => {
                    seen += 1;
                    let [shown, natural, left, right]: [f64; 4] =
                        [shown, natural, left, right].map(|x| x.parse().unwrap());
                    assert!(natural > 0.0, "{name} did not load at {width} px");
                    assert!(
                        left >= -0.5 && right <= f64::from(width) + 0.5,
                        "{name} at {width} px spans {left}..{right}"
                    );
                    if width == 1400 {
                        assert!(
                            shown >= natural / 2.0,
                            "{name} shown {shown} px wide at 1400 px, under half its {natural}"
                        );
                    }
                }
                ["page", inner, scroll] => {
                    let (inner, scroll): (f64, f64) =
                        (inner.parse().unwrap(), scroll.parse().unwrap());
                    assert!(
                        scroll <= inner,
                        "the page scrolls sideways at {width} px: {scroll} > {inner}"
                    );
                }
                _ => {}
            }
        }
        assert_eq!(seen, images, "at {width} px: {measured}");
    }
}
