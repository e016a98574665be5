//! Class mode's protocol over MQTT: the topics of a room and what each
//! carries. The README's "Class mode" section documents it for other tools
//! (a slide deck can publish a state per slide); this file is its source.
//!
//! | topic under `gimbal/v1/ROOM/` | who writes | retained | payload |
//! |---|---|---|---|
//! | `state` | the teacher | yes | the teacher's view as a link (UTF-8, at most 4 KiB); empty: no class |
//! | `ask` | the teacher | yes | JSON [`Ask`]: the exercise asked of the class; empty: none |
//! | `back` | the teacher | no | anything: every student returns to the teacher's view |
//! | `presence/CLIENT` | that student | yes | JSON `{"nickname": …}` while connected; empty (the will) once gone |
//! | `answers/CLIENT` | that student | no | JSON [`AnswerMessage`] |

use super::json::{Field, Object};
use super::room::RoomCode;
use gimbal_math::exercise::ExerciseId;

/// The protocol's version, the second level of every topic.
pub const PREFIX: &str = "gimbal/v1";
/// The largest state a student applies, as a link is (bytes).
pub const MAX_STATE_BYTES: usize = crate::link::fragment::MAX_FRAGMENT_BYTES;
/// The largest packet the broker passes (its `message_size_limit`), and
/// so the largest answer or question a client reads.
pub const MAX_PACKET_BYTES: usize = 8 * 1024;
/// The longest nickname sent, in characters.
pub const MAX_NICKNAME_CHARS: usize = 24;

/// The topics of one room.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Topics(pub RoomCode);

impl Topics {
    /// `gimbal/v1/ROOM/state`.
    #[must_use]
    pub fn state(self) -> String {
        format!("{PREFIX}/{}/state", self.0)
    }

    /// `gimbal/v1/ROOM/ask`.
    #[must_use]
    pub fn ask(self) -> String {
        format!("{PREFIX}/{}/ask", self.0)
    }

    /// `gimbal/v1/ROOM/back`.
    #[must_use]
    pub fn back(self) -> String {
        format!("{PREFIX}/{}/back", self.0)
    }

    /// `gimbal/v1/ROOM/presence/CLIENT`.
    #[must_use]
    pub fn presence(self, client: &str) -> String {
        format!("{PREFIX}/{}/presence/{client}", self.0)
    }

    /// `gimbal/v1/ROOM/answers/CLIENT`.
    #[must_use]
    pub fn answers(self, client: &str) -> String {
        format!("{PREFIX}/{}/answers/{client}", self.0)
    }

    /// What a student subscribes to: the state, the question, the call back.
    #[must_use]
    pub fn student_subscriptions(self) -> Vec<String> {
        vec![self.state(), self.ask(), self.back()]
    }

    /// What the teacher subscribes to: who is there, and the answers.
    #[must_use]
    pub fn teacher_subscriptions(self) -> Vec<String> {
        vec![
            format!("{PREFIX}/{}/presence/+", self.0),
            format!("{PREFIX}/{}/answers/+", self.0),
        ]
    }

    /// Which of this room's topics `topic` is, if any.
    #[must_use]
    pub fn parse(self, topic: &str) -> Option<Topic> {
        let rest = topic
            .strip_prefix(PREFIX)?
            .strip_prefix('/')?
            .strip_prefix(self.0.as_str())?
            .strip_prefix('/')?;
        let client = |tail: &str| {
            (!tail.is_empty() && !tail.contains(['/', '+', '#'])).then(|| tail.to_owned())
        };
        match rest {
            "state" => Some(Topic::State),
            "ask" => Some(Topic::Ask),
            "back" => Some(Topic::Back),
            _ => {
                if let Some(tail) = rest.strip_prefix("presence/") {
                    client(tail).map(Topic::Presence)
                } else {
                    client(rest.strip_prefix("answers/")?).map(Topic::Answers)
                }
            }
        }
    }
}

/// One of a room's topics.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Topic {
    /// The teacher's view.
    State,
    /// The question open.
    Ask,
    /// Everyone back to the teacher's view.
    Back,
    /// A student's presence, by client id.
    Presence(String),
    /// A student's answer, by client id.
    Answers(String),
}

/// The exercise the teacher asked of the class (the retained `ask`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ask {
    /// Counts the questions of a class, so that a late answer to the last
    /// one is not counted for this one.
    pub round: u32,
    /// Which exercise.
    pub exercise: ExerciseId,
    /// The class's seed: everyone's, or the root of each student's.
    pub seed: u32,
    /// One variant per student ([`seed_for`]) rather than one for all.
    pub each: bool,
    /// The solution is shown on every phone.
    pub reveal: bool,
}

impl Ask {
    /// The seed `client` answers with.
    #[must_use]
    pub fn seed_of(&self, client: &str) -> u32 {
        if self.each {
            seed_for(self.seed, client)
        } else {
            self.seed
        }
    }
}

/// The seed of `client`'s own variant of the class's `seed`: FNV-1a of the
/// client id mixed with the seed, so that the teacher can tell it too.
#[must_use]
pub fn seed_for(seed: u32, client: &str) -> u32 {
    let hash = client.bytes().fold(0x811C_9DC5_u32 ^ seed, |h, b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    });
    // Short seeds keep links short, as the app's own do.
    hash % 99_999 + 1
}

/// A student's answer to the question asked (`answers/CLIENT`).
#[derive(Clone, Debug, PartialEq)]
pub struct AnswerMessage {
    /// The question's round.
    pub round: u32,
    /// Which exercise.
    pub exercise: ExerciseId,
    /// Its seed.
    pub seed: u32,
    /// The answer in the text format.
    pub answer: String,
    /// Right or wrong, as the student's Gimbal judged it (the teacher's
    /// judges it again: a client's word is not proof).
    pub correct: bool,
    /// The diagnosis's code for a wrong answer.
    pub diagnosis: Option<String>,
    /// The nickname the student gave, if any.
    pub nickname: Option<String>,
}

/// A student's presence (`presence/CLIENT`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Presence {
    /// The nickname the student gave, if any.
    pub nickname: Option<String>,
}

/// A JSON payload of the protocol ([`Ask`], [`AnswerMessage`], [`Presence`]):
/// a flat object, read and written by [`super::json`].
pub trait Payload: Sized {
    /// The object's members, in the order written.
    fn members(&self) -> Vec<(&'static str, Field)>;

    /// The payload read from `object`, if it has the members it needs.
    fn from_object(object: &Object) -> Option<Self>;

    /// The payload.
    #[must_use]
    fn to_json(&self) -> String {
        super::json::write(&self.members())
    }

    /// `payload` read as one, if it is one and no larger than a packet;
    /// `None` too for an empty one (no question, a student gone).
    #[must_use]
    fn from_json(payload: &str) -> Option<Self> {
        if payload.len() > MAX_PACKET_BYTES {
            return None;
        }
        Self::from_object(&super::json::parse(payload)?)
    }
}

impl Payload for Ask {
    fn members(&self) -> Vec<(&'static str, Field)> {
        vec![
            ("round", self.round.into()),
            ("exercise", self.exercise.name().into()),
            ("seed", self.seed.into()),
            ("each", self.each.into()),
            ("reveal", self.reveal.into()),
        ]
    }

    fn from_object(o: &Object) -> Option<Self> {
        Some(Self {
            round: o.u32("round")?,
            exercise: ExerciseId::parse(o.str("exercise")?).ok()?,
            seed: o.u32("seed")?,
            each: o.bool_or("each", false)?,
            reveal: o.bool_or("reveal", false)?,
        })
    }
}

impl Payload for AnswerMessage {
    fn members(&self) -> Vec<(&'static str, Field)> {
        let mut members = vec![
            ("round", self.round.into()),
            ("exercise", self.exercise.name().into()),
            ("seed", self.seed.into()),
            ("answer", self.answer.as_str().into()),
            ("correct", self.correct.into()),
            ("diagnosis", self.diagnosis.as_deref().into()),
        ];
        if let Some(nickname) = &self.nickname {
            members.push(("nickname", nickname.as_str().into()));
        }
        members
    }

    fn from_object(o: &Object) -> Option<Self> {
        Some(Self {
            round: o.u32("round")?,
            exercise: ExerciseId::parse(o.str("exercise")?).ok()?,
            seed: o.u32("seed")?,
            answer: o.str("answer")?.to_owned(),
            correct: o.bool_or("correct", false)?,
            diagnosis: o.optional_str("diagnosis")?.map(str::to_owned),
            nickname: o.optional_str("nickname")?.map(str::to_owned),
        })
    }
}

impl Payload for Presence {
    fn members(&self) -> Vec<(&'static str, Field)> {
        vec![("nickname", self.nickname.as_deref().into())]
    }

    fn from_object(o: &Object) -> Option<Self> {
        Some(Self {
            nickname: o.optional_str("nickname")?.map(str::to_owned),
        })
    }
}

/// A nickname as sent: trimmed, without control characters, at most
/// [`MAX_NICKNAME_CHARS`]; `None` when nothing is left.
#[must_use]
pub fn tidy_nickname(text: &str) -> Option<String> {
    let tidy: String = text
        .chars()
        .filter(|c| !c.is_control())
        .take(MAX_NICKNAME_CHARS)
        .collect();
    let tidy = tidy.trim();
    (!tidy.is_empty()).then(|| tidy.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn room() -> Topics {
        Topics(RoomCode::parse("K7Q2XZ").expect("a room"))
    }

    #[test]
    fn topics_read_back() {
        let topics = room();
        assert_eq!(topics.state(), "gimbal/v1/K7Q2XZ/state");
        assert_eq!(topics.parse(&topics.state()), Some(Topic::State));
        assert_eq!(topics.parse(&topics.ask()), Some(Topic::Ask));
        assert_eq!(topics.parse(&topics.back()), Some(Topic::Back));
        assert_eq!(
            topics.parse(&topics.answers("sABC")),
            Some(Topic::Answers("sABC".into()))
        );
        assert_eq!(
            topics.parse(&topics.presence("sABC")),
            Some(Topic::Presence("sABC".into()))
        );
    }

    #[test]
    fn other_rooms_and_deeper_topics_are_not_ours() {
        let topics = room();
        assert_eq!(topics.parse("gimbal/v1/AAAAAA/state"), None);
        assert_eq!(topics.parse("gimbal/v1/K7Q2XZ/answers/a/b"), None);
        assert_eq!(topics.parse("gimbal/v1/K7Q2XZ/answers/"), None);
        assert_eq!(topics.parse("gimbal/v2/K7Q2XZ/state"), None);
        assert_eq!(topics.parse("gimbal/v1/K7Q2XZstate"), None);
    }

    #[test]
    fn questions_and_answers_read_back() {
        let ask = Ask {
            round: 3,
            exercise: ExerciseId::parse("euler-angles").expect("an id"),
            seed: 4711,
            each: true,
            reveal: false,
        };
        assert_eq!(Ask::from_json(&ask.to_json()), Some(ask));
        let answer = AnswerMessage {
            round: 3,
            exercise: ask.exercise,
            seed: ask.seed_of("sX"),
            answer: "euler:ZYX:10,20,30".into(),
            correct: false,
            diagnosis: Some("reversed-order".into()),
            nickname: Some("Ada".into()),
        };
        assert_eq!(AnswerMessage::from_json(&answer.to_json()), Some(answer));
    }

    #[test]
    fn malformed_questions_and_answers_are_none() {
        for bad in [
            "",
            "{}",
            "null",
            "{\"round\":1,\"exercise\":\"no-such\",\"seed\":1}",
            "{\"round\":-1,\"exercise\":\"euler-angles\",\"seed\":1}",
        ] {
            assert_eq!(Ask::from_json(bad), None, "{bad}");
            assert_eq!(AnswerMessage::from_json(bad), None, "{bad}");
        }
        let huge = format!("{{\"pad\":\"{}\"}}", "x".repeat(MAX_PACKET_BYTES));
        assert_eq!(Ask::from_json(&huge), None);
    }

    #[test]
    fn each_student_gets_a_seed_of_their_own_that_the_teacher_can_tell() {
        let ask = Ask {
            round: 1,
            exercise: ExerciseId::parse("euler-angles").expect("an id"),
            seed: 10,
            each: true,
            reveal: false,
        };
        assert_ne!(ask.seed_of("sAAAA"), ask.seed_of("sAAAB"));
        assert_eq!(ask.seed_of("sAAAA"), seed_for(10, "sAAAA"));
        assert!((1..=99_999).contains(&ask.seed_of("sAAAA")));
        let all = Ask { each: false, ..ask };
        assert_eq!(all.seed_of("sAAAA"), 10);
    }

    #[test]
    fn nicknames_are_tidied() {
        assert_eq!(tidy_nickname("  Ada \n"), Some("Ada".into()));
        assert_eq!(tidy_nickname(" \t"), None);
        assert_eq!(
            tidy_nickname(&"é".repeat(40)).map(|n| n.chars().count()),
            Some(MAX_NICKNAME_CHARS)
        );
    }
}
