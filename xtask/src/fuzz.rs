//! `cargo xtask fuzz [--seconds N] [TARGET…]`: libFuzzer, coverage-guided,
//! over the targets of `crates/gimbal_fuzz` (all of them, or those named),
//! N seconds each (default 60), then a table of executions and findings.
//!
//! libFuzzer on the stable toolchain: the `fuzz` binary links libFuzzer
//! through `libfuzzer-sys` (its C++ built by `cc`) and is compiled with
//! LLVM's SanitizerCoverage through stable codegen flags (`-Cpasses=
//! sancov-module` and its `-Cllvm-args`), as `cargo fuzz --sanitizer none`
//! does on nightly; no sanitizer runtime, with debug assertions and overflow
//! checks on. Each target's corpus grows in `target/fuzz/corpus/TARGET/`,
//! started from its seeds and regressions; an input that breaks a target is
//! copied to `crates/gimbal_fuzz/regressions/TARGET/`, where the tests'
//! short pass replays it until it is fixed.

use crate::process::{self, cargo, root};
use std::path::{Path, PathBuf};
use std::process::Command;

const USAGE: &str = "cargo xtask fuzz [--seconds N] [TARGET…]";

/// The targets, as `gimbal_fuzz::TARGETS` names them (xtask does not link
/// the app; the binary refuses a name it does not know).
const TARGETS: [&str; 12] = [
    "rotation_spec",
    "transform_spec",
    "affine_stack",
    "number",
    "link",
    "embed_set",
    "scene_file",
    "answer",
    "grading_csv",
    "class_payload",
    "class_state",
    "class_topic",
];

/// SanitizerCoverage as libFuzzer wants it: 8-bit edge counters, the table
/// of instrumented PCs, and comparisons traced (which is how it finds a
/// parser's keywords), plus the checks a release build leaves out.
const COVERAGE_RUSTFLAGS: [&str; 9] = [
    "-Cpasses=sancov-module",
    "-Cllvm-args=-sanitizer-coverage-level=4",
    "-Cllvm-args=-sanitizer-coverage-inline-8bit-counters",
    "-Cllvm-args=-sanitizer-coverage-pc-table",
    "-Cllvm-args=-sanitizer-coverage-trace-compares",
    "-Cllvm-args=-sanitizer-coverage-stack-depth",
    "-Cdebug-assertions",
    "-Coverflow-checks",
    "--cfg=fuzzing",
];

/// One target's run.
struct Report {
    target: &'static str,
    executions: u64,
    per_second: u64,
    corpus: usize,
    findings: Vec<PathBuf>,
}

pub fn run(args: &[String]) -> Result<(), String> {
    let (seconds, chosen) = parse(args)?;
    crate::setup::ensure_cxx()?;
    let binary = build()?;
    let mut reports = Vec::new();
    for target in chosen {
        reports.push(fuzz(&binary, target, seconds)?);
    }
    println!("\n| target | executions | per second | corpus | findings |");
    println!("|---|---:|---:|---:|---:|");
    for r in &reports {
        println!(
            "| {} | {} | {} | {} | {} |",
            r.target,
            r.executions,
            r.per_second,
            r.corpus,
            r.findings.len()
        );
    }
    let found: Vec<_> = reports.iter().flat_map(|r| &r.findings).collect();
    if found.is_empty() {
        println!("\nxtask: no findings in {seconds} s per target");
        Ok(())
    } else {
        for file in &found {
            println!("xtask: finding kept as a regression: {}", file.display());
        }
        Err(format!(
            "{} finding(s): each is now a regression the tests replay (cargo test -p gimbal_fuzz)",
            found.len()
        ))
    }
}

fn parse(args: &[String]) -> Result<(u64, Vec<&'static str>), String> {
    let mut seconds = 60;
    let mut chosen = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        if arg == "--seconds" {
            seconds = args
                .next()
                .and_then(|n| n.parse().ok())
                .filter(|&n| n > 0)
                .ok_or_else(|| format!("--seconds needs a whole number above 0\n{USAGE}"))?;
        } else if let Some(&name) = TARGETS.iter().find(|&&t| t == arg) {
            chosen.push(name);
        } else {
            return Err(format!(
                "`{arg}` is no fuzz target; the targets: {}\n{USAGE}",
                TARGETS.join(", ")
            ));
        }
    }
    if chosen.is_empty() {
        chosen = TARGETS.to_vec();
    }
    Ok((seconds, chosen))
}

/// The instrumented `fuzz` binary, built for the host in a target folder
/// of its own (its flags rebuild every crate).
fn build() -> Result<PathBuf, String> {
    let host = host_triple()?;
    let target_dir = process::target_dir().join("fuzz");
    println!("xtask: building the instrumented fuzz binary (release, SanitizerCoverage)…");
    let mut build = cargo();
    build
        .args([
            "build",
            "--release",
            "--package",
            "gimbal_fuzz",
            "--features",
            "libfuzzer",
        ])
        .args(["--bin", "fuzz", "--target", &host])
        .arg("--target-dir")
        .arg(&target_dir)
        // With `--target`, these flags reach the target's crates only, not
        // build scripts and proc macros.
        .env("CARGO_ENCODED_RUSTFLAGS", COVERAGE_RUSTFLAGS.join("\u{1f}"));
    process::run(&mut build)?;
    Ok(target_dir.join(host).join("release/fuzz"))
}

fn host_triple() -> Result<String, String> {
    let output = Command::new("rustc")
        .arg("-vV")
        .output()
        .map_err(|err| format!("could not run rustc -vV: {err}"))?;
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .map(str::to_owned)
        .ok_or_else(|| "rustc -vV names no host".into())
}

fn fuzz(binary: &Path, target: &'static str, seconds: u64) -> Result<Report, String> {
    let crate_dir = root().join("crates/gimbal_fuzz");
    let fuzz_dir = process::target_dir().join("fuzz");
    let corpus = fuzz_dir.join("corpus").join(target);
    let findings_dir = fuzz_dir.join("findings").join(target);
    for dir in [&corpus, &findings_dir] {
        std::fs::create_dir_all(dir).map_err(|err| format!("creating {}: {err}", dir.display()))?;
    }
    println!("\nxtask: fuzzing {target} for {seconds} s…");
    let mut command = Command::new(binary);
    command
        .env("GIMBAL_FUZZ_TARGET", target)
        .arg(format!("-max_total_time={seconds}"))
        // An input that takes seconds is a freeze: a finding.
        .arg("-timeout=5")
        .arg("-rss_limit_mb=2048")
        // Past every door's limit (a link's 4 KiB, a packet's 8 KiB), so
        // that the limits are tried too.
        .arg("-max_len=20000")
        .arg("-print_final_stats=1")
        .arg(format!("-artifact_prefix={}/", findings_dir.display()))
        .arg(&corpus);
    for kept in ["seeds", "regressions"] {
        let dir = crate_dir.join(kept).join(target);
        if dir.is_dir() {
            command.arg(dir);
        }
    }
    // libFuzzer exits with 1 (and more) when it finds something: the report
    // below says what, so the exit status is not an error here.
    let (_, output) = process::run_capturing(&mut command)?;
    let stat = |name: &str| {
        output
            .lines()
            .find_map(|l| l.strip_prefix(&format!("stat::{name}:")))
            .and_then(|v| v.trim().parse::<u64>().ok())
            .unwrap_or(0)
    };
    let findings = keep_findings(&findings_dir, &crate_dir.join("regressions").join(target))?;
    Ok(Report {
        target,
        executions: stat("number_of_executed_units"),
        per_second: stat("average_exec_per_sec"),
        corpus: std::fs::read_dir(&corpus).map(Iterator::count).unwrap_or(0),
        findings,
    })
}

/// Moves what libFuzzer left in `findings` (crash-, timeout-, oom- and
/// slow-unit- files) to `regressions`, and returns their new paths.
fn keep_findings(findings: &Path, regressions: &Path) -> Result<Vec<PathBuf>, String> {
    let mut kept = Vec::new();
    let entries = std::fs::read_dir(findings)
        .map_err(|err| format!("reading {}: {err}", findings.display()))?;
    for entry in entries.flatten() {
        std::fs::create_dir_all(regressions)
            .map_err(|err| format!("creating {}: {err}", regressions.display()))?;
        let to = regressions.join(entry.file_name());
        std::fs::copy(entry.path(), &to)
            .map_err(|err| format!("copying {}: {err}", to.display()))?;
        let _ = std::fs::remove_file(entry.path());
        kept.push(to);
    }
    Ok(kept)
}
