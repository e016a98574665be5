//! `cargo xtask bench start`: a newcomer's first command, timed. The
//! checkout's HEAD is cloned into a temporary folder, `cargo xtask serve`
//! runs there with nothing built (cargo's registry may be warm), and the
//! benchmark reports the seconds until the page answers, until headless
//! Chromium (WebGPU on SwiftShader) has drawn its first frame, and until
//! the WebGL2 bundle is ready too; then the same for a second `serve` in
//! that clone, with nothing changed (warm).

use crate::process::{self, root};
use crate::setup;
use std::io::{BufRead as _, BufReader, Read as _, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

/// A page that has not answered by then has failed.
const PAGE_TIMEOUT: Duration = Duration::from_secs(1800);

/// What one `serve` took, in seconds after its start.
struct Start {
    answered: f64,
    first_frame: f64,
    fallback_ready: Option<f64>,
}

pub fn run(args: &[String]) -> Result<(), String> {
    if !args.is_empty() {
        return Err("usage: cargo xtask bench start".into());
    }
    setup::ensure_apt_packages()?;
    setup::ensure_npm_packages()?;
    let folder = std::env::temp_dir().join(format!("gimbal-bench-start-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    let clone = folder.join("gimbal");
    println!(
        "xtask: cloning {} (its HEAD: uncommitted changes are not in it) into {}…",
        root().display(),
        clone.display()
    );
    process::run(
        Command::new("git")
            .arg("clone")
            .arg("--quiet")
            .arg(root())
            .arg(&clone),
    )?;
    let result = (|| {
        let cold = start(&clone)?;
        let warm = start(&clone)?;
        Ok::<_, String>((cold, warm))
    })();
    let _ = std::fs::remove_dir_all(&folder);
    let (cold, warm) = result?;
    let shown = |s: Option<f64>| s.map_or("–".to_owned(), |s| format!("{s:.0} s"));
    println!(
        "\n`cargo xtask serve` in a fresh clone, this machine ({} cores):",
        cores()
    );
    println!("{:<34} {:>10} {:>10}", "", "cold", "warm");
    println!(
        "{:<34} {:>8.0} s {:>8.0} s",
        "the page answers", cold.answered, warm.answered
    );
    println!(
        "{:<34} {:>8.0} s {:>8.0} s",
        "first frame (Chromium, WebGPU)", cold.first_frame, warm.first_frame
    );
    println!(
        "{:<34} {:>10} {:>10}",
        "the WebGL2 bundle ready too",
        shown(cold.fallback_ready),
        shown(warm.fallback_ready)
    );
    Ok(())
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
}

/// One `cargo xtask serve` in `clone`, timed, then stopped.
fn start(clone: &Path) -> Result<Start, String> {
    let port = free_port()?;
    println!(
        "\nxtask: `cargo xtask serve --port {port}` in {}…",
        clone.display()
    );
    let started = Instant::now();
    let started_at = SystemTime::now();
    let mut serve = Serve::spawn(clone, port)?;
    let answered = wait_for_page(port, &mut serve)?;
    println!(
        "xtask: the page answered after {:.0} s",
        answered.as_secs_f64()
    );
    let url = format!("http://127.0.0.1:{port}/");
    let output = Command::new("node")
        .args(["start_bench.mjs", &url, "webgpu"])
        .current_dir(setup::browser_tests_dir())
        .output()
        .map_err(|err| format!("running start_bench.mjs: {err}"))?;
    if !output.status.success() {
        return Err(format!(
            "start_bench.mjs failed: {}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    let report: serde_json::Value = serde_json::from_slice(&output.stdout)
        .map_err(|err| format!("start_bench.mjs printed no JSON ({err})"))?;
    let first_frame_ms = report["firstFrameAtMs"]
        .as_f64()
        .ok_or("no firstFrameAtMs")?;
    let start_ms = started_at
        .duration_since(UNIX_EPOCH)
        .map_err(|err| err.to_string())?
        .as_secs_f64()
        * 1000.0;
    let first_frame = (first_frame_ms - start_ms) / 1000.0;
    println!("xtask: first frame after {first_frame:.0} s; waiting for the WebGL2 bundle…");
    let fallback_ready = serve.wait_for_fallback(started + PAGE_TIMEOUT);
    Ok(Start {
        answered: answered.as_secs_f64(),
        first_frame,
        fallback_ready: fallback_ready.map(|at| at.duration_since(started).as_secs_f64()),
    })
}

fn free_port() -> Result<u16, String> {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|listener| listener.local_addr())
        .map(|address| address.port())
        .map_err(|err| format!("no free port: {err}"))
}

/// A running `cargo xtask serve` in its own process group (cargo, the
/// xtask it runs and the WebGL2 build after it), stopped whole on drop.
struct Serve {
    child: Child,
    /// When the WebGL2 bundle was ready, as serve's output says.
    fallback: mpsc::Receiver<Instant>,
    log: PathBuf,
}

impl Serve {
    fn spawn(clone: &Path, port: u16) -> Result<Self, String> {
        use std::os::unix::process::CommandExt as _;
        let log = clone.join("target/bench-start-serve.log");
        std::fs::create_dir_all(clone.join("target"))
            .map_err(|err| format!("creating the clone's target: {err}"))?;
        let mut child = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
            .args(["xtask", "serve", "--port", &port.to_string()])
            .current_dir(clone)
            .env_remove("CARGO_TARGET_DIR")
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .process_group(0)
            .spawn()
            .map_err(|err| format!("starting cargo xtask serve: {err}"))?;
        let (tell, fallback) = mpsc::channel();
        let stdout = child.stdout.take().ok_or("no stdout")?;
        let stderr = child.stderr.take().ok_or("no stderr")?;
        for (stream, tell) in [
            (
                Box::new(stdout) as Box<dyn std::io::Read + Send>,
                Some(tell),
            ),
            (Box::new(stderr), None),
        ] {
            let mut file = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(&log)
                .map_err(|err| format!("opening {}: {err}", log.display()))?;
            std::thread::spawn(move || {
                for line in BufReader::new(stream).lines().map_while(Result::ok) {
                    let _ = writeln!(file, "{line}");
                    if line.contains("the WebGL2 bundle is ready")
                        && let Some(tell) = &tell
                    {
                        let _ = tell.send(Instant::now());
                    }
                }
            });
        }
        Ok(Self {
            child,
            fallback,
            log,
        })
    }

    /// Whether serve has stopped, with the end of its output.
    fn stopped(&mut self) -> Option<String> {
        let status = self.child.try_wait().ok().flatten()?;
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        Some(format!(
            "cargo xtask serve stopped ({status}):\n{}",
            lines[lines.len().saturating_sub(30)..].join("\n")
        ))
    }

    fn wait_for_fallback(&mut self, deadline: Instant) -> Option<Instant> {
        self.fallback
            .recv_timeout(deadline.saturating_duration_since(Instant::now()))
            .ok()
    }
}

impl Drop for Serve {
    fn drop(&mut self) {
        let group = format!("-{}", self.child.id());
        let _ = Command::new("kill").args(["-TERM", "--", &group]).status();
        let _ = self.child.wait();
    }
}

/// Waits until `GET /` on `port` answers 200, and returns when.
fn wait_for_page(port: u16, serve: &mut Serve) -> Result<Duration, String> {
    let started = Instant::now();
    loop {
        if page_answers(port) {
            return Ok(started.elapsed());
        }
        if let Some(why) = serve.stopped() {
            return Err(why);
        }
        if started.elapsed() > PAGE_TIMEOUT {
            return Err(format!(
                "the page did not answer within {} s",
                PAGE_TIMEOUT.as_secs()
            ));
        }
        std::thread::sleep(Duration::from_millis(250));
    }
}

fn page_answers(port: u16) -> bool {
    let Ok(mut stream) = TcpStream::connect(("127.0.0.1", port)) else {
        return false;
    };
    let _ = stream.set_read_timeout(Some(Duration::from_secs(5)));
    if stream
        .write_all(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        .is_err()
    {
        return false;
    }
    let mut head = [0_u8; 12];
    stream.read_exact(&mut head).is_ok() && head.starts_with(b"HTTP/1.1 200")
}
