//! libFuzzer's entry: `GIMBAL_FUZZ_TARGET=link fuzz CORPUS…` runs one
//! target of [`gimbal_fuzz::TARGETS`]. Built and run by `cargo xtask fuzz`,
//! with coverage instrumentation on the stable toolchain.

// libfuzzer-sys's macro exports the C entry point libFuzzer calls.
#![allow(unsafe_code)]
#![no_main]

use std::sync::OnceLock;

/// The target named by `GIMBAL_FUZZ_TARGET`, read once.
fn chosen() -> fn(&[u8]) {
    static RUN: OnceLock<fn(&[u8])> = OnceLock::new();
    *RUN.get_or_init(|| {
        let name = std::env::var("GIMBAL_FUZZ_TARGET").unwrap_or_default();
        match gimbal_fuzz::target(&name) {
            Some(target) => target.run,
            None => {
                let names: Vec<_> = gimbal_fuzz::TARGETS.iter().map(|t| t.name).collect();
                eprintln!(
                    "GIMBAL_FUZZ_TARGET={name:?} names no target; the targets: {}",
                    names.join(", ")
                );
                std::process::exit(2);
            }
        }
    })
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| chosen()(data));
