//! `cargo xtask test`: every check and test, on a fresh machine too.
//!
//! Steps: install what is missing; fmt; the tests' build, linted by clippy
//! as it compiles; the cargo tests (unit, doc, shader validation, GPU
//! parity, golden images, app snapshots, the fuzz targets' short pass), the
//! desktop app under Xvfb and clippy for wasm32, while the web bundles build
//! at a low priority from the start and the browser suites and a one-minute
//! soak, three at a time, follow them at once (beside the cargo steps when
//! the bundles were up to date). It runs every step even
//! after a failure, then prints where the time went (`--timings`: each test
//! binary and browser suite too) and ends with the line `N passed, M failed`.

use crate::desktop;
use crate::process::{self, cargo, root, target_dir};
use crate::timings::{self, Timings};
use crate::{setup, web};
use std::process::Command;
use std::time::{Duration, Instant};

const USAGE: &str = "usage: cargo xtask test [--timings]";

/// The browser suites, each run by node's test runner in a process of its
/// own (so that each one's time is known), the longest first.
const BROWSER_SUITES: [&str; 9] = [
    "e2e.test.mjs",
    "lessons.test.mjs",
    "embed.test.mjs",
    "links.test.mjs",
    "class.test.mjs",
    "access.test.mjs",
    "reliability.test.mjs",
    "slides.test.mjs",
    "poster.test.mjs",
];

/// How many browser suites (and the soak) run at once. A suite waits on its
/// pages most of the time (alone, one keeps about 40 % of a core busy), so
/// three side by side take a third of the time on two cores; each has its
/// own browsers and servers on free ports.
const BROWSER_WORKERS: usize = 3;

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

pub fn run(args: &[String]) -> Result<(), String> {
    let detailed = match args {
        [] => false,
        [flag] if flag == "--timings" => true,
        _ => return Err(USAGE.into()),
    };
    let started = Instant::now();
    let mut tally = Tally::default();
    let mut time = Timings::default();
    step("setup");
    time.time("setup (what is missing installed)", || {
        tally.check("setup: rustfmt and clippy", setup::ensure_rust_components());
        tally.check("setup: wasm32 target", setup::ensure_wasm_target());
        tally.check("setup: system packages", setup::ensure_apt_packages());
        tally.check("setup: npm packages", setup::ensure_npm_packages());
    });
    let python = time.time(
        "setup: the library tests' Python",
        crate::python_libraries::ensure,
    );
    let python = match python {
        Ok(python) => Some(python),
        Err(err) => {
            tally.check(
                "setup: the library tests' Python (numpy, scipy, mathutils)",
                Err(err),
            );
            None
        }
    };

    step("cargo fmt --check");
    let fmt = time.time("cargo fmt --check", || {
        process::run(cargo().args(["fmt", "--all", "--check"]))
    });
    tally.check("fmt", fmt);

    // The web bundles build from the start, at the lowest priority: the
    // tests' build and the tests themselves leave a core idle much of the
    // time (a link, a crate that others wait for, a test binary with one
    // long test), which the bundles take, and they are on the critical path
    // (the browser tests wait for them). The browser step follows them in
    // the same thread: when the bundles are up to date (nothing changed), it
    // runs beside the cargo steps and takes the CPU they leave.
    let browser = std::thread::spawn(move || browser_step(started));

    // The workspace's crates are compiled once, for the tests, by
    // clippy-driver, which lints them as it compiles (`cargo clippy` would
    // check every dependency first, then the tests compile it again).
    step("clippy (native) and the tests' build");
    let mut build = cargo();
    build.args(["test", "--workspace", "--all-targets", "--no-run"]);
    let lints = time.time("clippy (native) and the tests' build", || {
        process::run(linted(&mut build, Lints::Deny))
    });
    // A lint refused: the tests still run, built with the lints as warnings.
    let lints_then = if lints.is_ok() {
        Lints::Deny
    } else {
        Lints::Warn
    };
    tally.check("clippy native (and the tests' build)", lints);

    step(
        "cargo test (unit, doc, shaders, GPU parity, golden images, app snapshots, fuzz short pass)",
    );
    let mut test = cargo();
    test.args(["test", "--workspace", "--no-fail-fast"]);
    desktop::software_rendering_env(&mut test);
    if let Some(python) = &python {
        test.env("GIMBAL_PYTHON", python);
    }
    let tested = time.time("cargo test", || {
        process::run_capturing(linted(&mut test, lints_then))
    });
    if let Ok((_, output)) = &tested {
        time.add_parts(timings::cargo_test_binaries(output));
    }
    tally.counted("cargo test", tested, parse_cargo_test);

    step("desktop app under Xvfb");
    let prepare: fn(&mut Command) = match lints_then {
        Lints::Deny => |c| {
            linted(c, Lints::Deny);
        },
        Lints::Warn => |c| {
            linted(c, Lints::Warn);
        },
    };
    let desktop = time.time("desktop app under Xvfb", || desktop::smoke_test(prepare));
    tally.check("desktop app", desktop);

    step("clippy (wasm32)");
    let wasm_lints = time.time("clippy (wasm32)", || {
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
        ]))
    });
    tally.check("clippy wasm32", wasm_lints);

    step("web bundles and browser tests (built and run meanwhile)");
    let waited = Instant::now();
    let browser = browser.join().unwrap_or_else(|_| BrowserStep {
        bundles: Err("the bundles' build or the browser step panicked".into()),
        bundles_took: Duration::ZERO,
        browser_took: Duration::ZERO,
        finished: None,
    });
    time.record(
        &format!(
            "web bundles, in the background from the start (after the cargo steps, the browser step ran {:.0} s more)",
            waited.elapsed().as_secs_f64()
        ),
        browser.bundles_took,
    );
    match (browser.bundles, browser.finished) {
        (Err(err), _) => tally.check("web bundle", Err(err)),
        (Ok(()), None) => tally.check(
            "browser tests",
            Err("Chromium is not installed: apt-get install chromium".into()),
        ),
        (Ok(()), Some(finished)) => {
            time.record(
                &format!(
                    "browser tests and the soak, {BROWSER_WORKERS} at a time, from {:.0} s after the start (beside the cargo steps until they end)",
                    browser.bundles_took.as_secs_f64()
                ),
                browser.browser_took,
            );
            let mut parts = Vec::new();
            for (job, result, took) in finished {
                match job {
                    BrowserJob::Suite(_) | BrowserJob::Sheets => tally.counted(
                        &format!("browser tests ({})", job.name()),
                        result,
                        parse_node_tap,
                    ),
                    BrowserJob::Soak => tally.check(
                        "soak",
                        result.and_then(|(success, _)| {
                            if success {
                                Ok(())
                            } else {
                                Err("a one-minute lecture failed".into())
                            }
                        }),
                    ),
                }
                parts.push((job.name().to_owned(), took));
            }
            time.add_parts(parts);
            println!(
                "xtask: browser screenshots in {}",
                root().join("tests/artifacts/browser").display()
            );
        }
    }

    println!("\n{}", "=".repeat(72));
    print!("{}", time.table(started.elapsed(), detailed));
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

/// What the thread of the bundles and the browser tests did.
struct BrowserStep {
    /// Whether the bundles were built.
    bundles: Result<(), String>,
    /// From the run's start until the bundles were built (and the browser
    /// jobs began).
    bundles_took: Duration,
    browser_took: Duration,
    /// Each browser job's result, in the order listed; `None` if Chromium
    /// is not installed.
    finished: Option<Vec<Finished>>,
}

/// Builds the web bundles in the background, then runs the browser suites
/// and the soak on them; `from_start` is when the run began.
fn browser_step(from_start: Instant) -> BrowserStep {
    let built = web::build_as(web::Build::Background);
    let bundles_took = from_start.elapsed();
    let started = Instant::now();
    let (bundles, finished) = match built {
        Ok(_) if !process::have("chromium") => (Ok(()), None),
        Ok(dist) => {
            println!("\nxtask: the bundles are built: the browser tests start");
            let artifacts = root().join("tests/artifacts/browser");
            (Ok(()), Some(run_browser_jobs(&dist, &artifacts)))
        }
        Err(err) => (Err(err), None),
    };
    BrowserStep {
        bundles,
        bundles_took,
        browser_took: started.elapsed(),
        finished,
    }
}

/// One process of the browser step.
#[derive(Clone, Copy)]
enum BrowserJob {
    Suite(&'static str),
    /// The exercise sheets in an LMS (`sheet.test.mjs`): it packs them with
    /// the `gimbal` binary, built first (the tests' build makes the same,
    /// so this waits for it, or finds it made).
    Sheets,
    /// A one-minute lecture (`cargo xtask soak --minutes 1`).
    Soak,
}

impl BrowserJob {
    fn name(self) -> &'static str {
        match self {
            Self::Suite(suite) => suite,
            Self::Sheets => "sheet.test.mjs",
            Self::Soak => "a one-minute lecture (soak.mjs)",
        }
    }

    fn command(self, dist: &std::path::Path, artifacts: &std::path::Path) -> Command {
        match self {
            Self::Suite(_) | Self::Sheets => {
                let mut node = Command::new("node");
                node.args(["--test", "--test-reporter=tap", self.name()])
                    .current_dir(setup::browser_tests_dir())
                    .env("GIMBAL_DIST", dist)
                    .env("GIMBAL_ARTIFACTS", artifacts)
                    .env("GIMBAL_BIN", target_dir().join("debug/gimbal"));
                node
            }
            Self::Soak => crate::soak::soak_command(dist, 1),
        }
    }

    /// Runs it: its success and output.
    fn run(
        self,
        dist: &std::path::Path,
        artifacts: &std::path::Path,
    ) -> Result<(bool, String), String> {
        if let Self::Sheets = self {
            let mut build = cargo();
            build.args(["build", "--package", "gimbal_app", "--bin", "gimbal"]);
            let (built, output) = process::run_quietly(linted(&mut build, Lints::Deny))?;
            if !built {
                return Ok((false, format!("building the gimbal binary:\n{output}")));
            }
        }
        process::run_quietly(&mut self.command(dist, artifacts))
    }
}

/// What a browser job said (success and its output) and how long it took.
type Finished = (BrowserJob, Result<(bool, String), String>, Duration);

/// Runs the soak and the browser suites, [`BROWSER_WORKERS`] at a time (the
/// soak, the longest, first), printing each one's output whole when it ends;
/// returns them in the order they were listed.
fn run_browser_jobs(dist: &std::path::Path, artifacts: &std::path::Path) -> Vec<Finished> {
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let jobs: Vec<BrowserJob> = std::iter::once(BrowserJob::Soak)
        .chain(BROWSER_SUITES.into_iter().map(BrowserJob::Suite))
        .chain(std::iter::once(BrowserJob::Sheets))
        .collect();
    let next = AtomicUsize::new(0);
    let results: Vec<Mutex<Option<Finished>>> = jobs.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..BROWSER_WORKERS {
            scope.spawn(|| {
                loop {
                    let index = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&job) = jobs.get(index) else { break };
                    let started = Instant::now();
                    let result = job.run(dist, artifacts);
                    let took = started.elapsed();
                    if let Ok((_, output)) = &result {
                        print!(
                            "\n--- {} ({:.0} s)\n{output}",
                            job.name(),
                            took.as_secs_f64()
                        );
                    }
                    if let Ok(mut slot) = results[index].lock() {
                        *slot = Some((job, result, took));
                    }
                }
            });
        }
    });
    // A job whose worker died is a failure, not a job left out.
    jobs.into_iter()
        .zip(results)
        .map(|(job, slot)| {
            slot.into_inner().ok().flatten().unwrap_or((
                job,
                Err("its worker stopped before it ended".into()),
                Duration::ZERO,
            ))
        })
        .collect()
}

/// Whether clippy's warnings fail the build.
#[derive(Clone, Copy)]
enum Lints {
    Deny,
    Warn,
}

/// `command` (a cargo build of the workspace) with clippy-driver as the
/// compiler of the workspace's own crates (`RUSTC_WORKSPACE_WRAPPER`, as
/// `cargo clippy` runs it; dependencies are compiled by rustc as always and
/// keep their artifacts), and clippy's arguments as it takes them.
fn linted(command: &mut Command, lints: Lints) -> &mut Command {
    let driver = Command::new("rustup")
        .args(["which", "clippy-driver"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map_or_else(
            || "clippy-driver".to_owned(),
            |o| String::from_utf8_lossy(&o.stdout).trim().to_owned(),
        );
    let args = match lints {
        Lints::Deny => "-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__",
        Lints::Warn => "",
    };
    command
        .env("RUSTC_WORKSPACE_WRAPPER", driver)
        .env("CLIPPY_ARGS", args)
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
