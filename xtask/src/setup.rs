//! Installs what the commands need, or says exactly what to install: the
//! wasm target and the standard library's source (rustup), Debian packages
//! (apt) and the npm packages of the page and the browser tests (from their
//! lockfiles).

use crate::process::{self, root};
use std::path::Path;
use std::process::Command;

/// `rustup target add wasm32-unknown-unknown` unless it is there.
pub fn ensure_wasm_target() -> Result<(), String> {
    ensure_in_toolchain(
        "lib/rustlib/wasm32-unknown-unknown",
        "the wasm32-unknown-unknown target",
        &["target", "add", "wasm32-unknown-unknown"],
    )
}

/// `rustup component add rust-src` unless it is there: the standard
/// library's source, which the web bundles are built with (`web.rs`).
pub fn ensure_rust_src() -> Result<(), String> {
    ensure_in_toolchain(
        "lib/rustlib/src/rust/library/Cargo.lock",
        "the rust-src component",
        &["component", "add", "rust-src"],
    )
}

/// `rustup ARGS` unless `part` (a path in the toolchain's folder) is there;
/// `what` names it in messages.
fn ensure_in_toolchain(part: &str, what: &str, rustup_args: &[&str]) -> Result<(), String> {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|err| format!("rustc: {err}"))?;
    let sysroot = String::from_utf8_lossy(&sysroot.stdout).trim().to_owned();
    if Path::new(&sysroot).join(part).exists() {
        return Ok(());
    }
    if !process::have("rustup") {
        return Err(format!(
            "{what} is missing and rustup is not installed to add it"
        ));
    }
    println!("xtask: adding {what}…");
    process::run(Command::new("rustup").args(rustup_args))
}

/// `rustup component add rustfmt clippy` unless `cargo fmt` and `cargo clippy` run.
pub fn ensure_rust_components() -> Result<(), String> {
    let works = |tool: &str| {
        crate::process::cargo()
            .args([tool, "--version"])
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if works("fmt") && works("clippy") {
        return Ok(());
    }
    if !process::have("rustup") {
        return Err(
            "cargo fmt or cargo clippy is missing and rustup is not installed to add them".into(),
        );
    }
    println!("xtask: adding the rustfmt and clippy components…");
    process::run(Command::new("rustup").args(["component", "add", "rustfmt", "clippy"]))
}

/// A Debian package and how to tell it is installed.
struct AptNeed {
    package: &'static str,
    present: fn() -> bool,
}

fn lavapipe_present() -> bool {
    std::fs::read_dir("/usr/share/vulkan/icd.d").is_ok_and(|dir| {
        dir.filter_map(Result::ok)
            .any(|e| e.file_name().to_string_lossy().starts_with("lvp_icd"))
    })
}

fn libvulkan_present() -> bool {
    [
        "/usr/lib/x86_64-linux-gnu/libvulkan.so.1",
        "/usr/lib/aarch64-linux-gnu/libvulkan.so.1",
        "/usr/lib/libvulkan.so.1",
    ]
    .iter()
    .any(|p| Path::new(p).exists())
}

const APT_NEEDS: &[AptNeed] = &[
    AptNeed {
        package: "chromium",
        present: || process::have("chromium"),
    },
    AptNeed {
        package: "mesa-vulkan-drivers",
        present: lavapipe_present,
    },
    AptNeed {
        package: "libvulkan1",
        present: libvulkan_present,
    },
    AptNeed {
        package: "xvfb",
        present: || process::have("Xvfb"),
    },
    AptNeed {
        package: "xauth",
        present: || process::have("xauth"),
    },
    // Class mode's broker: `serve --class` and the class tests start it.
    AptNeed {
        package: "mosquitto",
        present: || {
            std::path::Path::new("/usr/sbin/mosquitto").exists() || process::have("mosquitto")
        },
    },
    // `pdftoppm`: the print test looks at the notes page's PDF as pictures.
    AptNeed {
        package: "poppler-utils",
        present: || process::have("pdftoppm"),
    },
    // `xmllint`: the exercise sheets' SCORM manifests are validated
    // against the schemas they carry.
    AptNeed {
        package: "libxml2-utils",
        present: || process::have("xmllint"),
    },
    // The library tests (`gimbal code --program`): glm and Eigen built with
    // g++, GLSL checked by glslangValidator, mathutils built for the venv.
    AptNeed {
        package: "g++",
        present: || process::have("g++"),
    },
    AptNeed {
        package: "libglm-dev",
        present: || Path::new("/usr/include/glm/glm.hpp").is_file(),
    },
    AptNeed {
        package: "libeigen3-dev",
        present: || Path::new("/usr/include/eigen3/Eigen/Geometry").is_file(),
    },
    AptNeed {
        package: "glslang-tools",
        present: || process::have("glslangValidator"),
    },
    AptNeed {
        package: "python3-venv",
        present: || python_has("import ensurepip"),
    },
    AptNeed {
        package: "python3-dev",
        present: || {
            python_has(
                "import os, sysconfig; assert os.path.isfile(sysconfig.get_paths()['include'] + '/Python.h')",
            )
        },
    },
    BINARYEN,
];

/// Whether `python3 -c code` succeeds.
fn python_has(code: &str) -> bool {
    Command::new("python3")
        .args(["-c", code])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|status| status.success())
}

/// Every bundle that ships is optimised: wasm-opt saves about 0.25 MB gzip.
const BINARYEN: AptNeed = AptNeed {
    package: "binaryen",
    present: || process::have("wasm-opt"),
};

/// Installs the missing Debian packages with apt-get (as root), or explains.
pub fn ensure_apt_packages() -> Result<(), String> {
    install_missing(APT_NEEDS)
}

/// Installs `wasm-opt` (Debian's binaryen) if it is missing, as every web
/// build needs it: `serve`'s first run too.
pub fn ensure_wasm_opt() -> Result<(), String> {
    install_missing(&[BINARYEN])
}

/// Installs a C++ compiler (Debian's g++) if there is none: `cargo xtask
/// fuzz` builds libFuzzer from its C++ sources.
pub fn ensure_cxx() -> Result<(), String> {
    install_missing(&[AptNeed {
        package: "g++",
        present: || process::have("c++") || process::have("g++"),
    }])
}

/// Installs those of `needs` that are missing with apt-get (as root), or explains.
fn install_missing(needs: &[AptNeed]) -> Result<(), String> {
    let missing: Vec<&str> = needs
        .iter()
        .filter(|n| !(n.present)())
        .map(|n| n.package)
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let list = missing.join(" ");
    if !process::have("apt-get") {
        return Err(format!(
            "missing system packages: {list}; install them with your package manager"
        ));
    }
    let sudo = if process::is_root() {
        None
    } else if process::have("sudo") {
        Some("sudo")
    } else {
        return Err(format!(
            "missing system packages; run as root: apt-get install {list}"
        ));
    };
    println!("xtask: installing {list} with apt-get…");
    let apt = |args: &[&str]| {
        let mut command = match sudo {
            Some(sudo) => {
                let mut c = Command::new(sudo);
                c.arg("apt-get");
                c
            }
            None => Command::new("apt-get"),
        };
        command.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        command
    };
    process::run(&mut apt(&["update", "-qq"]))?;
    let mut install = apt(&["install", "-y", "-qq", "--no-install-recommends"]);
    install.args(&missing);
    process::run(&mut install)
        .map_err(|err| format!("{err}\nInstall by hand: apt-get install {list}"))
}

/// `npm ci` in `web/vendor` unless mqtt.js and lean-qr are there: class
/// mode's client and QR encoder, which the page loads only when a room is
/// joined or opened.
pub fn ensure_web_vendor() -> Result<std::path::PathBuf, String> {
    let dir = root().join("web/vendor");
    let modules = ["mqtt/dist/mqtt.esm.js", "lean-qr/index.mjs"];
    if modules
        .iter()
        .all(|m| dir.join("node_modules").join(m).is_file())
    {
        return Ok(dir);
    }
    if !process::have("npm") {
        return Err("the page's mqtt.js comes from npm: apt-get install nodejs npm".into());
    }
    println!("xtask: installing the page's npm packages (npm ci in web/vendor)…");
    process::run(
        Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&dir),
    )?;
    Ok(dir)
}

/// The browser tests' folder.
pub fn browser_tests_dir() -> std::path::PathBuf {
    root().join("tests/browser")
}

/// `npm ci` in `tests/browser` unless its lockfile's packages are installed.
pub fn ensure_npm_packages() -> Result<(), String> {
    let dir = browser_tests_dir();
    if npm_dependencies_installed(&dir) {
        return Ok(());
    }
    if !process::have("npm") || !process::have("node") {
        return Err("the browser tests need Node.js and npm: apt-get install nodejs npm".into());
    }
    println!("xtask: installing the browser tests' npm packages (npm ci)…");
    process::run(
        Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&dir),
    )
}

/// Whether every dependency that `dir`'s package.json names is installed
/// at the version it names (the lockfile's, as the versions are exact).
fn npm_dependencies_installed(dir: &Path) -> bool {
    let read = |path: std::path::PathBuf| -> Option<serde_json::Value> {
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
    };
    let Some(manifest) = read(dir.join("package.json")) else {
        return false;
    };
    let Some(dependencies) = manifest["dependencies"].as_object() else {
        return false;
    };
    dependencies.iter().all(|(name, version)| {
        read(dir.join("node_modules").join(name).join("package.json"))
            .is_some_and(|installed| installed["version"] == *version)
    })
}
