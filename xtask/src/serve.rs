//! `cargo xtask serve`: builds the bundle and serves `dist/` on 127.0.0.1
//! (`--class`: on every interface, with a class broker beside it, see
//! [`crate::class`]).
//!
//! The page is served as soon as the WebGPU bundle is built, which is what
//! most browsers load; the WebGL2 bundle builds after it, and until it is
//! there its two files answer `503 Service Unavailable` with `Retry-After`,
//! which the page (`web/bundle.js`) reads as "still being built": it says
//! so and loads the bundle when it is there.
//!
//! A small static server of our own (std only): loopback, GET and HEAD, the
//! MIME types a wasm page needs (`application/wasm` for streaming
//! compilation), no caching, so a rebuild shows on reload, and
//! `Access-Control-Allow-Origin: *`, as a static host for notes on another
//! origin must send it (`gimbal-embed.js` and its wasm are fetched with CORS).

use crate::web;
use std::io::{BufRead as _, BufReader, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::sync::{Arc, Mutex};

/// The WebGL2 bundle while `serve` builds it after the page is up.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Fallback {
    Building,
    Ready,
    Failed(String),
}

/// The fallback bundle's files, which wait for its build.
const FALLBACK_FILES: [&str; 2] = ["gimbal.js", "gimbal_bg.wasm"];

/// Seconds a page waits before it asks again for a bundle being built.
const RETRY_AFTER_S: u32 = 3;

const USAGE: &str = "usage: cargo xtask serve [--port N] [--class]";

pub fn run(args: &[String]) -> Result<(), String> {
    let mut port = 8080;
    let mut class = false;
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--port" => {
                let value = rest.next().ok_or(USAGE)?;
                port = value
                    .parse()
                    .map_err(|_| format!("--port needs a number from 1 to 65535, not `{value}`"))?;
            }
            "--class" => class = true,
            _ => return Err(USAGE.into()),
        }
    }
    let started = std::time::Instant::now();
    let (dist, fallback_build) = web::build_webgpu_first()?;
    let fallback = Arc::new(Mutex::new(Fallback::Building));
    {
        let fallback = Arc::clone(&fallback);
        std::thread::spawn(move || {
            let outcome = fallback_build
                .join()
                .unwrap_or_else(|_| Err("the WebGL2 bundle's build panicked".into()));
            let now = match outcome {
                Ok(()) => {
                    println!(
                        "xtask: the WebGL2 bundle is ready too ({:.0} s after the start): browsers without WebGPU load it now",
                        started.elapsed().as_secs_f64()
                    );
                    Fallback::Ready
                }
                Err(err) => {
                    eprintln!("xtask: the WebGL2 bundle did not build: {err}");
                    Fallback::Failed(err)
                }
            };
            *fallback
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner) = now;
        });
    }
    // A class's phones reach the laptop over the hall's network; a page
    // for one person stays on loopback.
    let host = if class { "0.0.0.0" } else { "127.0.0.1" };
    let listener = TcpListener::bind((host, port)).map_err(|err| {
        format!("cannot listen on {host}:{port} ({err}); try --port with another number")
    })?;
    // Stopped with the page (dropped when `run` returns or the process ends
    // with Ctrl+C, which the terminal also sends the broker).
    let _broker = if class {
        crate::setup::ensure_apt_packages()?;
        let broker = crate::class::start_broker("0.0.0.0")?;
        let students = format!("http://{}:{port}/", crate::class::lan_address());
        crate::class::write_class_json(&dist, &broker.url, Some(&students))?;
        println!(
            "\nClass mode: the broker is at {} (Mosquitto). Teacher's password: {}\n\
             (kept in {}). Share → Teach a class opens a room; students open {students}index.html#room=…\n\
             To teach from the desktop app: cargo run --release -p gimbal_app -- --broker {} --students {students}",
            broker.url,
            broker.password,
            broker.password_file.display(),
            broker.tcp_url,
        );
        Some(broker)
    } else {
        None
    };
    println!(
        "\nGimbal is served at http://127.0.0.1:{port}/ (embed page: http://127.0.0.1:{port}/embed.html, \
         example notes: http://127.0.0.1:{port}/examples/notes.html, the guide: http://127.0.0.1:{port}/guide/), \
         {:.0} s after the start. The WebGL2 version, for browsers without WebGPU, is still being built.",
        started.elapsed().as_secs_f64()
    );
    println!("Press Ctrl+C to stop.");
    for stream in listener.incoming().flatten() {
        let dist = dist.clone();
        let fallback = Arc::clone(&fallback);
        std::thread::spawn(move || {
            let fallback = fallback
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .clone();
            if let Err(err) = respond(stream, &dist, &fallback) {
                eprintln!("serve: {err}");
            }
        });
    }
    Ok(())
}

fn respond(mut stream: TcpStream, dist: &Path, fallback: &Fallback) -> std::io::Result<()> {
    let mut request_line = String::new();
    let mut reader = BufReader::new(stream.try_clone()?);
    reader.read_line(&mut request_line)?;
    // Skip the headers: nothing in them changes the answer.
    let mut header = String::new();
    while reader.read_line(&mut header)? > 2 {
        header.clear();
    }
    let mut words = request_line.split_whitespace();
    let (method, target) = (words.next().unwrap_or(""), words.next().unwrap_or("/"));
    if method != "GET" && method != "HEAD" {
        return write_response(
            &mut stream,
            "405 Method Not Allowed",
            "text/plain",
            b"GET or HEAD only\n",
            true,
        );
    }
    match (waits_for_fallback(target), fallback) {
        (true, Fallback::Building) => {
            return write_response(
                &mut stream,
                "503 Service Unavailable",
                "text/plain",
                b"the WebGL2 bundle is still being built\n",
                true,
            );
        }
        (true, Fallback::Failed(why)) => {
            return write_response(
                &mut stream,
                "500 Internal Server Error",
                "text/plain",
                format!("the WebGL2 bundle did not build: {why}\n").as_bytes(),
                true,
            );
        }
        _ => {}
    }
    let Some(path) = resolve(dist, target) else {
        return write_response(
            &mut stream,
            "404 Not Found",
            "text/plain",
            b"not found\n",
            true,
        );
    };
    match std::fs::read(&path) {
        Ok(body) => write_response(
            &mut stream,
            "200 OK",
            content_type(&path),
            &body,
            method == "GET",
        ),
        Err(_) => write_response(
            &mut stream,
            "404 Not Found",
            "text/plain",
            b"not found\n",
            true,
        ),
    }
}

/// Whether `target` is one of the WebGL2 bundle's files, at the top of `dist`.
fn waits_for_fallback(target: &str) -> bool {
    let path = target.split(['?', '#']).next().unwrap_or("/");
    FALLBACK_FILES
        .iter()
        .any(|file| path.strip_prefix('/') == Some(file))
}

/// The file under `dist` that `target` names, refusing any path that climbs out.
fn resolve(dist: &Path, target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let relative = Path::new(path.trim_start_matches('/'));
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_)))
    {
        return None;
    }
    let full = dist.join(relative);
    Some(if full.is_dir() {
        full.join("index.html")
    } else {
        full
    })
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        Some("json") => "application/json",
        Some("webmanifest") => "application/manifest+json",
        _ => "application/octet-stream",
    }
}

fn write_response(
    stream: &mut TcpStream,
    status: &str,
    kind: &str,
    body: &[u8],
    send_body: bool,
) -> std::io::Result<()> {
    // A 503 says when to ask again.
    let retry = if status.starts_with("503") {
        format!("Retry-After: {RETRY_AFTER_S}\r\n")
    } else {
        String::new()
    };
    write!(
        stream,
        "HTTP/1.1 {status}\r\n{retry}Content-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nAccess-Control-Allow-Origin: *\r\nConnection: close\r\n\r\n",
        body.len()
    )?;
    if send_body {
        stream.write_all(body)?;
    }
    stream.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_cannot_climb_out_of_dist() {
        let dist = Path::new("/srv/dist");
        assert_eq!(resolve(dist, "/../etc/passwd"), None);
        assert_eq!(resolve(dist, "/a/../../b"), None);
        assert_eq!(
            resolve(dist, "/gimbal.js?v=1"),
            Some(dist.join("gimbal.js"))
        );
    }

    #[test]
    fn only_the_fallback_bundles_files_wait_for_its_build() {
        assert!(waits_for_fallback("/gimbal_bg.wasm"));
        assert!(waits_for_fallback("/gimbal.js?v=2"));
        assert!(!waits_for_fallback("/webgpu/gimbal_bg.wasm"));
        assert!(!waits_for_fallback("/index.html"));
    }

    #[test]
    fn a_fallback_being_built_answers_503_with_retry_after() {
        let listener = TcpListener::bind("127.0.0.1:0").expect("a port");
        let address = listener.local_addr().expect("an address");
        let client = std::thread::spawn(move || {
            let mut stream = TcpStream::connect(address).expect("connects");
            stream
                .write_all(b"GET /gimbal_bg.wasm HTTP/1.1\r\nHost: x\r\n\r\n")
                .expect("sends");
            let mut answer = String::new();
            std::io::Read::read_to_string(&mut stream, &mut answer).expect("reads");
            answer
        });
        let (stream, _) = listener.accept().expect("a request");
        respond(stream, Path::new("/nonexistent"), &Fallback::Building).expect("answers");
        let answer = client.join().expect("the client");
        assert!(
            answer.starts_with("HTTP/1.1 503 Service Unavailable\r\nRetry-After: 3\r\n"),
            "{answer}"
        );
    }

    #[test]
    fn wasm_is_served_as_wasm() {
        assert_eq!(
            content_type(Path::new("x/gimbal_bg.wasm")),
            "application/wasm"
        );
    }
}
