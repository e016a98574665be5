//! Class mode's network on the desktop: rumqttc (a maintained MQTT client)
//! to the broker `gimbal --broker mqtt://HOST:PORT` names, over TCP; each
//! connection's event loop runs on a thread of its own, which reconnects
//! (waiting longer each time) and subscribes again after each connection.

use super::broker::{BrokerEvent, BrokerLink, ClassNetwork, LinkStatus, Login, RefusedWhy};
use rumqttc::{
    Client, ConnectReturnCode, ConnectionError, Event, LastWill, MqttOptions, Packet, QoS,
    SubscribeFilter,
};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The first wait before reconnecting; it doubles up to [`LAST_RETRY`].
const FIRST_RETRY: Duration = Duration::from_millis(500);
const LAST_RETRY: Duration = Duration::from_secs(15);

/// The broker of `mqtt://HOST:PORT` (port 1883 if none).
pub struct NativeNetwork {
    host: String,
    port: u16,
    students: Option<String>,
}

impl NativeNetwork {
    /// The broker at `url`, with students opening `students` (a folder
    /// with `index.html`), if given.
    ///
    /// # Errors
    /// A URL that is not `mqtt://HOST[:PORT]`: the reason.
    pub fn new(url: &str, students: Option<String>) -> Result<Self, String> {
        let rest = url.strip_prefix("mqtt://").ok_or_else(|| {
            format!("--broker takes mqtt://HOST:PORT (the broker's TCP listener), not `{url}`")
        })?;
        let rest = rest.trim_end_matches('/');
        let (host, port) = match rest.rsplit_once(':') {
            Some((host, port)) => (
                host,
                port.parse()
                    .map_err(|_| format!("`{port}` in --broker is not a port number"))?,
            ),
            None => (rest, 1883),
        };
        if host.is_empty() {
            return Err(format!("--broker names no host: `{url}`"));
        }
        let students = students.map(|s| if s.ends_with('/') { s } else { format!("{s}/") });
        Ok(Self {
            host: host.to_owned(),
            port,
            students,
        })
    }
}

/// What the connection's thread has heard, not yet taken.
type Inbox = Arc<Mutex<Vec<BrokerEvent>>>;

struct NativeLink {
    client: Client,
    inbox: Inbox,
}

impl ClassNetwork for NativeNetwork {
    fn connect(&mut self, login: Login, wake: egui::Context) -> Box<dyn BrokerLink> {
        let mut options = MqttOptions::new(login.client_id.clone(), &self.host, self.port);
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

    #[test]
    fn broker_urls_are_read() {
        let network = NativeNetwork::new("mqtt://10.0.0.5:18830/", None).expect("a url");
        assert_eq!((network.host.as_str(), network.port), ("10.0.0.5", 18830));
        let network =
            NativeNetwork::new("mqtt://broker", Some("http://h:8080".into())).expect("a url");
        assert_eq!(network.port, 1883);
        assert_eq!(network.students_folder().as_deref(), Some("http://h:8080/"));
        assert!(NativeNetwork::new("ws://broker:9001", None).is_err());
        assert!(NativeNetwork::new("mqtt://broker:x", None).is_err());
        assert!(NativeNetwork::new("mqtt://", None).is_err());
    }
}
