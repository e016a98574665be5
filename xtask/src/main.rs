//! `cargo xtask`: Gimbal's build, serve, test and bench commands, one each.

mod bench;
mod bench_posters;
mod bench_start;
mod class;
mod desktop;
mod dist;
mod fuzz;
mod guide;
mod process;
mod python_libraries;
mod serve;
mod setup;
mod sheet;
mod soak;
mod test;
mod timings;
mod web;

use std::process::ExitCode;

const USAGE: &str = "\
Usage: cargo xtask <command>

  serve [--port N] [--class]
                     build the web bundle into dist/ and serve it on http://127.0.0.1:8080/;
                     --class: on the hall's network too, with a class broker (Mosquitto)
  build-web          build the web bundle into dist/ only
  dist [--broker URL]
                     build dist/ to host anywhere: .gz and .br copies, a hosting README;
                     --broker ws(s)://…: the class broker the page uses (its class.json)
  test [--timings]   install what is missing, then run every check and test, and say
                     where the time went (--timings: each test binary and browser suite)
  bench [--baseline REV|none] [--runs N]
                     print the benchmarks: speed ratios, bundle sizes, and the
                     first frame of N cold loads (default 5) beside REV's
                     (default bec4f0d, built once into target/bench-baseline/)
  bench class        300 students on one Mosquitto: every state to every student,
                     latency p50/p99, 300 answers counted, the broker's CPU
  bench start        `cargo xtask serve` in a fresh clone of HEAD, cold then warm: the
                     seconds until the page answers, its first frame in Chromium, and
                     the WebGL2 bundle
  bench posters [--runs N]
                     a notes page's six figures with and without posters, cold on a
                     throttled network, and wasm fetched before the first touch
  bench access [--runs N]
                     the accessibility mirror's cost to a frame of a dragged view
  fuzz [--seconds N] [TARGET…]
                     libFuzzer over every door that takes outside input (all targets,
                     or those named), N seconds each (default 60); findings are kept
                     as regressions in crates/gimbal_fuzz/regressions/
  soak [--minutes N] a scripted student in headless Chromium for N minutes (default 30):
                     every lesson, drags, plays, exercises; JS heap, wasm and GPU
                     process memory each minute (target/soak.json)
  sheet SHEET.toml [-o FILE.zip] [--scorm 1.2|2004]
                     an exercise sheet as a SCORM package for Moodle or ILIAS: the page
                     built, then packed with the sheet (gimbal sheet; default SHEET.zip)
  help               print this help
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => serve::run(&args[1..]),
        Some("build-web") => web::build().map(|_| ()),
        Some("dist") => dist::run(&args[1..]),
        Some("test") => test::run(&args[1..]),
        Some("bench") => bench::run(&args[1..]),
        Some("fuzz") => fuzz::run(&args[1..]),
        Some("soak") => soak::run(&args[1..]),
        Some("sheet") => sheet::run(&args[1..]),
        Some("help" | "--help" | "-h") | None => {
            print!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command `{other}`\n\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}
