//! `cargo xtask test`: every check and test, on a fresh machine too.
//!
//! Steps: install what is missing, fmt, clippy (native and wasm32), the
//! cargo tests (unit, doc, shader validation, GPU parity, golden images, app
//! snapshots), the desktop app under Xvfb, and the browser tests on the
//! built bundle. It runs every step even after a failure, then ends with the
//! line `N passed, M failed`.

use crate::desktop;
use crate::process::{self, cargo, root};
use crate::{setup, web};
use std::process::Command;

/// Counts over all steps.
#[derive(Default)]
struct Tally {
    passed: u64,
    failed: u64,
    failures: Vec<String>,
}

impl Tally {
    /// A step that counts as one check.
    fn check(&mut self, name: &str, result: Result<(), String>) {
        match result {
            Ok(()) => self.passed += 1,
            Err(err) => {
                self.failed += 1;
                self.failures.push(format!("{name}: {err}"));
            }
        }
    }

    /// A step whose output reports its own test counts.
    fn counted(
        &mut self,
        name: &str,
        result: Result<(bool, String), String>,
        parse: fn(&str) -> (u64, u64),
    ) {
        match result {
            Ok((success, output)) => {
                let (passed, failed) = parse(&output);
                self.passed += passed;
                self.failed += failed;
                if failed > 0 {
                    self.failures.push(format!("{name}: {failed} failed"));
                } else if !success || passed == 0 {
                    // Did not compile, crashed, or ran nothing: count it as a failure.
                    self.failed += 1;
                    self.failures
                        .push(format!("{name}: exited without a passing test run"));
                }
            }
            Err(err) => {
                self.failed += 1;
                self.failures.push(format!("{name}: {err}"));
            }
        }
    }
}

pub fn run() -> Result<(), String> {
    let started = std::time::Instant::now();
    let mut tally = Tally::default();
    step("setup");
    tally.check("setup: rustfmt and clippy", setup::ensure_rust_components());
    tally.check("setup: wasm32 target", setup::ensure_wasm_target());
    tally.check("setup: system packages", setup::ensure_apt_packages());
    tally.check("setup: npm packages", setup::ensure_npm_packages());

    step("cargo fmt --check");
    tally.check(
        "fmt",
        process::run(cargo().args(["fmt", "--all", "--check"])),
    );

    step("clippy (native)");
    tally.check(
        "clippy native",
        process::run(cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ])),
    );
    step("clippy (wasm32)");
    tally.check(
        "clippy wasm32",
        process::run(cargo().args([
            "clippy",
            "--package",
            "gimbal_math",
            "--package",
            "gimbal_render",
            "--package",
            "gimbal_app",
            "--all-targets",
            "--target",
            "wasm32-unknown-unknown",
            "--",
            "-D",
            "warnings",
        ])),
    );

    step("cargo test (unit, doc, shaders, GPU parity, golden images, app snapshots)");
    let mut test = cargo();
    test.args(["test", "--workspace", "--no-fail-fast"]);
    desktop::software_rendering_env(&mut test);
    tally.counted(
        "cargo test",
        process::run_capturing(&mut test),
        parse_cargo_test,
    );

    step("desktop app under Xvfb");
    tally.check("desktop app", desktop::smoke_test());

    step("web bundle and browser tests (WebGPU and WebGL2)");
    match web::build() {
        Ok(_) if !process::have("chromium") => tally.check(
            "browser tests",
            Err("Chromium is not installed: apt-get install chromium".into()),
        ),
        Ok(dist) => {
            let artifacts = root().join("tests/artifacts/browser");
            let mut node = Command::new("node");
            node.args([
                "--test",
                "--test-reporter=tap",
                "e2e.test.mjs",
                "embed.test.mjs",
                "class.test.mjs",
                "poster.test.mjs",
                "slides.test.mjs",
                "access.test.mjs",
            ])
            .current_dir(setup::browser_tests_dir())
            .env("GIMBAL_DIST", &dist)
            .env("GIMBAL_ARTIFACTS", &artifacts);
            tally.counted(
                "browser tests",
                process::run_capturing(&mut node),
                parse_node_tap,
            );
            println!("xtask: browser screenshots in {}", artifacts.display());
        }
        Err(err) => tally.check("web bundle", Err(err)),
    }

    println!("\n{}", "=".repeat(72));
    for failure in &tally.failures {
        println!("FAILED  {failure}");
    }
    println!("xtask test took {:.0} s", started.elapsed().as_secs_f64());
    println!("{} passed, {} failed", tally.passed, tally.failed);
    if tally.failed == 0 {
        Ok(())
    } else {
        Err(format!("{} failed", tally.failed))
    }
}

fn step(name: &str) {
    println!("\n==> {name}");
}

/// Sums libtest's `test result: ok. 3 passed; 1 failed; …` lines.
fn parse_cargo_test(output: &str) -> (u64, u64) {
    let mut totals = (0, 0);
    for line in output
        .lines()
        .filter_map(|l| l.trim().strip_prefix("test result: "))
    {
        for part in line.split(';') {
            let mut words = part.split_whitespace().rev();
            let (Some(kind), Some(count)) = (words.next(), words.next()) else {
                continue;
            };
            match (kind, count.parse::<u64>()) {
                ("passed", Ok(n)) => totals.0 += n,
                ("failed", Ok(n)) => totals.1 += n,
                _ => {}
            }
        }
    }
    totals
}

/// Reads the `# pass N`, `# fail M` and `# cancelled K` lines that node's
/// TAP reporter ends with; a cancelled test (its suite's setup failed) failed.
fn parse_node_tap(output: &str) -> (u64, u64) {
    let count = |prefix: &str| {
        output
            .lines()
            .rev()
            .find_map(|l| l.trim().strip_prefix(prefix)?.trim().parse::<u64>().ok())
            .unwrap_or(0)
    };
    (count("# pass"), count("# fail") + count("# cancelled"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cargo_test_lines_are_summed() {
        let out = "test result: ok. 7 passed; 0 failed; 0 ignored\n\
                   test result: FAILED. 2 passed; 1 failed; 0 ignored; 0 measured; 0 filtered out\n";
        assert_eq!(parse_cargo_test(out), (9, 1));
    }

    #[test]
    fn node_tap_counts_are_read() {
        let out = "TAP version 13\nok 1 - a\n# tests 4\n# pass 2\n# fail 1\n# cancelled 1\n";
        assert_eq!(parse_node_tap(out), (2, 2));
    }
}
