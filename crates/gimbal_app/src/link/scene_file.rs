//! The desktop app's scene file: the state as JSON, with a version.
//!
//! ```json
//! { "gimbal_scene": 1, "state": { "lesson": "euler", "rotation": "euler:ZYX:30,20,10", … } }
//! ```
//!
//! `state` holds the link's keys and values, one member each, so that a
//! file reads like the link it is and opens through the link's own checks
//! ([`crate::link::fragment`]): a number out of range in a file is refused as it
//! is in a link, and a later version that adds keys still opens old files.

use crate::link::fragment::{LinkIssue, state_from_fragment, to_fragment};
use crate::link::state::State;
use crate::words::fill;
use percent_encoding::{AsciiSet, CONTROLS, percent_decode_str, utf8_percent_encode};
use serde::{Deserialize, Serialize};

/// The version this build writes and reads.
pub const VERSION: u32 = 1;

/// A file larger than this is not a scene file (a link is at most 4 KB).
pub const MAX_BYTES: usize = 64 * 1024;

/// The file's layout.
#[derive(Debug, Deserialize, Serialize)]
struct SceneFile {
    gimbal_scene: u32,
    state: serde_json::Map<String, serde_json::Value>,
}

/// Why a scene file could not be opened.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneError {
    /// Not JSON, or not the layout above.
    NotAScene(String),
    /// Written by a newer Gimbal.
    NewerVersion(u32),
    /// Larger than [`MAX_BYTES`].
    TooLarge(usize),
}

/// In the language in use: the Save window shows it; the command line,
/// which speaks English, prints it.
impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = crate::words::tr();
        let text = match self {
            Self::NotAScene(why) => fill(t.scene_not_a_scene, &[why]),
            Self::NewerVersion(version) => {
                fill(t.scene_newer, &[&version.to_string(), &VERSION.to_string()])
            }
            Self::TooLarge(bytes) => fill(
                t.scene_too_large,
                &[&MAX_BYTES.to_string(), &bytes.to_string()],
            ),
        };
        f.write_str(&text)
    }
}

/// What a value's percent-encoding leaves alone in JSON: only the link's
/// separators are encoded, so the file shows `euler:ZYX:30,20,10` as it is.
const SEPARATORS: &AsciiSet = &CONTROLS.add(b'%').add(b'&').add(b'=').add(b'#');

/// `state` as a scene file, pretty-printed.
#[must_use]
pub fn to_json(state: &State) -> String {
    let members = to_fragment(state)
        .split('&')
        .filter_map(|pair| pair.split_once('='))
        .map(|(key, value)| {
            let value = percent_decode_str(value).decode_utf8_lossy().into_owned();
            (key.to_owned(), serde_json::Value::String(value))
        })
        .collect();
    let file = SceneFile {
        gimbal_scene: VERSION,
        state: members,
    };
    serde_json::to_string_pretty(&file).unwrap_or_default() + "\n"
}

/// The link a scene file holds.
///
/// # Errors
/// A file that is not a scene file, too large, or of a newer version.
pub fn to_link(json: &str) -> Result<String, SceneError> {
    if json.len() > MAX_BYTES {
        return Err(SceneError::TooLarge(json.len()));
    }
    let file: SceneFile =
        serde_json::from_str(json).map_err(|err| SceneError::NotAScene(err.to_string()))?;
    if file.gimbal_scene > VERSION {
        return Err(SceneError::NewerVersion(file.gimbal_scene));
    }
    let pairs: Vec<String> = file
        .state
        .iter()
        .map(|(key, value)| {
            let text = match value {
                serde_json::Value::String(text) => text.clone(),
                other => other.to_string(),
            };
            format!(
                "{}={}",
                utf8_percent_encode(key, SEPARATORS),
                utf8_percent_encode(&text, SEPARATORS)
            )
        })
        .collect();
    Ok(pairs.join("&"))
}

/// The state a scene file describes over `current`, and what was wrong
/// with its keys (as a link's banner lists them).
///
/// # Errors
/// A file that is not a scene file, too large, or of a newer version.
pub fn open(current: &State, json: &str) -> Result<(State, Vec<LinkIssue>), SceneError> {
    to_link(json).map(|link| state_from_fragment(current, &link))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state_of(link: &str) -> State {
        let (state, issues) = state_from_fragment(&State::default(), link);
        assert!(issues.is_empty(), "{issues:?}");
        state
    }

    #[test]
    fn a_saved_scene_opens_as_the_same_state() {
        for link in [
            "lesson=euler&rotation=euler:ZYX:30,20,10&convention=zxz&theme=dark",
            "lesson=affine&stack=translate:1.5,0,0*rotz:90*scale:2,1,1&reversed=1",
            "lesson=interp&from=axis:0,0,1,0&to=quat:0.5,0.5,0.5,0.5&method=mlerp,slerp&t=0.25",
        ] {
            let state = state_of(link);
            let json = to_json(&state);
            let (opened, issues) = open(&State::default(), &json).expect("a scene file");
            assert!(issues.is_empty(), "{issues:?}");
            assert_eq!(opened, state, "{json}");
        }
    }

    #[test]
    fn the_file_reads_like_the_link() {
        let json = to_json(&state_of("lesson=euler&rotation=euler:ZYX:30,20,10"));
        assert!(json.starts_with("{\n  \"gimbal_scene\": 1,"), "{json}");
        assert!(
            json.contains("\"rotation\": \"euler:ZYX:30,20,10\""),
            "{json}"
        );
    }

    #[test]
    fn bad_files_are_refused_with_why() {
        let not_json = open(&State::default(), "lesson=euler").unwrap_err();
        assert!(not_json.to_string().contains("not a Gimbal scene file"));
        let newer = open(&State::default(), r#"{"gimbal_scene": 7, "state": {}}"#).unwrap_err();
        assert_eq!(newer, SceneError::NewerVersion(7));
        let huge = "x".repeat(MAX_BYTES + 1);
        assert_eq!(
            open(&State::default(), &huge).unwrap_err(),
            SceneError::TooLarge(MAX_BYTES + 1)
        );
        // A bad value is a link issue: reported, the rest applied.
        let (state, issues) = open(
            &State::default(),
            r#"{"gimbal_scene": 1, "state": {"lesson": "quat", "decimals": 99}}"#,
        )
        .expect("a scene file");
        assert_eq!(state.lesson, "quat");
        assert_eq!(issues.len(), 1);
        assert_eq!(issues[0].key, "decimals");
    }

    #[test]
    fn a_value_cannot_smuggle_in_another_key() {
        let (state, issues) = open(
            &State::default(),
            r#"{"gimbal_scene": 1, "state": {"lesson": "quat&decimals=9"}}"#,
        )
        .expect("a scene file");
        assert_eq!(state.decimals, State::default().decimals);
        assert_eq!(issues.len(), 1, "{issues:?}");
    }
}
