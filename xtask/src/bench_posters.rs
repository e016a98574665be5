//! `cargo xtask bench`'s posters part: a notes page with six figures, with
//! and without the posters `gimbal posters` makes, and with its figures
//! started on interaction, loaded cold from `cargo xtask dist`'s folder on a
//! throttled network (`tests/browser/poster_bench.mjs`). Numbers, never
//! asserted.

use crate::process::{self, cargo, target_dir};
use crate::setup;
use std::path::Path;
use std::process::Command;

/// The six figures: one a lesson, at a size that fits three across and two
/// down a laptop's window, so that all of them start at once.
const FIGURES: [&str; 6] = [
    "lesson=affine&amp;reversed=1",
    "lesson=matrix",
    "lesson=euler&amp;convention=ZYX&amp;rotation=euler:ZYX:30,45,20",
    "lesson=rodrigues&amp;rotation=axis:1,1,1,120",
    "lesson=quat&amp;rotation=axis:0,0,1,90",
    "lesson=interp&amp;from=axis:0,0,1,0&amp;to=axis:0,0,1,180&amp;method=mlerp,slerp&amp;t=0.5",
];

/// A page of the six figures; `start` goes on each box as its attributes.
fn page(start: &str) -> String {
    let boxes: String = FIGURES
        .iter()
        .map(|link| {
            format!(
                "  <div data-gimbal=\"{link}\"{start} style=\"width: 400px; height: 250px\"></div>\n"
            )
        })
        .collect();
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>Six figures</title>\n<link rel=\"icon\" href=\"/favicon.svg\" type=\"image/svg+xml\">\n\
         <style>main {{ display: grid; grid-template-columns: repeat(3, 400px); gap: 16px; padding: 16px; }}</style>\n\
         </head>\n<body>\n<main>\n{boxes}</main>\n\
         <script type=\"module\" src=\"/gimbal-embed.js\"></script>\n</body>\n</html>\n"
    )
}

/// Writes the pages, makes the posters with `gimbal posters`, and runs
/// the benchmark on `dist` (with its `.br` copies).
pub fn run(dist: &Path, runs: u32) -> Result<(), String> {
    let pages = target_dir().join("bench-pages");
    if pages.exists() {
        std::fs::remove_dir_all(&pages)
            .map_err(|err| format!("clearing {}: {err}", pages.display()))?;
    }
    std::fs::create_dir_all(&pages)
        .map_err(|err| format!("creating {}: {err}", pages.display()))?;
    let write = |name: &str, text: &str| {
        std::fs::write(pages.join(name), text).map_err(|err| format!("writing {name}: {err}"))
    };
    write("six.html", &page(""))?;
    write("six-posters.html", &page(""))?;
    // The tests' build: how fast posters are made is not what is measured.
    println!("\nxtask: posters for the six figures (gimbal posters)…");
    process::run(cargo().args(["build", "--package", "gimbal_app", "--bin", "gimbal"]))?;
    let gimbal = target_dir().join("debug/gimbal");
    process::run(
        Command::new(&gimbal)
            .arg("posters")
            .arg(pages.join("six-posters.html")),
    )?;
    // The same posters, and the figures started at the first touch.
    let with_posters = std::fs::read_to_string(pages.join("six-posters.html"))
        .map_err(|err| format!("reading six-posters.html: {err}"))?;
    write(
        "six-touch.html",
        &with_posters.replace(
            "<div data-gimbal=",
            "<div data-start=\"interaction\" data-gimbal=",
        ),
    )?;
    setup::ensure_npm_packages()?;
    process::run(
        Command::new("node")
            .arg("poster_bench.mjs")
            .args(["--runs", &runs.to_string()])
            .arg(dist)
            .arg(&pages)
            .current_dir(setup::browser_tests_dir()),
    )
}
