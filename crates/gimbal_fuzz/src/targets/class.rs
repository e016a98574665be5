//! Class mode: what a broker delivers, from a teacher or from students.

use crate::text;
use gimbal_app::class::protocol::{
    AnswerMessage, Ask, Payload, Presence, Topic, Topics, tidy_nickname,
};
use gimbal_app::class::room::RoomCode;
use gimbal_app::class::view::follow;
use gimbal_app::link::fragment::to_fragment;
use gimbal_app::link::state::State;

/// Asserts that `payload`, read as `P`, writes itself back as the same `P`.
fn round_trips<P: Payload + PartialEq + std::fmt::Debug>(payload: &str) {
    if let Some(read) = P::from_json(payload) {
        let written = read.to_json();
        assert_eq!(
            P::from_json(&written).as_ref(),
            Some(&read),
            "{payload:?} was read as {read:?}, written as {written:?}"
        );
    }
}

/// Any payload on any topic is read as that topic's message or dropped.
pub fn payload(data: &[u8]) {
    let text = text(data);
    round_trips::<Ask>(&text);
    round_trips::<AnswerMessage>(&text);
    round_trips::<Presence>(&text);
    if let Some(nickname) = tidy_nickname(&text) {
        assert_eq!(tidy_nickname(&nickname).as_deref(), Some(nickname.as_str()));
    }
}

/// The first line is a room code as typed, the rest a topic: a room reads
/// back as its own code, and a topic is one of the room's or none.
pub fn topic(data: &[u8]) {
    let text = text(data);
    let (typed, topic) = text.split_once('\n').unwrap_or((&text, ""));
    if let Ok(room) = RoomCode::parse(typed) {
        assert_eq!(RoomCode::parse(room.as_str()), Ok(room), "{typed:?}");
        let topics = Topics(room);
        let named = match topics.parse(topic) {
            None => return,
            Some(Topic::State) => topics.state(),
            Some(Topic::Ask) => topics.ask(),
            Some(Topic::Back) => topics.back(),
            Some(Topic::Presence(client)) => topics.presence(&client),
            Some(Topic::Answers(client)) => topics.answers(&client),
        };
        assert_eq!(named, topic, "{topic:?} was read as the topic {named:?}");
    }
}

/// A teacher's state, as it reaches a student: followed whole, with a link
/// that reopens as written, or refused whole with the reasons.
pub fn state(data: &[u8]) {
    match follow(&State::default(), data) {
        Ok(next) => crate::targets::link::reopens(&to_fragment(&next), &crate::text(data)),
        Err(issues) => assert!(
            !issues.is_empty(),
            "{:?} was refused for no reason",
            crate::text(data)
        ),
    }
}
