//! `cargo xtask soak [--minutes N]`: a whole lecture without a reload. A
//! scripted student in headless Chromium goes through every lesson, drags,
//! plays and answers for N minutes (default 30), while the JS heap, the
//! wasm's memory and the GPU process's memory are sampled each minute
//! (`tests/browser/soak.mjs`); the curve is kept in `target/soak.json`.
//! `cargo xtask test` runs one minute of it.

use crate::process::{self, target_dir};
use crate::{setup, web};
use std::path::Path;
use std::process::Command;

const USAGE: &str = "cargo xtask soak [--minutes N]";

pub fn run(args: &[String]) -> Result<(), String> {
    let minutes = match args {
        [] => 30,
        [flag, n] if flag == "--minutes" => n
            .parse::<u32>()
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| format!("--minutes needs a whole number above 0\n{USAGE}"))?,
        _ => return Err(format!("usage: {USAGE}")),
    };
    setup::ensure_apt_packages()?;
    setup::ensure_npm_packages()?;
    let dist = web::build()?;
    soak(&dist, minutes)
}

/// Runs the scripted lecture on the page in `dist` for `minutes`.
pub fn soak(dist: &Path, minutes: u32) -> Result<(), String> {
    println!("xtask: a {minutes}-minute lecture in headless Chromium (tests/browser/soak.mjs)…");
    process::run(&mut soak_command(dist, minutes))?;
    println!(
        "xtask: the memory curve is in {}",
        target_dir().join("soak.json").display()
    );
    Ok(())
}

/// The scripted lecture on the page in `dist` for `minutes`, its memory
/// curve written to `target/soak.json`.
pub fn soak_command(dist: &Path, minutes: u32) -> Command {
    let mut command = Command::new("node");
    command
        .arg("soak.mjs")
        .arg("--minutes")
        .arg(minutes.to_string())
        .arg("--json")
        .arg(target_dir().join("soak.json"))
        .arg(dist)
        .current_dir(setup::browser_tests_dir());
    command
}
