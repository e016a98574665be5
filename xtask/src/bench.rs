//! `cargo xtask bench`: the speed of gimbal_math against raw glam (criterion,
//! printed as ratios), the interpolation lesson's frame time with 100, 1 000
//! and 10 000 ghosts, the sizes of the web bundles (raw, gzip, brotli) and
//! where their first frame's time goes in headless Chromium, side by side
//! with a baseline build, what posters buy a page of six figures on a
//! throttled network ([`crate::bench_posters`]), what the accessibility
//! mirror costs a frame, and what embeds cost a page. Numbers to compare,
//! never asserted.

use crate::process::{self, cargo, root};
use crate::{setup, web};
use std::io::Write as _;
use std::path::PathBuf;
use std::process::Command;

/// The build the first frame is compared with: the last commit before the
/// WebGPU-first bundles and the font subsets (one bundle, egui's fonts).
const BASELINE_REV: &str = "bec4f0d";

const USAGE: &str = "cargo xtask bench [--baseline REV|none] [--runs N] | cargo xtask bench class | cargo xtask bench posters [--runs N] | cargo xtask bench access [--runs N]";

/// `bench class`: 300 students on one Mosquitto, a teacher at 30 states a
/// second (`tests/browser/class_bench.mjs`).
fn class() -> Result<(), String> {
    setup::ensure_apt_packages()?;
    setup::ensure_npm_packages()?;
    println!("xtask: class mode, 300 students on one Mosquitto…");
    process::run(
        Command::new("node")
            .arg("class_bench.mjs")
            .current_dir(setup::browser_tests_dir()),
    )
}

/// What `bench` was asked to compare.
struct Options {
    /// The commit whose page is loaded beside today's, if any.
    baseline: Option<String>,
    /// Cold loads per bundle and graphics path.
    runs: u32,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut options = Options {
        baseline: Some(BASELINE_REV.to_owned()),
        runs: 5,
    };
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        let mut value = || {
            args.next()
                .ok_or_else(|| format!("{arg} needs a value: {USAGE}"))
        };
        match arg.as_str() {
            "--baseline" => {
                let rev = value()?;
                options.baseline = (rev != "none").then(|| rev.clone());
            }
            "--runs" => {
                options.runs = value()?
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("--runs takes a count of 1 or more: {USAGE}"))?;
            }
            other => return Err(format!("unknown option `{other}`: {USAGE}")),
        }
    }
    Ok(options)
}

pub fn run(args: &[String]) -> Result<(), String> {
    if args.first().is_some_and(|a| a == "class") {
        return class();
    }
    if args.first().is_some_and(|a| a == "start") {
        return crate::bench_start::run(&args[1..]);
    }
    if args.first().is_some_and(|a| a == "access") {
        let options = parse(&args[1..])?;
        crate::dist::run(&[])?;
        return access(&web::dist_dir(), options.runs);
    }
    if args.first().is_some_and(|a| a == "posters") {
        let options = parse(&args[1..])?;
        crate::dist::run(&[])?;
        return crate::bench_posters::run(&web::dist_dir(), options.runs);
    }
    let options = parse(args)?;
    println!("xtask: criterion benchmarks of gimbal_math against glam…");
    process::run(cargo().args([
        "bench",
        "--package",
        "gimbal_math",
        "--bench",
        "conversions",
        "--",
        "--noplot",
    ]))?;
    print_ratios()?;
    println!("\nxtask: frame time of the interpolation lesson's ghosts (lavapipe, release)…");
    process::run(cargo().args([
        "bench",
        "--package",
        "gimbal_app",
        "--bench",
        "ghost_frames",
    ]))?;
    // `dist`'s folder: the page as a host serves it, with brotli copies.
    crate::dist::run(&[])?;
    let dist = web::dist_dir();
    let baseline = options.baseline.as_deref().map(baseline_dist).transpose()?;
    println!("\nweb bundle sizes (bytes; the WebGPU bundle's budget is 1.15 MB gzip, wasm + JS):");
    println!(
        "{:<52} {:>10} {:>10} {:>10}",
        "file", "raw", "gzip -9", "brotli 11"
    );
    let mut bundles = vec![
        ("WebGPU only".to_owned(), dist.join("webgpu")),
        ("WebGPU + WebGL2".to_owned(), dist.clone()),
    ];
    if let (Some(rev), Some(dir)) = (&options.baseline, &baseline) {
        bundles.push((format!("{rev} (one bundle)"), dir.clone()));
    }
    for (name, dir) in bundles {
        let mut gzip_total = 0;
        for file in ["gimbal_bg.wasm", "gimbal.js"] {
            let path = dir.join(file);
            let bytes =
                std::fs::read(&path).map_err(|err| format!("reading {}: {err}", path.display()))?;
            let gzip = gzip_len(&bytes);
            gzip_total += gzip;
            let shown = path
                .strip_prefix(root())
                .unwrap_or(&path)
                .display()
                .to_string();
            println!(
                "{shown:<52} {:>10} {gzip:>10} {:>10}",
                bytes.len(),
                brotli_len(&bytes)
            );
        }
        println!("{:<52} {:>21}", format!("  {name}, gzip total"), gzip_total);
    }
    let baseline = options.baseline.as_deref().zip(baseline.as_deref());
    first_frame(&dist, baseline, options.runs)?;
    crate::bench_posters::run(&dist, options.runs)?;
    access(&dist, options.runs)?;
    embed_memory(&dist)
}

/// Prints what the accessibility mirror costs a frame of a dragged view.
fn access(dist: &std::path::Path, runs: u32) -> Result<(), String> {
    println!("\nxtask: the accessibility mirror's frame time (tests/browser/access_bench.mjs)…");
    process::run(
        Command::new("node")
            .arg("access_bench.mjs")
            .arg("--runs")
            .arg(runs.to_string())
            .arg(dist)
            .current_dir(setup::browser_tests_dir()),
    )
}

/// Prints what 1 and 10 embeds cost a page: wasm fetches, bytes, JS heap and
/// the browser's memory, through the module and through iframes.
fn embed_memory(dist: &std::path::Path) -> Result<(), String> {
    process::run(
        Command::new("node")
            .arg("embed_memory.mjs")
            .arg(dist)
            .current_dir(setup::browser_tests_dir()),
    )
}

/// Prints the first-frame breakdown of today's page and the baseline's.
fn first_frame(
    dist: &std::path::Path,
    baseline: Option<(&str, &std::path::Path)>,
    runs: u32,
) -> Result<(), String> {
    setup::ensure_apt_packages()?;
    setup::ensure_npm_packages()?;
    let mut builds = Vec::new();
    if let Some((rev, dir)) = baseline {
        builds.push(format!("{rev}={}", dir.display()));
    }
    builds.push(format!("today={}", dist.display()));
    println!();
    process::run(
        Command::new("node")
            .arg("first_frame.mjs")
            .args(["--runs", &runs.to_string()])
            .args(&builds)
            .current_dir(setup::browser_tests_dir()),
    )
}

/// The web page as commit `rev` built it, in a git worktree under
/// `target/bench-baseline/` (built once, then reused). It builds with its
/// own xtask and its own target folder: older xtasks ignore
/// `CARGO_TARGET_DIR`, and sharing would rebuild both sides in turn.
fn baseline_dist(rev: &str) -> Result<PathBuf, String> {
    let tree = process::target_dir().join("bench-baseline").join(rev);
    let dist = tree.join("dist");
    if dist.join("gimbal_bg.wasm").exists() {
        println!("xtask: reusing {rev}'s web page in {}", dist.display());
        return Ok(dist);
    }
    if !tree.join("Cargo.toml").exists() {
        println!("xtask: checking out {rev} into {}…", tree.display());
        process::run(
            Command::new("git")
                .args(["worktree", "prune"])
                .current_dir(root()),
        )?;
        process::run(
            Command::new("git")
                .args(["worktree", "add", "--force", "--detach"])
                .arg(&tree)
                .arg(rev)
                .current_dir(root()),
        )?;
    }
    println!("xtask: building {rev}'s web page (once; a cold build takes minutes)…");
    process::run(
        Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
            .args(["xtask", "build-web"])
            .current_dir(&tree)
            .env_remove("CARGO_TARGET_DIR"),
    )?;
    Ok(dist)
}

/// Reads criterion's estimates and prints `gimbal / glam` for each pair.
fn print_ratios() -> Result<(), String> {
    let dir = process::target_dir().join("criterion");
    let mean_ns = |group: &str, id: &str| -> Option<f64> {
        let text =
            std::fs::read_to_string(dir.join(group).join(id).join("new/estimates.json")).ok()?;
        let value: serde_json::Value = serde_json::from_str(&text).ok()?;
        value["mean"]["point_estimate"].as_f64()
    };
    println!(
        "\n{:<16} {:>12} {:>12} {:>8}",
        "conversion", "gimbal (ns)", "glam (ns)", "ratio"
    );
    for group in [
        "quat_to_matrix",
        "matrix_to_quat",
        "matrix_checked",
        "euler_to_quat",
        "quat_to_euler",
        "axis_angle",
        "slerp",
    ] {
        let (Some(ours), Some(theirs)) = (mean_ns(group, "gimbal"), mean_ns(group, "glam")) else {
            return Err(format!(
                "no criterion estimates for `{group}` in {}",
                dir.display()
            ));
        };
        println!(
            "{group:<16} {ours:>12.2} {theirs:>12.2} {:>8.2}",
            ours / theirs
        );
    }
    println!(
        "(gimbal does more where the ratio is above 1: validation, canonical signs, scipy's gimbal-lock rule)"
    );
    Ok(())
}

/// Size after `gzip -9`, as a web server would send it.
pub fn gzip_len(bytes: &[u8]) -> usize {
    gzip(bytes).len()
}

/// `bytes` after gzip -9.
pub fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes).expect("writing to memory");
    encoder.finish().expect("writing to memory")
}

/// Size after brotli at quality 11.
pub fn brotli_len(bytes: &[u8]) -> usize {
    brotli(bytes).len()
}

/// `bytes` after brotli at quality 11.
pub fn brotli(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    let params = brotli::enc::BrotliEncoderParams {
        quality: 11,
        lgwin: 22,
        ..Default::default()
    };
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params).expect("writing to memory");
    out
}
