//! A student in a room: the teacher's view followed until the student
//! touches something, the question asked of the class, the answers sent.

use super::broker::{BrokerEvent, BrokerLink, ClassNetwork, LinkStatus, Login};
use super::protocol::{AnswerMessage, Ask, Payload as _, Presence, Topic, Topics};
use super::room::{RoomCode, client_id, random_bits};
use crate::exercises::AnswerEvent;
use crate::link::fragment::LinkIssue;
use crate::link::state::{ExerciseChoice, State};

/// A student's Gimbal in a room.
pub struct Student {
    /// The room.
    pub room: RoomCode,
    /// The client id, which names the student's answer topic.
    pub client_id: String,
    topics: Topics,
    link: Box<dyn BrokerLink>,
    /// Where the connection stands.
    pub status: LinkStatus,
    /// The student changed the view: the teacher's states wait until they
    /// rejoin.
    pub exploring: bool,
    /// The teacher's last sound state, as sent.
    teacher_view: Option<Vec<u8>>,
    /// The question open, if one is.
    pub ask: Option<Ask>,
    /// The nickname sent with answers.
    pub nickname: Option<String>,
    /// Where "back to the teacher's view" was drawn last (browser tests).
    pub rejoin_button: Option<egui::Rect>,
}

/// What the app does with what arrived, beyond the state it was given.
#[derive(Debug, Default, PartialEq)]
pub struct StudentNews {
    /// The teacher's state was refused whole: why (the view stays).
    pub refused: Option<Vec<LinkIssue>>,
    /// The teacher revealed the solution of the question open.
    pub reveal: bool,
}

impl Student {
    /// Joins `room` (anonymously), announcing the student's presence.
    pub fn join(room: RoomCode, network: &mut dyn ClassNetwork, wake: egui::Context) -> Self {
        let topics = Topics(room);
        let client_id = client_id('s', random_bits());
        let login = Login {
            client_id: client_id.clone(),
            username: None,
            password: None,
            will: Some((topics.presence(&client_id), String::new())),
            subscriptions: topics.student_subscriptions(),
        };
        let link = network.connect(login, wake);
        Self {
            room,
            client_id,
            topics,
            link,
            status: LinkStatus::Connecting,
            exploring: false,
            teacher_view: None,
            ask: None,
            nickname: None,
            rejoin_button: None,
        }
    }

    /// Whether a teacher's view has come (else the student waits for it).
    #[must_use]
    pub fn has_teacher(&self) -> bool {
        self.teacher_view.is_some()
    }

    /// Applies what arrived to `state`: the teacher's view while following,
    /// a new question (exploring or not), the call back.
    pub fn update(&mut self, state: &mut State) -> StudentNews {
        let mut news = StudentNews::default();
        for event in self.link.take_events() {
            match event {
                BrokerEvent::Status(status) => {
                    if status == LinkStatus::Connected {
                        self.announce();
                    }
                    self.status = status;
                }
                BrokerEvent::Message { topic, payload, .. } => {
                    match self.topics.parse(&topic) {
                        Some(Topic::State) => self.teacher_state(state, payload, &mut news),
                        Some(Topic::Ask) => self.asked(state, &payload, &mut news),
                        Some(Topic::Back) => self.rejoin(state),
                        // Not subscribed to: nothing else is read.
                        _ => {}
                    }
                }
            }
        }
        news
    }

    fn teacher_state(&mut self, state: &mut State, payload: Vec<u8>, news: &mut StudentNews) {
        if payload.is_empty() {
            // The class ended: the last view stays.
            self.teacher_view = None;
            return;
        }
        match super::view::follow(state, &payload) {
            Ok(next) => {
                if !self.exploring {
                    *state = next;
                }
                self.teacher_view = Some(payload);
                news.refused = None;
            }
            Err(issues) => news.refused = Some(issues),
        }
    }

    fn asked(&mut self, state: &mut State, payload: &[u8], news: &mut StudentNews) {
        let ask = std::str::from_utf8(payload).ok().and_then(Ask::from_json);
        let before = self.ask;
        self.ask = ask;
        match (before, ask) {
            (before, Some(ask)) if before.is_none_or(|b| b.round != ask.round) => {
                if !ask.exercise.lessons().contains(&state.lesson.as_str()) {
                    state.lesson = ask.exercise.lesson().to_owned();
                }
                state.exercise = Some(ExerciseChoice {
                    id: ask.exercise,
                    seed: Some(ask.seed_of(&self.client_id)),
                });
                news.reveal = ask.reveal;
            }
            (_, Some(ask)) => news.reveal = ask.reveal && before.is_some_and(|b| !b.reveal),
            (Some(before), None) => {
                // The question closed: so does its exercise, if still open.
                if state.exercise.is_some_and(|c| c.id == before.exercise) {
                    state.exercise = None;
                }
            }
            (None, None) => {}
        }
    }

    /// Gives the nickname sent with answers (tidied; empty: none), and
    /// tells the teacher.
    pub fn set_nickname(&mut self, text: &str) {
        let nickname = super::protocol::tidy_nickname(text);
        if nickname != self.nickname {
            self.nickname = nickname;
            if self.status == LinkStatus::Connected {
                self.announce();
            }
        }
    }

    /// Publishes the student's presence (retained; the will clears it).
    fn announce(&mut self) {
        let presence = Presence {
            nickname: self.nickname.clone(),
        };
        self.link.publish(
            &self.topics.presence(&self.client_id),
            &presence.to_json(),
            true,
        );
    }

    /// Back to the teacher's view, following again.
    pub fn rejoin(&mut self, state: &mut State) {
        self.exploring = false;
        if let Some(view) = &self.teacher_view
            && let Ok(next) = super::view::follow(state, view)
        {
            *state = next;
        }
    }

    /// The student changed the view: exploring until they rejoin.
    pub fn touched(&mut self) {
        if self.has_teacher() {
            self.exploring = true;
        }
    }

    /// A judged answer: sent to the teacher if it answers the question open.
    pub fn answered(&mut self, event: &AnswerEvent) {
        let Some(ask) = self.ask else {
            return;
        };
        if event.exercise != ask.exercise || event.seed != ask.seed_of(&self.client_id) {
            return;
        }
        let message = AnswerMessage {
            round: ask.round,
            exercise: event.exercise,
            seed: event.seed,
            answer: event.answer.clone(),
            correct: event.correct,
            diagnosis: event.diagnosis.map(str::to_owned),
            nickname: self.nickname.clone(),
        };
        self.link.publish(
            &self.topics.answers(&self.client_id),
            &message.to_json(),
            false,
        );
    }

    /// Leaves the room: the presence cleared, the connection closed.
    pub fn leave(&mut self) {
        self.link
            .publish(&self.topics.presence(&self.client_id), "", true);
        self.link.close();
    }
}
