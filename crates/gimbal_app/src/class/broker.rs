//! The app's side of an MQTT connection, whatever carries it: mqtt.js in
//! the browser (`web/class.rs`), rumqttc natively, or [`MemoryBroker`] in
//! the tests. Class mode speaks only through [`BrokerLink`].

/// How a client logs in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Login {
    /// The client id (students' answers go to a topic named by it).
    pub client_id: String,
    /// `teacher`, or none for a student (anonymous).
    pub username: Option<String>,
    /// The teacher's password.
    pub password: Option<String>,
    /// The retained message the broker publishes once the client is gone:
    /// (topic, payload).
    pub will: Option<(String, String)>,
    /// The topics to subscribe to, again after each reconnection.
    pub subscriptions: Vec<String>,
}

/// Where the connection stands.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LinkStatus {
    /// Not connected yet.
    Connecting,
    /// Connected and subscribed.
    Connected,
    /// Lost; trying again, waiting longer each time.
    Reconnecting,
    /// The broker refused the login, or there is no broker to ask: why
    /// (no retry).
    Refused(RefusedWhy),
}

/// Why a connection cannot be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RefusedWhy {
    /// The teacher's password is wrong.
    BadPassword,
    /// The page has no broker (no `class.json` beside it), or its
    /// `class.json` is not one: the detail.
    NoBroker(String),
    /// Something else: the client library's words.
    Other(String),
}

/// What happened on a connection since it was last asked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BrokerEvent {
    /// The connection changed.
    Status(LinkStatus),
    /// A message on a subscribed topic.
    Message {
        /// Its topic.
        topic: String,
        /// Its payload, as sent (checked by whoever reads it).
        payload: Vec<u8>,
        /// Whether the broker kept it (a retained message on subscribing).
        retained: bool,
    },
}

/// One client's connection to the broker.
pub trait BrokerLink {
    /// Publishes `payload` on `topic` (at least once; kept by the broker
    /// for later subscribers if `retain`).
    fn publish(&mut self, topic: &str, payload: &str, retain: bool);

    /// What happened since the last call.
    fn take_events(&mut self) -> Vec<BrokerEvent>;

    /// Disconnects cleanly (no will is sent).
    fn close(&mut self);
}

/// Opens connections: the page's broker (from its `class.json`), the
/// desktop's (`--broker`), or a test's.
pub trait ClassNetwork {
    /// A connection logging in as `login`; `wake` is repainted whenever
    /// something arrives.
    fn connect(&mut self, login: Login, wake: egui::Context) -> Box<dyn BrokerLink>;

    /// Whether class mode is offered ("Teach a class"): where a broker
    /// may be (the lab's page, whose `class.json` is read on first use) or
    /// was named (the desktop's `--broker`).
    fn has_broker(&self) -> bool;

    /// The QR code of `text` (the students' link).
    fn qr_code(&self, text: &str) -> Option<super::qr::QrModules>;

    /// The folder (ending in `/`) students open `index.html#room=…` in,
    /// where it differs from the teacher's page (a laptop's address on the
    /// hall's network); `None`: the teacher's page's own.
    fn students_folder(&self) -> Option<String> {
        None
    }
}

/// `topic` matches `filter`, MQTT's way: `+` one level, `#` the rest.
#[must_use]
pub fn matches(filter: &str, topic: &str) -> bool {
    let mut levels = topic.split('/');
    for part in filter.split('/') {
        match (part, levels.next()) {
            ("#", _) => return true,
            ("+", Some(_)) => {}
            (part, Some(level)) if part == level => {}
            _ => return false,
        }
    }
    levels.next().is_none()
}

#[cfg(not(target_arch = "wasm32"))]
pub use memory::{MemoryBroker, MemoryNetwork};

/// A broker in memory, for the app's tests: retained messages, wildcards,
/// wills; no access control (the tests with Mosquitto check that).
#[cfg(not(target_arch = "wasm32"))]
mod memory {
    use super::{BrokerEvent, BrokerLink, ClassNetwork, LinkStatus, Login, RefusedWhy, matches};
    use std::cell::RefCell;
    use std::collections::BTreeMap;
    use std::rc::Rc;

    #[derive(Default)]
    struct Client {
        login: Option<Login>,
        inbox: Vec<BrokerEvent>,
        online: bool,
    }

    /// The broker's state, shared by its clients.
    #[derive(Default)]
    pub struct MemoryBroker {
        retained: BTreeMap<String, String>,
        clients: Vec<Client>,
        /// The teacher's password; `None`: any password is refused.
        pub teacher_password: Option<String>,
        /// Every message published, in order (topic, payload).
        pub log: Vec<(String, String)>,
    }

    impl MemoryBroker {
        fn deliver(&mut self, topic: &str, payload: &str, retain: bool) {
            self.log.push((topic.to_owned(), payload.to_owned()));
            if retain {
                if payload.is_empty() {
                    self.retained.remove(topic);
                } else {
                    self.retained.insert(topic.to_owned(), payload.to_owned());
                }
            }
            for client in self.clients.iter_mut().filter(|c| c.online) {
                let subscribed = client
                    .login
                    .as_ref()
                    .is_some_and(|l| l.subscriptions.iter().any(|f| matches(f, topic)));
                if subscribed {
                    client.inbox.push(BrokerEvent::Message {
                        topic: topic.to_owned(),
                        payload: payload.as_bytes().to_vec(),
                        retained: false,
                    });
                }
            }
        }

        /// Cuts every connection, as a broker that stopped would; wills
        /// are published.
        pub fn stop(&mut self) {
            let wills: Vec<(String, String)> = self
                .clients
                .iter_mut()
                .filter(|c| c.online)
                .filter_map(|c| {
                    c.online = false;
                    c.inbox.push(BrokerEvent::Status(LinkStatus::Reconnecting));
                    c.login.as_ref()?.will.clone()
                })
                .collect();
            for (topic, payload) in wills {
                self.deliver(&topic, &payload, true);
            }
        }

        /// Takes every connection back, as a restarted broker whose
        /// clients reconnect: each resubscribes and gets the retained messages.
        pub fn restart(&mut self) {
            for index in 0..self.clients.len() {
                if self.clients[index].login.is_some() && !self.clients[index].online {
                    self.come_online(index);
                }
            }
        }

        fn come_online(&mut self, index: usize) {
            let retained: Vec<(String, String)> = {
                let Some(login) = &self.clients[index].login else {
                    return;
                };
                self.retained
                    .iter()
                    .filter(|(topic, _)| login.subscriptions.iter().any(|f| matches(f, topic)))
                    .map(|(t, p)| (t.clone(), p.clone()))
                    .collect()
            };
            let client = &mut self.clients[index];
            client.online = true;
            client
                .inbox
                .push(BrokerEvent::Status(LinkStatus::Connected));
            client
                .inbox
                .extend(
                    retained
                        .into_iter()
                        .map(|(topic, payload)| BrokerEvent::Message {
                            topic,
                            payload: payload.into_bytes(),
                            retained: true,
                        }),
                );
        }

        /// The retained payload of `topic`, if any.
        #[must_use]
        pub fn retained(&self, topic: &str) -> Option<&str> {
            self.retained.get(topic).map(String::as_str)
        }
    }

    /// A client of a [`MemoryBroker`].
    struct MemoryLink {
        broker: Rc<RefCell<MemoryBroker>>,
        index: usize,
    }

    impl BrokerLink for MemoryLink {
        fn publish(&mut self, topic: &str, payload: &str, retain: bool) {
            let mut broker = self.broker.borrow_mut();
            if broker.clients[self.index].online {
                broker.deliver(topic, payload, retain);
            }
        }

        fn take_events(&mut self) -> Vec<BrokerEvent> {
            std::mem::take(&mut self.broker.borrow_mut().clients[self.index].inbox)
        }

        fn close(&mut self) {
            let mut broker = self.broker.borrow_mut();
            let client = &mut broker.clients[self.index];
            client.online = false;
            client.login = None;
        }
    }

    /// Connections to one shared [`MemoryBroker`].
    #[derive(Clone, Default)]
    pub struct MemoryNetwork(pub Rc<RefCell<MemoryBroker>>);

    impl ClassNetwork for MemoryNetwork {
        fn connect(&mut self, login: Login, _wake: egui::Context) -> Box<dyn BrokerLink> {
            let mut broker = self.0.borrow_mut();
            let index = broker.clients.len();
            let refused = login.username.is_some()
                && (broker.teacher_password.is_none() || login.password != broker.teacher_password);
            broker.clients.push(Client::default());
            if refused {
                broker.clients[index]
                    .inbox
                    .push(BrokerEvent::Status(LinkStatus::Refused(
                        RefusedWhy::BadPassword,
                    )));
            } else {
                broker.clients[index].login = Some(login);
                broker.come_online(index);
            }
            drop(broker);
            Box::new(MemoryLink {
                broker: Rc::clone(&self.0),
                index,
            })
        }

        fn has_broker(&self) -> bool {
            true
        }

        fn qr_code(&self, text: &str) -> Option<crate::class::qr::QrModules> {
            crate::class::qr::encode(text)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filters_match_as_mqtt_says() {
        assert!(matches("a/+/c", "a/b/c"));
        assert!(matches("a/#", "a/b/c"));
        assert!(matches("a/b", "a/b"));
        assert!(!matches("a/+", "a/b/c"));
        assert!(!matches("a/b/c", "a/b"));
        assert!(!matches("a/+/c", "a/b/d"));
    }
}
