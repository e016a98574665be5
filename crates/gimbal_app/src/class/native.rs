//! Class mode's network on the desktop: rumqttc (a maintained MQTT client)
//! to the broker `gimbal --broker` names, over TCP (`mqtt://HOST:PORT`) or
//! WebSocket (`ws://HOST:PORT/PATH`, the listener the page uses too); each
//! connection's event loop runs on a thread of its own, which reconnects
//! (waiting longer each time) and subscribes again after each connection.

use super::broker::{BrokerEvent, BrokerLink, ClassNetwork, LinkStatus, Login, RefusedWhy};
use rumqttc::{
    Client, ConnectReturnCode, ConnectionError, Event, LastWill, MqttOptions, Packet, QoS,
    SubscribeFilter, Transport,
};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The first wait before reconnecting; it doubles up to [`LAST_RETRY`].
const FIRST_RETRY: Duration = Duration::from_millis(500);
const LAST_RETRY: Duration = Duration::from_secs(15);

/// Where the broker listens.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Listener {
    /// MQTT over TCP at host and port.
    Tcp { host: String, port: u16 },
    /// MQTT over a WebSocket at this `ws://` URL.
    WebSocket { url: String },
}

/// The broker of `mqtt://HOST[:PORT]` (port 1883 if none) or
/// `ws://HOST[:PORT][/PATH]`.
pub struct NativeNetwork {
    listener: Listener,
    students: Option<String>,
}

impl NativeNetwork {
    /// The broker at `url`, with students opening `students` (a folder
    /// with `index.html`), if given.
    ///
    /// # Errors
    /// A URL that is neither `mqtt://HOST[:PORT]` nor `ws://HOST[:PORT][/PATH]`:
    /// the reason.
    pub fn new(url: &str, students: Option<String>) -> Result<Self, String> {
        let listener = if let Some(rest) = url.strip_prefix("mqtt://") {
            let (host, port) = host_and_port(rest.trim_end_matches('/'), 1883, url)?;
            Listener::Tcp { host, port }
        } else if let Some(rest) = url.strip_prefix("ws://") {
            let authority = rest.split('/').next().unwrap_or_default();
            host_and_port(authority, 80, url)?;
            Listener::WebSocket {
                url: url.to_owned(),
            }
        } else if url.starts_with("wss://") || url.starts_with("mqtts://") {
            return Err(format!(
                "--broker: the desktop app speaks no TLS; give the broker's plain listener (mqtt://HOST:PORT or ws://HOST:PORT), not `{url}`"
            ));
        } else {
            return Err(format!(
                "--broker takes mqtt://HOST:PORT (the broker's TCP listener) or ws://HOST:PORT/PATH (its WebSocket), not `{url}`"
            ));
        };
        let students = students.map(|s| if s.ends_with('/') { s } else { format!("{s}/") });
        Ok(Self { listener, students })
    }

    /// The options for a connection to this broker as `client_id`.
    fn options(&self, client_id: &str) -> MqttOptions {
        match &self.listener {
            Listener::Tcp { host, port } => MqttOptions::new(client_id, host, *port),
            Listener::WebSocket { url } => {
                // rumqttc takes the host and port from the URL itself.
                let mut options = MqttOptions::new(client_id, url, 0);
                options.set_transport(Transport::Ws);
                options
            }
        }
    }
}

/// `HOST[:PORT]` of `url` as host and port (`default_port` if none).
fn host_and_port(authority: &str, default_port: u16, url: &str) -> Result<(String, u16), String> {
    let (host, port) = match authority.rsplit_once(':') {
        Some((host, port)) => (
            host,
            port.parse()
                .map_err(|_| format!("`{port}` in --broker is not a port number"))?,
        ),
        None => (authority, default_port),
    };
    if host.is_empty() {
        return Err(format!("--broker names no host: `{url}`"));
    }
    Ok((host.to_owned(), port))
}

/// What the connection's thread has heard, not yet taken.
type Inbox = Arc<Mutex<Vec<BrokerEvent>>>;

struct NativeLink {
    client: Client,
    inbox: Inbox,
}

impl ClassNetwork for NativeNetwork {
    fn connect(&mut self, login: Login, wake: egui::Context) -> Box<dyn BrokerLink> {
        let mut options = self.options(&login.client_id);
        options
            .set_keep_alive(Duration::from_secs(20))
            .set_clean_session(true)
            .set_max_packet_size(
                super::protocol::MAX_PACKET_BYTES,
                super::protocol::MAX_PACKET_BYTES,
            );
        if let Some(username) = &login.username {
            options.set_credentials(username, login.password.clone().unwrap_or_default());
        }
        if let Some((topic, payload)) = &login.will {
            options.set_last_will(LastWill::new(
                topic,
                payload.clone(),
                QoS::AtLeastOnce,
                true,
            ));
        }
        let (client, mut connection) = Client::new(options, 256);
        let inbox: Inbox = Arc::default();
        let (sink, subscriber) = (Arc::clone(&inbox), client.clone());
        let filters: Vec<SubscribeFilter> = login
            .subscriptions
            .iter()
            .map(|topic| SubscribeFilter::new(topic.clone(), QoS::AtLeastOnce))
            .collect();
        std::thread::spawn(move || {
            let mut wait = FIRST_RETRY;
            let push = |event: BrokerEvent| {
                if let Ok(mut inbox) = sink.lock() {
                    inbox.push(event);
                }
                wake.request_repaint();
            };
            for notification in connection.iter() {
                match notification {
                    Ok(Event::Incoming(Packet::ConnAck(_))) => {
                        wait = FIRST_RETRY;
                        let _ = subscriber.subscribe_many(filters.clone());
                    }
                    Ok(Event::Incoming(Packet::SubAck(_))) => {
                        push(BrokerEvent::Status(LinkStatus::Connected));
                    }
                    Ok(Event::Incoming(Packet::Publish(publish))) => push(BrokerEvent::Message {
                        topic: publish.topic,
                        payload: publish.payload.to_vec(),
                        retained: publish.retain,
                    }),
                    Ok(_) => {}
                    Err(ConnectionError::ConnectionRefused(
                        ConnectReturnCode::BadUserNamePassword | ConnectReturnCode::NotAuthorized,
                    )) => {
                        push(BrokerEvent::Status(LinkStatus::Refused(
                            RefusedWhy::BadPassword,
                        )));
                        return;
                    }
                    Err(ConnectionError::RequestsDone) => return,
                    Err(_) => {
                        push(BrokerEvent::Status(LinkStatus::Reconnecting));
                        std::thread::sleep(wait);
                        wait = (wait * 2).min(LAST_RETRY);
                    }
                }
            }
        });
        Box::new(NativeLink { client, inbox })
    }

    fn has_broker(&self) -> bool {
        true
    }

    fn qr_code(&self, text: &str) -> Option<super::qr::QrModules> {
        super::qr::encode(text)
    }

    fn students_folder(&self) -> Option<String> {
        self.students.clone()
    }
}

impl BrokerLink for NativeLink {
    fn publish(&mut self, topic: &str, payload: &str, retain: bool) {
        // Queued while disconnected; sent once connected again.
        let _ =
            self.client
                .try_publish(topic, QoS::AtLeastOnce, retain, payload.as_bytes().to_vec());
    }

    fn take_events(&mut self) -> Vec<BrokerEvent> {
        self.inbox
            .lock()
            .map(|mut inbox| std::mem::take(&mut *inbox))
            .unwrap_or_default()
    }

    fn close(&mut self) {
        let _ = self.client.try_disconnect();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn listener(url: &str) -> Result<Listener, String> {
        NativeNetwork::new(url, None).map(|network| network.listener)
    }

    #[test]
    fn broker_urls_are_read() {
        let tcp = |host: &str, port| Listener::Tcp {
            host: host.into(),
            port,
        };
        assert_eq!(
            listener("mqtt://10.0.0.5:18830/"),
            Ok(tcp("10.0.0.5", 18830))
        );
        assert_eq!(listener("mqtt://broker"), Ok(tcp("broker", 1883)));
        let network =
            NativeNetwork::new("mqtt://broker", Some("http://h:8080".into())).expect("a url");
        assert_eq!(network.students_folder().as_deref(), Some("http://h:8080/"));
        assert_eq!(
            listener("ws://broker:9001/mqtt"),
            Ok(Listener::WebSocket {
                url: "ws://broker:9001/mqtt".into()
            })
        );
        for bad in [
            "mqtt://broker:x",
            "mqtt://",
            "ws://:9001",
            "ws://b:port/",
            "http://b",
        ] {
            assert!(listener(bad).is_err(), "{bad}");
        }
        let tls = listener("wss://mqtt.example.edu/mqtt").expect_err("no TLS");
        assert!(tls.contains("no TLS"), "{tls}");
    }
}
