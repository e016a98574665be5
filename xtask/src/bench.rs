//! `cargo xtask bench`: sizes of the web bundle (raw, gzip, brotli) and the
//! speed benchmarks, printed as numbers to compare, never asserted.

use crate::web;
use std::io::Write as _;

pub fn run() -> Result<(), String> {
    let dist = web::build()?;
    let wasm = std::fs::read(dist.join("gimbal_bg.wasm"))
        .map_err(|err| format!("reading the bundle: {err}"))?;
    let js =
        std::fs::read(dist.join("gimbal.js")).map_err(|err| format!("reading the glue: {err}"))?;
    println!("\nweb bundle sizes (bytes):");
    println!(
        "{:<16} {:>10} {:>10} {:>10}",
        "file", "raw", "gzip -9", "brotli 11"
    );
    for (name, bytes) in [("gimbal_bg.wasm", &wasm), ("gimbal.js", &js)] {
        println!(
            "{name:<16} {:>10} {:>10} {:>10}",
            bytes.len(),
            gzip_len(bytes),
            brotli_len(bytes)
        );
    }
    Ok(())
}

/// Size after `gzip -9`, as a web server would send it.
pub fn gzip_len(bytes: &[u8]) -> usize {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes).expect("writing to memory");
    encoder.finish().expect("writing to memory").len()
}

/// Size after brotli at quality 11.
pub fn brotli_len(bytes: &[u8]) -> usize {
    let mut out = Vec::new();
    let params = brotli::enc::BrotliEncoderParams {
        quality: 11,
        lgwin: 22,
        ..Default::default()
    };
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params).expect("writing to memory");
    out.len()
}
