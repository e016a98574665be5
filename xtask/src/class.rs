//! Class mode's broker for `cargo xtask serve --class`: Mosquitto (Debian's
//! `mosquitto`, installed by `setup`) with the committed access control
//! (`web/broker/acl`) and configuration (`web/broker/mosquitto.conf.template`),
//! the teacher's password made once and kept in `target/class/`, and the
//! page's `class.json`, which tells it the broker.

use crate::process::{self, root, target_dir};
use std::net::{TcpListener, TcpStream, UdpSocket};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

/// The WebSocket port tried first (Mosquitto's usual one).
const WS_PORT: u16 = 9001;

/// A running broker; stopped when dropped.
pub struct Broker {
    child: Child,
    /// Where students' browsers reach it: `ws://HOST:PORT`.
    pub url: String,
    /// Where the desktop app reaches it on this machine: `mqtt://127.0.0.1:PORT`.
    pub tcp_url: String,
    /// The teacher's password.
    pub password: String,
    /// Where the password is kept.
    pub password_file: PathBuf,
    /// The folder of the files Mosquitto reads as its own user, if it is
    /// not the class folder; held to be removed after the broker has stopped.
    _broker_dir: Option<BrokerDir>,
}

impl Drop for Broker {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A folder of the broker's own, removed when dropped (also when the
/// broker fails to start).
struct BrokerDir(PathBuf);

impl Drop for BrokerDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The folder of the broker's files.
fn class_dir() -> PathBuf {
    target_dir().join("class")
}

/// The address of this machine on the network students are on (the
/// interface of the default route; no packet is sent), else loopback.
pub fn lan_address() -> String {
    UdpSocket::bind("0.0.0.0:0")
        .and_then(|socket| {
            socket.connect("192.0.2.1:80")?;
            socket.local_addr()
        })
        .ok()
        .map(|a| a.ip())
        .filter(|ip| !ip.is_loopback() && !ip.is_unspecified())
        .map_or_else(|| "127.0.0.1".to_owned(), |ip| ip.to_string())
}

/// `preferred` if it is free on all interfaces, else (or for 0) a free
/// port the system picks: never 0, which Mosquitto reads as a Unix socket.
fn free_port(preferred: u16) -> Result<u16, String> {
    if preferred != 0 && TcpListener::bind(("0.0.0.0", preferred)).is_ok() {
        return Ok(preferred);
    }
    TcpListener::bind(("127.0.0.1", 0))
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .map_err(|err| format!("no free port for the broker: {err}"))
}

/// The teacher's password: kept in `target/class/teacher-password` (mode
/// 0600) once made, from the system's randomness.
fn teacher_password(file: &Path) -> Result<String, String> {
    if let Ok(kept) = std::fs::read_to_string(file)
        && !kept.trim().is_empty()
    {
        return Ok(kept.trim().to_owned());
    }
    let mut bytes = [0_u8; 12];
    use std::io::Read as _;
    std::fs::File::open("/dev/urandom")
        .and_then(|mut f| f.read_exact(&mut bytes))
        .map_err(|err| format!("reading /dev/urandom: {err}"))?;
    // Letters and digits without look-alikes, easy to type from a screen.
    const ALPHABET: &[u8] = b"abcdefghjkmnpqrstuvwxyz23456789";
    let password: String = bytes
        .iter()
        .map(|b| char::from(ALPHABET[usize::from(*b) % ALPHABET.len()]))
        .collect();
    std::fs::write(file, format!("{password}\n"))
        .map_err(|err| format!("writing {}: {err}", file.display()))?;
    set_private(file)?;
    Ok(password)
}

fn set_private(file: &Path) -> Result<(), String> {
    set_mode(file, 0o600)
}

fn set_mode(path: &Path, mode: u32) -> Result<(), String> {
    use std::os::unix::fs::PermissionsExt as _;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode))
        .map_err(|err| format!("chmod {mode:o} {}: {err}", path.display()))
}

/// The folder for the files Mosquitto reads once it runs: the password
/// hashes and the access control. Started as root, it reads them as the
/// user `mosquitto`, who may not reach the checkout (a private home, a
/// clone in a 0700 folder), so they go to a folder of that user's own in
/// the temporary folder, made for this broker. `None`: the broker runs as
/// this user and reads them in the class folder.
fn broker_dir() -> Result<Option<BrokerDir>, String> {
    if !process::is_root() {
        return Ok(None);
    }
    static BROKERS: AtomicU32 = AtomicU32::new(0);
    let dir = std::env::temp_dir().join(format!(
        "gimbal-class-broker-{}-{}",
        std::process::id(),
        BROKERS.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir(&dir).map_err(|err| format!("creating {}: {err}", dir.display()))?;
    let dir = BrokerDir(dir);
    set_mode(&dir.0, 0o700)?;
    give_to_broker(&dir.0)?;
    Ok(Some(dir))
}

/// Gives `path` to the user `mosquitto`, as whom a broker started by root reads.
fn give_to_broker(path: &Path) -> Result<(), String> {
    process::run(Command::new("chown").arg("mosquitto").arg(path))
}

/// Where Debian puts a program that may not be on a user's PATH.
fn program(name: &str) -> String {
    ["/usr/sbin", "/usr/bin"]
        .iter()
        .map(|dir| format!("{dir}/{name}"))
        .find(|p| Path::new(p).exists())
        .unwrap_or_else(|| name.to_owned())
}

/// Starts Mosquitto for a class on `host` (the WebSocket listener's
/// address: `0.0.0.0` for the hall's network), with the teacher's user.
pub fn start_broker(host: &str) -> Result<Broker, String> {
    start_broker_in(&class_dir(), host, WS_PORT)
}

/// [`start_broker`] with its files in `dir`: the teacher's password, the
/// configuration, and (unless Mosquitto runs as another user) what the
/// broker reads; its WebSocket on `ws_port` if that is free (0: any).
fn start_broker_in(dir: &Path, host: &str, ws_port: u16) -> Result<Broker, String> {
    std::fs::create_dir_all(dir).map_err(|err| format!("creating {}: {err}", dir.display()))?;
    let password_file = dir.join("teacher-password");
    let password = teacher_password(&password_file)?;
    let broker_dir = broker_dir()?;
    let readable = broker_dir.as_ref().map_or(dir, |own| own.0.as_path());
    let passwd = readable.join("passwd");
    let _ = std::fs::remove_file(&passwd);
    process::run(
        Command::new(program("mosquitto_passwd"))
            .arg("-c")
            .arg("-b")
            .arg(&passwd)
            .args(["teacher", &password])
            .stdout(Stdio::null()),
    )?;
    set_private(&passwd)?;
    // A copy beside the password file, for the same reason.
    let acl = readable.join("acl");
    std::fs::copy(root().join("web/broker/acl"), &acl)
        .map_err(|err| format!("copying web/broker/acl: {err}"))?;
    if broker_dir.is_some() {
        give_to_broker(&passwd)?;
        give_to_broker(&acl)?;
    }
    let ws_port = free_port(ws_port)?;
    let tcp_port = free_port(0)?;
    let config = include_str!("../../web/broker/mosquitto.conf.template")
        .replace("@DIR@", &readable.display().to_string())
        .replace("@ACL@", &acl.display().to_string())
        .replace("@TCP_PORT@", &tcp_port.to_string())
        .replace("@WS_PORT@", &ws_port.to_string())
        .replace("@WS_HOST@", host);
    let config_file = dir.join("mosquitto.conf");
    std::fs::write(&config_file, config)
        .map_err(|err| format!("writing {}: {err}", config_file.display()))?;
    let child = Command::new(program("mosquitto"))
        .arg("-c")
        .arg(&config_file)
        .spawn()
        .map_err(|err| format!("starting mosquitto: {err} (apt-get install mosquitto)"))?;
    let shown_host = if host == "0.0.0.0" {
        lan_address()
    } else {
        host.to_owned()
    };
    // Made at once, so that a broker that does not come up is stopped and
    // its folder removed.
    let mut broker = Broker {
        child,
        url: format!("ws://{shown_host}:{ws_port}"),
        tcp_url: format!("mqtt://127.0.0.1:{tcp_port}"),
        password,
        password_file,
        _broker_dir: broker_dir,
    };
    let started = Instant::now();
    while TcpStream::connect(("127.0.0.1", ws_port)).is_err() {
        if let Ok(Some(status)) = broker.child.try_wait() {
            return Err(format!(
                "mosquitto stopped ({status}); its messages are above"
            ));
        }
        if started.elapsed() > Duration::from_secs(10) {
            return Err(format!(
                "mosquitto did not listen on port {ws_port} within 10 s"
            ));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    Ok(broker)
}

/// Writes `class.json` into `dist`: the broker, and the folder students
/// open if it is not the teacher's page's.
pub fn write_class_json(dist: &Path, broker: &str, students: Option<&str>) -> Result<(), String> {
    let json = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"");
    let mut text = format!("{{ \"broker\": \"{}\"", json(broker));
    if let Some(students) = students {
        text.push_str(&format!(", \"students\": \"{}\"", json(students)));
    }
    text.push_str(" }\n");
    let file = dist.join("class.json");
    std::fs::write(&file, text).map_err(|err| format!("writing {}: {err}", file.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_ports_are_never_zero() {
        assert_ne!(free_port(0).expect("a port"), 0);
    }

    #[test]
    fn a_class_starts_from_a_private_checkout() {
        // A clone in a folder only its owner may enter, as a home or a
        // private temporary folder is: the broker, which runs as its own
        // user when started by root, must still read its files.
        let private = std::env::temp_dir().join(format!(
            "gimbal-private-checkout-{}",
            free_port(0).expect("a port")
        ));
        std::fs::create_dir_all(&private).expect("a folder");
        set_mode(&private, 0o700).expect("chmod");
        let broker = start_broker_in(&private.join("target/class"), "127.0.0.1", 0);
        let broker = broker.expect("the broker starts");
        assert!(broker.password_file.starts_with(&private));
        let broker_dir = broker._broker_dir.as_ref().map(|own| own.0.clone());
        drop(broker);
        assert!(
            broker_dir.is_none_or(|dir| !dir.exists()),
            "the broker's folder is removed with it"
        );
        let _ = std::fs::remove_dir_all(private);
    }

    #[test]
    fn the_class_broker_starts_and_takes_the_teacher() {
        // `setup` installs Mosquitto before `cargo xtask test` runs this.
        // Any port: the tests run side by side.
        let broker = start_broker_in(&class_dir(), "127.0.0.1", 0).expect("the broker starts");
        assert!(broker.url.starts_with("ws://127.0.0.1:"), "{}", broker.url);
        let port: u16 = broker
            .tcp_url
            .rsplit(':')
            .next()
            .and_then(|p| p.parse().ok())
            .expect("a port");
        assert_ne!(port, 0);
        assert!(
            TcpStream::connect(("127.0.0.1", port)).is_ok(),
            "the TCP listener"
        );
        assert_eq!(
            std::fs::read_to_string(&broker.password_file)
                .expect("the password is kept")
                .trim(),
            broker.password
        );
        let dist = std::env::temp_dir().join(format!("gimbal-class-json-{port}"));
        std::fs::create_dir_all(&dist).expect("a folder");
        write_class_json(&dist, &broker.url, Some("http://10.0.0.5:8080/")).expect("class.json");
        let json = std::fs::read_to_string(dist.join("class.json")).expect("class.json");
        assert_eq!(
            json.trim(),
            format!(
                r#"{{ "broker": "{}", "students": "http://10.0.0.5:8080/" }}"#,
                broker.url
            )
        );
        let _ = std::fs::remove_dir_all(dist);
    }
}
