//! Builds the web bundles into `dist/`: for each, wasm (size-oriented `web`
//! profile), its JS glue (wasm-bindgen, as a library) and `wasm-opt -Oz`
//! (`GIMBAL_WASM_OPT=off` skips it, for quicker rebuilds); then the page's
//! files. `dist/` holds the bundle with WebGL2 (and WebGPU) and
//! `dist/webgpu/` the smaller WebGPU-only one, which is also built with wasm
//! SIMD.

use crate::process::{self, cargo, root};
use crate::setup;
use std::path::PathBuf;
use std::process::Command;

/// The folder `serve` and the browser tests use.
pub fn dist_dir() -> PathBuf {
    root().join("dist")
}

/// One of the two web bundles, built from the same source.
struct Bundle {
    /// `webgl2` or `webgpu`: the name of its wasm in `target/` and in messages.
    name: &'static str,
    /// Its folder in `dist/` (`""`: the top).
    dir: &'static str,
    /// Whether it carries the WebGL2 fallback (gimbal_app's default `webgl`
    /// feature); the WebGPU-only bundle leaves out naga and wgpu-core.
    webgl: bool,
    /// Whether it is built with wasm SIMD (`+simd128`). Every browser with
    /// WebGPU runs SIMD, and with it epaint's glyph rasteriser (vello_cpu on
    /// fearless_simd) drops its scalar fallback: 1.3 MB of code, about
    /// 0.23 MB gzip. The fallback bundle stays without, for browsers from
    /// before SIMD (Safari before 16.4); the loader checks for SIMD too.
    simd: bool,
}

/// The page loads `webgpu/` when the browser gives it a WebGPU adapter, the
/// top bundle (WebGPU and WebGL2) otherwise (`web/loader.js`).
const BUNDLES: [Bundle; 2] = [
    Bundle {
        name: "webgl2",
        dir: "",
        webgl: true,
        simd: false,
    },
    Bundle {
        name: "webgpu",
        dir: "webgpu",
        webgl: false,
        simd: true,
    },
];

/// Builds everything into `dist/` and returns its path.
pub fn build() -> Result<PathBuf, String> {
    setup::ensure_wasm_target()?;
    let dist = dist_dir();
    if dist.exists() {
        std::fs::remove_dir_all(&dist)
            .map_err(|err| format!("clearing {}: {err}", dist.display()))?;
    }
    for bundle in &BUNDLES {
        build_bundle(bundle, &dist.join(bundle.dir))?;
    }
    for (from, to) in [
        ("index.html", "index.html"),
        ("web/embed.html", "embed.html"),
        ("web/loader.js", "loader.js"),
        ("web/bundle.js", "bundle.js"),
        ("web/words.js", "words.js"),
        ("web/gimbal-embed.js", "gimbal-embed.js"),
        ("web/embed-page.js", "embed-page.js"),
        ("web/examples/notes.html", "examples/notes.html"),
        ("web/examples/notes.js", "examples/notes.js"),
        ("web/examples/notes.css", "examples/notes.css"),
        ("web/gimbal.css", "gimbal.css"),
        ("web/favicon.svg", "favicon.svg"),
        ("web/sw.js", "sw.js"),
        ("web/class.js", "class.js"),
        ("web/manifest.webmanifest", "manifest.webmanifest"),
    ] {
        let to = dist.join(to);
        if let Some(folder) = to.parent() {
            std::fs::create_dir_all(folder)
                .map_err(|err| format!("creating {}: {err}", folder.display()))?;
        }
        std::fs::copy(root().join(from), &to).map_err(|err| format!("copying {from}: {err}"))?;
    }
    // mqtt.js and lean-qr, with their licences, loaded only by class mode
    // (`class.js`).
    let vendor = setup::ensure_web_vendor()?.join("node_modules");
    std::fs::create_dir_all(dist.join("vendor"))
        .map_err(|err| format!("creating dist/vendor: {err}"))?;
    for (from, to) in [
        ("mqtt/dist/mqtt.esm.js", "vendor/mqtt.esm.js"),
        ("mqtt/LICENSE.md", "vendor/mqtt.LICENSE.md"),
        // `.js`, not `.mjs`: every static host sends `.js` as JavaScript,
        // which a module script must be.
        ("lean-qr/index.mjs", "vendor/lean-qr.js"),
        ("lean-qr/LICENSE", "vendor/lean-qr.LICENSE"),
    ] {
        std::fs::copy(vendor.join(from), dist.join(to))
            .map_err(|err| format!("copying {from}: {err}"))?;
    }
    Ok(dist)
}

/// One bundle's wasm, optimised, and its JS glue, into `out`.
fn build_bundle(bundle: &Bundle, out: &std::path::Path) -> Result<(), String> {
    println!("xtask: building the {} wasm (profile `web`)…", bundle.name);
    let mut build = cargo();
    build.args([
        "rustc",
        "--package",
        "gimbal_app",
        "--lib",
        "--crate-type",
        "cdylib",
        "--target",
        "wasm32-unknown-unknown",
        "--profile",
        "web",
    ]);
    if !bundle.webgl {
        build.arg("--no-default-features");
    }
    // Each bundle builds in a folder of its own: other compiler flags, and
    // neither relinks when only the other's inputs changed.
    let target = process::target_dir().join(format!("web-{}", bundle.name));
    build.arg("--target-dir").arg(&target);
    if bundle.simd {
        build.env("CARGO_ENCODED_RUSTFLAGS", with_simd_flag());
    }
    process::run(&mut build)?;
    let wasm = target.join("wasm32-unknown-unknown/web/gimbal_app.wasm");
    std::fs::create_dir_all(out).map_err(|err| format!("creating {}: {err}", out.display()))?;
    // wasm-opt runs on rustc's output, before wasm-bindgen adds its externref
    // table: Debian's binaryen 108 corrupts that table when it optimises
    // after ("WebAssembly.Table.set(): Argument 1 is invalid for table").
    let optimised = wasm.with_extension("opt.wasm");
    let bindgen_input = if std::env::var("GIMBAL_WASM_OPT").is_ok_and(|v| v == "off") {
        println!("xtask: GIMBAL_WASM_OPT=off, bundle left unoptimised");
        &wasm
    } else if is_newer(&optimised, &wasm) {
        println!("xtask: wasm unchanged, reusing its wasm-opt output");
        &optimised
    } else if process::have("wasm-opt") {
        println!("xtask: wasm-opt -Oz…");
        let mut command = Command::new("wasm-opt");
        command
            .arg("-Oz")
            .args(WASM_FEATURES)
            .args(bundle.simd.then_some("--enable-simd"))
            .arg(&wasm)
            .arg("-o")
            .arg(&optimised);
        if let Err(err) = process::run(&mut command) {
            // A partial output must not pass for a finished one next time.
            let _ = std::fs::remove_file(&optimised);
            return Err(err);
        }
        &optimised
    } else {
        println!(
            "xtask: WARNING: wasm-opt not found: the bundle is left unoptimised, about 0.25 MB gzip larger (apt-get install binaryen)"
        );
        &wasm
    };
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(bindgen_input)
        .out_name("gimbal")
        .web(true)
        .map_err(|err| format!("wasm-bindgen: {err}"))?
        // Keep `init()`'s default URL of the wasm file (the CLI's default too).
        .omit_default_module_path(false)
        .typescript(false)
        .generate(out)
        .map_err(|err| format!("wasm-bindgen on {}: {err}", bindgen_input.display()))?;
    let size = std::fs::metadata(out.join("gimbal_bg.wasm"))
        .map(|m| m.len())
        .unwrap_or(0);
    println!(
        "xtask: {} bundle in {} ({:.2} MB of wasm)",
        bundle.name,
        out.display(),
        size as f64 / 1e6
    );
    Ok(())
}

/// The rustflags of the environment with `-Ctarget-feature=+simd128` added,
/// as `CARGO_ENCODED_RUSTFLAGS` (which takes precedence over `RUSTFLAGS`).
fn with_simd_flag() -> String {
    let mut flags: Vec<String> = match std::env::var("CARGO_ENCODED_RUSTFLAGS") {
        Ok(encoded) if !encoded.is_empty() => encoded.split('\x1f').map(str::to_owned).collect(),
        _ => std::env::var("RUSTFLAGS")
            .unwrap_or_default()
            .split_whitespace()
            .map(str::to_owned)
            .collect(),
    };
    flags.push("-Ctarget-feature=+simd128".to_owned());
    flags.join("\x1f")
}

/// Whether `a` exists and was written after `b`.
fn is_newer(a: &std::path::Path, b: &std::path::Path) -> bool {
    let modified = |p: &std::path::Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    matches!((modified(a), modified(b)), (Some(a), Some(b)) if a > b)
}

/// The wasm features rustc emits for wasm32-unknown-unknown, which wasm-opt
/// must be told it may keep.
const WASM_FEATURES: &[&str] = &[
    "--enable-bulk-memory",
    "--enable-mutable-globals",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-reference-types",
    "--enable-multivalue",
];
