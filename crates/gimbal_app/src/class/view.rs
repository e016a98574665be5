//! The part of a view a class shares: the teacher's link without what
//! belongs to each screen (the language, the theme, presentation mode, the
//! room) or to each student (the exercise open, which comes by `ask`).

use crate::link::fragment::{LinkIssue, state_from_fragment, to_fragment};
use crate::link::state::State;

/// The keys a teacher's state never carries to a student.
pub const PERSONAL_KEYS: [&str; 6] = ["lang", "present", "theme", "room", "exercise", "seed"];

/// The view `state` shows, as the teacher publishes it: its link without
/// [`PERSONAL_KEYS`].
#[must_use]
pub fn shared_fragment(state: &State) -> String {
    shared_of(&to_fragment(state))
}

/// The shared part of `link` (a link as [`to_fragment`] writes it).
#[must_use]
pub fn shared_of(link: &str) -> String {
    link.split('&')
        .filter(|pair| {
            let key = pair.split('=').next().unwrap_or_default();
            !PERSONAL_KEYS.contains(&key)
        })
        .collect::<Vec<_>>()
        .join("&")
}

/// The state a student shows on following the teacher's `fragment` from
/// `current`: the teacher's view, the student's own [`PERSONAL_KEYS`].
///
/// # Errors
/// The state is refused whole, as a link from a script is (untrusted input:
/// it comes over the network), when it is too long, not UTF-8, or has a bad key.
pub fn follow(current: &State, payload: &[u8]) -> Result<State, Vec<LinkIssue>> {
    let fragment = std::str::from_utf8(payload).map_err(|_| {
        vec![LinkIssue {
            key: crate::words::tr().link_whole.into(),
            message: crate::words::tr().link_bad_utf8.into(),
        }]
    })?;
    // Applied whole or not at all, as `link::port::check_whole` does for
    // a script's state: the keys' issues do not depend on the state they
    // start from, which keeps only the screen's own settings.
    let (mut next, issues) = state_from_fragment(current, fragment);
    if !issues.is_empty() {
        return Err(issues);
    }
    next.lang = current.lang;
    next.theme = current.theme;
    next.present = current.present;
    next.room = current.room;
    next.exercise = current.exercise;
    Ok(next)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::class::room::RoomCode;
    use crate::link::state::ThemeChoice;

    #[test]
    fn personal_keys_stay_at_home() {
        let mut teacher = State {
            present: true,
            theme: ThemeChoice::Light,
            lang: Some(crate::words::Lang::En),
            ..State::default()
        };
        teacher.lesson = "euler".into();
        let shared = shared_fragment(&teacher);
        assert!(shared.contains("lesson=euler"));
        for key in PERSONAL_KEYS {
            assert!(!shared.contains(&format!("{key}=")), "{key} in {shared}");
        }
        let student = State {
            lang: Some(crate::words::Lang::De),
            theme: ThemeChoice::Dark,
            room: RoomCode::parse("K7Q2XZ").ok(),
            ..State::default()
        };
        let followed = follow(&student, shared.as_bytes()).expect("a sound state");
        assert_eq!(followed.lesson, "euler");
        assert_eq!(followed.lang, student.lang);
        assert_eq!(followed.theme, ThemeChoice::Dark);
        assert!(!followed.present);
        assert_eq!(followed.room, student.room);
    }

    #[test]
    fn bad_states_are_refused_whole() {
        let student = State::default();
        assert!(follow(&student, b"lesson=euler&decimals=99").is_err());
        assert!(follow(&student, &[0xff, 0xfe]).is_err());
        let long = format!("lesson=euler&x={}", "a".repeat(5000));
        assert!(follow(&student, long.as_bytes()).is_err());
    }
}
