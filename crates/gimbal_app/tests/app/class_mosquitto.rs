//! The desktop teaches over a real Mosquitto: `gimbal --broker`'s network
//! (rumqttc, over TCP or the WebSocket the page uses) leads a student, and a
//! wrong password opens no room. The
//! broker runs on free ports with the shipped access control (`web/broker/`),
//! as `tests/browser/broker.mjs` starts it for the page's tests.
use egui_kittest::Harness;
use gimbal_app::class::broker::LinkStatus;
use gimbal_app::class::native::NativeNetwork;
use gimbal_app::link::current_rotation::CurrentRotation;
use gimbal_app::{AppOptions, GimbalApp};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct Mosquitto {
    child: Child,
    port: u16,
    ws_port: u16,
    password: String,
    _dir: PathBuf,
}

impl Drop for Mosquitto {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self._dir);
    }
}

fn program(name: &str) -> String {
    ["/usr/sbin", "/usr/bin"]
        .iter()
        .map(|dir| format!("{dir}/{name}"))
        .find(|p| Path::new(p).exists())
        .unwrap_or_else(|| name.to_owned())
}

fn free_port() -> u16 {
    std::net::TcpListener::bind(("127.0.0.1", 0))
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

fn mosquitto() -> Mosquitto {
    let dir = std::env::temp_dir().join(format!(
        "gimbal-mosquitto-{}-{}",
        std::process::id(),
        free_port()
    ));
    std::fs::create_dir_all(&dir).expect("a folder");
    let password = format!("pw{}", free_port());
    let passwd = dir.join("passwd");
    let made = Command::new(program("mosquitto_passwd"))
        .args(["-c", "-b"])
        .arg(&passwd)
        .args(["teacher", &password])
        .status()
        .expect("mosquitto_passwd (cargo xtask test installs Debian's mosquitto)");
    assert!(made.success());
    // Started as root, Mosquitto reads its files as the user `mosquitto`.
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.starts_with(b"0\n"));
    if root {
        for path in [&passwd, &dir] {
            assert!(
                Command::new("chown")
                    .arg("mosquitto")
                    .arg(path)
                    .status()
                    .is_ok_and(|s| s.success())
            );
        }
    }
    let (port, ws_port) = (free_port(), free_port());
    let web = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/broker");
    // A copy beside the password file: the broker's user may not reach the
    // checkout (a clone under a private temporary folder).
    let acl = dir.join("acl");
    std::fs::copy(web.join("acl"), &acl).expect("the access control");
    let config = std::fs::read_to_string(web.join("mosquitto.conf.template"))
        .expect("the template")
        .replace("@DIR@", &dir.display().to_string())
        .replace("@ACL@", &acl.display().to_string())
        .replace("@TCP_PORT@", &port.to_string())
        .replace("@WS_PORT@", &ws_port.to_string())
        .replace("@WS_HOST@", "127.0.0.1");
    let file = dir.join("mosquitto.conf");
    std::fs::write(&file, config).expect("the configuration");
    let child = Command::new(program("mosquitto"))
        .arg("-c")
        .arg(&file)
        .stdout(Stdio::null())
        .spawn()
        .expect("mosquitto");
    let started = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(started.elapsed() < PATIENCE, "mosquitto did not start");
        std::thread::sleep(Duration::from_millis(50));
    }
    Mosquitto {
        child,
        port,
        ws_port,
        password,
        _dir: dir,
    }
}

impl Mosquitto {
    fn tcp(&self) -> String {
        format!("mqtt://127.0.0.1:{}", self.port)
    }

    fn websocket(&self) -> String {
        format!("ws://127.0.0.1:{}/", self.ws_port)
    }
}

/// A desktop Gimbal whose class broker is at `url`.
fn gimbal(url: &str) -> Harness<'static, GimbalApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()));
    h.state_mut()
        .set_class_network(Box::new(NativeNetwork::new(url, None).expect("a url")));
    h.run();
    h
}

/// How long a round trip through the broker may take: far more than it
/// does (well under a second), for a runner whose cores are busy.
const PATIENCE: Duration = Duration::from_secs(90);

/// Runs `harnesses` until `done` holds (the broker answers on its own threads).
fn run_until(
    harnesses: &mut [&mut Harness<'static, GimbalApp>],
    done: impl Fn(&[&mut Harness<'static, GimbalApp>]) -> bool,
) {
    let started = Instant::now();
    while !done(harnesses) {
        assert!(started.elapsed() < PATIENCE, "timed out");
        std::thread::sleep(Duration::from_millis(20));
        for h in harnesses.iter_mut() {
            h.step();
        }
    }
}

#[test]
fn the_desktop_teaches_a_student_over_mosquitto() {
    let broker = mosquitto();
    teach_a_student(&broker, &broker.tcp(), &broker.tcp());
}

#[test]
fn the_desktop_teaches_over_the_websocket() {
    let broker = mosquitto();
    teach_a_student(&broker, &broker.websocket(), &broker.tcp());
}

/// A teacher connected to `broker` at `teacher_url` leads a student
/// connected at `student_url`, and counts them.
fn teach_a_student(broker: &Mosquitto, teacher_url: &str, student_url: &str) {
    let mut teacher = gimbal(teacher_url);
    let ctx = teacher.ctx.clone();
    let password = broker.password.clone();
    teacher.state_mut().class_mut().teach(&password, &ctx);
    run_until(&mut [&mut teacher], |h| {
        h[0].state()
            .class()
            .teacher()
            .is_some_and(|t| t.status == LinkStatus::Connected)
    });
    let room = teacher.state().class().teacher().expect("teaching").room;
    teacher.state_mut().state_mut().rotation =
        CurrentRotation::from_spec("euler:ZYX:30,20,10".parse().expect("a spec"))
            .expect("a rotation");
    let mut student = gimbal(student_url);
    student.state_mut().open_link(&format!("room={room}"));
    run_until(&mut [&mut teacher, &mut student], |h| {
        h[1].state().state().rotation.spec().to_string() == "euler:ZYX:30,20,10"
            && h[0]
                .state()
                .class()
                .teacher()
                .is_some_and(|t| t.students.len() == 1)
    });
}

#[test]
fn a_wrong_password_is_refused_by_mosquitto() {
    let broker = mosquitto();
    let mut teacher = gimbal(&broker.websocket());
    let ctx = teacher.ctx.clone();
    teacher
        .state_mut()
        .class_mut()
        .teach("not-the-password", &ctx);
    run_until(&mut [&mut teacher], |h| {
        h[0].state()
            .class()
            .teacher()
            .is_some_and(|t| matches!(t.status, LinkStatus::Refused(_)))
    });
}
