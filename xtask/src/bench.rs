//! `cargo xtask bench`: the speed of gimbal_math against raw glam (criterion,
//! printed as ratios) and the sizes of the web bundle (raw, gzip, brotli).
//! Numbers to compare, never asserted.

use crate::process::{self, cargo};
use crate::web;
use std::io::Write as _;

pub fn run() -> Result<(), String> {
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
    let dist = web::build()?;
    println!("\nweb bundle sizes (bytes; the WebGPU bundle's budget is 1.1 MB gzip, wasm + JS):");
    println!(
        "{:<24} {:>10} {:>10} {:>10}",
        "file", "raw", "gzip -9", "brotli 11"
    );
    for bundle in ["webgpu/", ""] {
        let mut gzip_total = 0;
        for file in ["gimbal_bg.wasm", "gimbal.js"] {
            let path = format!("{bundle}{file}");
            let bytes =
                std::fs::read(dist.join(&path)).map_err(|err| format!("reading {path}: {err}"))?;
            let gzip = gzip_len(&bytes);
            gzip_total += gzip;
            println!(
                "{path:<24} {:>10} {gzip:>10} {:>10}",
                bytes.len(),
                brotli_len(&bytes)
            );
        }
        let name = if bundle.is_empty() {
            "WebGPU + WebGL2"
        } else {
            "WebGPU only"
        };
        println!("{:<24} {:>21}", format!("  {name}, gzip total"), gzip_total);
    }
    Ok(())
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
