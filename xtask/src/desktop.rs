//! The desktop app under a real (virtual) display: `gimbal screenshot` in
//! Xvfb, and a look at the picture it saves.

use crate::process::{self, cargo, root};
use std::path::Path;
use std::process::{Child, Command};
use std::time::{Duration, Instant};

/// Mesa wants a private runtime directory; without one it prints warnings
/// (harmless, but noise in every GPU test's output).
pub fn software_rendering_env(command: &mut Command) {
    let valid = std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| Path::new(&d).is_dir());
    if !valid {
        let dir = std::env::temp_dir().join(format!("gimbal-xdg-{}", std::process::id()));
        let _ = std::fs::create_dir_all(&dir);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            let _ = std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700));
        }
        command.env("XDG_RUNTIME_DIR", dir);
    }
}

/// A virtual X display, stopped on drop.
struct Xvfb {
    child: Child,
    display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start_xvfb() -> Result<Xvfb, String> {
    if !process::have("Xvfb") {
        return Err("Xvfb is not installed (apt-get install xvfb)".into());
    }
    // The first display number without a socket.
    let number = (90..140)
        .find(|n| !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists())
        .ok_or("no free X display number in :90..:139")?;
    let display = format!(":{number}");
    let child = Command::new("Xvfb")
        .args([&display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .map_err(|err| format!("starting Xvfb: {err}"))?;
    let xvfb = Xvfb { child, display };
    let socket = format!("/tmp/.X11-unix/X{number}");
    let deadline = Instant::now() + Duration::from_secs(10);
    while !Path::new(&socket).exists() {
        if Instant::now() > deadline {
            return Err("Xvfb did not start within 10 s".into());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    Ok(xvfb)
}

/// Builds `gimbal`, runs `gimbal screenshot` on a virtual display, and checks
/// that the picture shows the app: its panel and the amber front of the F.
/// The binary is the one `cargo test --workspace` builds for the CLI tests
/// (a plain `cargo build` would rebuild some 40 crates with other features),
/// with `prepare`'s settings (the tests' own, so that nothing rebuilds).
pub fn smoke_test(prepare: fn(&mut Command)) -> Result<(), String> {
    let mut build = cargo();
    build.args(["test", "--workspace", "--no-run"]);
    software_rendering_env(&mut build);
    prepare(&mut build);
    process::run(&mut build)?;
    let xvfb = start_xvfb()?;
    let out_dir = root().join("tests/artifacts/desktop");
    std::fs::create_dir_all(&out_dir)
        .map_err(|err| format!("creating {}: {err}", out_dir.display()))?;
    let shot = out_dir.join("desktop.png");
    let _ = std::fs::remove_file(&shot);
    let mut command = Command::new(process::target_dir().join("debug/gimbal"));
    command
        .arg("screenshot")
        .arg(&shot)
        .env("DISPLAY", &xvfb.display)
        .env_remove("WAYLAND_DISPLAY");
    software_rendering_env(&mut command);
    let mut child = command
        .spawn()
        .map_err(|err| format!("starting gimbal: {err}"))?;
    let deadline = Instant::now() + Duration::from_secs(120);
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|err| err.to_string())? {
            break status;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            return Err("`gimbal screenshot` did not finish within 120 s".into());
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    if !status.success() {
        return Err(format!("`gimbal screenshot` failed ({status})"));
    }
    let image = image::open(&shot)
        .map_err(|err| format!("reading {}: {err}", shot.display()))?
        .to_rgba8();
    let amber = image.pixels().filter(|p| is_amber(p.0)).count();
    let share = amber as f64 / image.pixels().len() as f64;
    println!(
        "xtask: desktop screenshot {}×{}, {:.1}% amber (the F), in {}",
        image.width(),
        image.height(),
        100.0 * share,
        shot.display()
    );
    if share < 0.0025 {
        return Err(format!(
            "the window shows no object: only {amber} amber pixels in {}",
            shot.display()
        ));
    }
    Ok(())
}

/// The lit front face of the F: warm, red over green over blue.
fn is_amber([r, g, b, _]: [u8; 4]) -> bool {
    r > 120 && g > 70 && b < 90 && r > g && g > b + 40
}
