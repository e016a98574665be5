//! The state as a link: the URL fragment after `#`, and `gimbal open`'s
//! argument.
//!
//! The grammar is fixed, because links are pasted into lecture notes and
//! must keep working: `key=value` pairs joined by `&`, values
//! percent-decoded, rotations in gimbal_math's text format.
//!
//! | key | value |
//! |---|---|
//! | `lesson` | a lesson id: `matrix`, `euler`, … |
//! | `rotation` | a rotation spec: `euler:ZYX:30,20,10`, `axis:0,0,1,90`, `quat:…` |
//! | `convention` | an Euler sequence as scipy writes it: `ZYX`, `zxz`, … |
//! | `cam` | `azimuth,elevation,distance` (degrees, degrees, world units), then `,tx,ty,tz` if the target moved |
//! | `unit` | `deg` or `rad` |
//! | `decimals` | 0 to 10 |
//! | `present` | `0` or `1` |
//! | `theme` | `light`, `dark` or `system` |
//! | `lang` | `en` or `de`, written only when chosen: without it the page follows the browser's languages |
//! | `exercise` | an exercise's id (`euler-angles`, …; `gimbal exercise list` lists them), written only while one is open; it opens the exercise's lesson unless the link's lesson offers it too |
//! | `seed` | the exercise's seed, 0 to 4294967295; left out, the app draws one and writes it |
//! | `room` | a class's room code (`K7Q2XZ`, six of `ABCDEFGHJKLMNPQRSTUVWXYZ23456789`): the student follows the teacher of that room on the page's own broker |
//!
//! Each lesson adds keys of its own settings, written only where they
//! differ from the defaults: `transpose=1` and `elementary=z,30` (matrix),
//! `rings=0` and `compare=1` (Euler). A bad or unknown key is reported and
//! skipped; the others still apply.

use crate::link::current_rotation::CurrentRotation;
use crate::link::state::{
    AngleUnit, CameraState, ExerciseChoice, MAX_DECIMALS, State, ThemeChoice,
};
use crate::words::{Lang, feedback, fill, math, tr};
use gimbal_math::euler::EulerSequence;
use gimbal_math::exercise::{ExerciseId, parse_seed};
use gimbal_math::spec::RotationSpec;
use gimbal_render::OrbitCamera;
use percent_encoding::{AsciiSet, CONTROLS, percent_decode_str, utf8_percent_encode};

/// A fragment longer than this is refused as a whole.
pub const MAX_FRAGMENT_BYTES: usize = 4096;

/// The keys, in the order a link writes them.
pub const KEYS: [&str; 8] = [
    "lesson",
    "rotation",
    "convention",
    "cam",
    "unit",
    "decimals",
    "present",
    "theme",
];

/// The frame's keys written only when set: a link without `lang` speaks
/// its reader's language.
pub const OPTIONAL_KEYS: [&str; 6] = ["lang", "exercise", "seed", "room", "a11y", "obtained"];

/// What is wrong with one part of a link.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinkIssue {
    /// The key as written (or the piece that has no key).
    pub key: String,
    /// Why it was not applied.
    pub message: String,
}

impl std::fmt::Display for LinkIssue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "`{}`: {}", self.key, self.message)
    }
}

/// Characters a value must not carry as they are: the separators, `%`, and
/// what a URL or a Markdown file would break on.
const VALUE_SET: &AsciiSet = &CONTROLS
    .add(b' ')
    .add(b'"')
    .add(b'#')
    .add(b'%')
    .add(b'&')
    .add(b'+')
    .add(b'<')
    .add(b'>')
    .add(b'=')
    .add(b'`');

/// The link of `state`, every key written, so that it means the same view
/// whatever the defaults of a later version.
#[must_use]
pub fn to_fragment(state: &State) -> String {
    let camera = &state.camera;
    let mut cam = format!(
        "{},{},{}",
        camera.azimuth_deg, camera.elevation_deg, camera.distance
    );
    if camera.target != CameraState::HOME.target {
        let [x, y, z] = camera.target;
        cam.push_str(&format!(",{x},{y},{z}"));
    }
    let values = [
        state.lesson.clone(),
        state.rotation.spec().to_string(),
        state.convention.name(),
        cam,
        match state.unit {
            AngleUnit::Degrees => "deg".into(),
            AngleUnit::Radians => "rad".into(),
        },
        state.decimals.to_string(),
        u8::from(state.present).to_string(),
        match state.theme {
            ThemeChoice::System => "system".into(),
            ThemeChoice::Light => "light".into(),
            ThemeChoice::Dark => "dark".into(),
        },
    ];
    let exercise = state.exercise.iter().flat_map(|choice| {
        let seed = choice.seed.map(|seed| ("seed", seed.to_string()));
        std::iter::once(("exercise", choice.id.name().to_owned())).chain(seed)
    });
    let optional = state
        .lang
        .map(|lang| ("lang", lang.code().to_owned()))
        .into_iter()
        .chain(exercise)
        .chain(state.room.map(|room| ("room", room.to_string())))
        .chain(state.access.then(|| ("a11y", "1".to_owned())))
        .chain(
            state
                .obtained
                .as_ref()
                .map(|obtained| ("obtained", obtained.spec().to_string())),
        );
    // Then the lessons' own settings, where they differ from the defaults.
    let lesson_keys = crate::lessons::LESSONS
        .iter()
        .flat_map(|lesson| lesson.link_keys(state));
    KEYS.iter()
        .copied()
        .zip(values)
        .chain(optional)
        .chain(lesson_keys)
        .map(|(key, value)| format!("{key}={}", utf8_percent_encode(&value, VALUE_SET)))
        .collect::<Vec<_>>()
        .join("&")
}

/// Every key a link may hold: the frame's, then each lesson's own.
#[must_use]
pub fn all_key_names() -> Vec<&'static str> {
    let lessons = crate::lessons::LESSONS
        .iter()
        .flat_map(|lesson| lesson.link_key_names().iter().copied());
    KEYS.iter()
        .copied()
        .chain(OPTIONAL_KEYS)
        .chain(lessons)
        .collect()
}

/// The state a link describes: the defaults, with each good key applied (and
/// `ui_scale`, which belongs to the screen, kept from `current`, as is the
/// language chosen unless the link names one), and what was wrong with the
/// others, in the language in use.
#[must_use]
pub fn state_from_fragment(current: &State, fragment: &str) -> (State, Vec<LinkIssue>) {
    let mut state = State {
        ui_scale: current.ui_scale,
        lang: current.lang,
        ..State::default()
    };
    let issues = apply(&mut state, fragment);
    (state, issues)
}

/// Applies the keys of `fragment` (a leading `#` is allowed) to `state`.
pub fn apply(state: &mut State, fragment: &str) -> Vec<LinkIssue> {
    let t = tr();
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_BYTES {
        return vec![LinkIssue {
            key: t.link_whole.into(),
            message: fill(
                t.link_too_long,
                &[&fragment.len().to_string(), &MAX_FRAGMENT_BYTES.to_string()],
            ),
        }];
    }
    let mut issues = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    let mut pairs = Vec::new();
    for piece in fragment.split('&').filter(|p| !p.is_empty()) {
        let Some((raw_key, raw_value)) = piece.split_once('=') else {
            issues.push(LinkIssue {
                key: shorten(piece),
                message: t.link_no_value.into(),
            });
            continue;
        };
        let (key, value) = match (decode(raw_key), decode(raw_value)) {
            (Ok(key), Ok(value)) => (key, value),
            (Err(message), _) | (_, Err(message)) => {
                issues.push(LinkIssue {
                    key: shorten(raw_key),
                    message,
                });
                continue;
            }
        };
        if seen.contains(&key) {
            issues.push(LinkIssue {
                key: shorten(&key),
                message: t.link_repeated.into(),
            });
            continue;
        }
        seen.push(key.clone());
        pairs.push((key, value));
    }
    // In the grammar's order, whatever the link's: a key that refers to
    // another (a stack's `off` to its `stack`) finds it applied already.
    let order = all_key_names();
    pairs.sort_by_key(|(key, _)| order.iter().position(|k| k == key).unwrap_or(order.len()));
    for (key, value) in pairs {
        if let Err(message) = apply_key(state, &key, value.trim()) {
            issues.push(LinkIssue {
                key: shorten(&key),
                message,
            });
        }
    }
    // Keys that are good one by one may still name no view together (the
    // view lesson's eye with the default target): each lesson says so and
    // puts back what it cannot keep.
    for lesson in crate::lessons::LESSONS {
        for (key, message) in lesson.settle_link_keys(state) {
            issues.push(LinkIssue {
                key: key.to_owned(),
                message,
            });
        }
    }
    issues
}

/// A key shown in a message: at most 40 characters of it.
fn shorten(text: &str) -> String {
    if text.chars().count() <= 40 {
        text.to_owned()
    } else {
        format!("{}…", text.chars().take(40).collect::<String>())
    }
}

/// Percent-decodes `text`; every `%` must start two hex digits, and the
/// result must be UTF-8.
fn decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    for (i, byte) in bytes.iter().enumerate() {
        if *byte == b'%' {
            let hex = bytes.get(i + 1..i + 3);
            if !hex.is_some_and(|h| h.iter().all(u8::is_ascii_hexdigit)) {
                return Err(tr().link_bad_percent.into());
            }
        }
    }
    percent_decode_str(text)
        .decode_utf8()
        .map(|s| s.into_owned())
        .map_err(|_| tr().link_bad_utf8.into())
}

fn apply_key(state: &mut State, key: &str, value: &str) -> Result<(), String> {
    let t = tr();
    let one_of = |choices: &[&str]| fill(t.link_one_of, &[value, &choices.join(", ")]);
    match key {
        "lesson" => {
            let ids: Vec<&str> = crate::lessons::LESSONS.iter().map(|l| l.id()).collect();
            if !ids.contains(&value) {
                return Err(one_of(&ids));
            }
            state.lesson = value.to_owned();
        }
        "rotation" => {
            let spec: RotationSpec = value.parse().map_err(|e| math::spec_error(&e))?;
            state.rotation = CurrentRotation::from_spec(spec).map_err(|e| math::spec_error(&e))?;
        }
        "convention" => {
            state.convention = EulerSequence::parse(value).map_err(|e| math::sequence_error(&e))?;
        }
        "cam" => state.camera = camera(value)?,
        "unit" => {
            state.unit = match value {
                "deg" => AngleUnit::Degrees,
                "rad" => AngleUnit::Radians,
                _ => return Err(one_of(&["deg", "rad"])),
            }
        }
        "decimals" => {
            state.decimals = value
                .parse::<u8>()
                .ok()
                .filter(|d| *d <= MAX_DECIMALS)
                .ok_or_else(|| fill(t.link_decimals, &[value, &MAX_DECIMALS.to_string()]))?;
        }
        "present" => state.present = crate::link::values::flag(value)?,
        "a11y" => state.access = crate::link::values::flag(value)?,
        "obtained" => {
            let spec: RotationSpec = value.parse().map_err(|e| math::spec_error(&e))?;
            state.obtained =
                Some(CurrentRotation::from_spec(spec).map_err(|e| math::spec_error(&e))?);
        }
        "theme" => {
            state.theme = match value {
                "system" => ThemeChoice::System,
                "light" => ThemeChoice::Light,
                "dark" => ThemeChoice::Dark,
                _ => return Err(one_of(&["light", "dark", "system"])),
            }
        }
        "lang" => {
            let codes: Vec<&str> = Lang::ALL.iter().map(|lang| lang.code()).collect();
            let lang = Lang::from_code(value)
                .ok_or_else(|| fill(t.link_lang, &[value, &codes.join(", ")]))?;
            state.lang = Some(lang);
        }
        "exercise" => {
            let id = ExerciseId::parse(value).map_err(|e| feedback::exercise_error(&e))?;
            if !id.lessons().contains(&state.lesson.as_str()) {
                state.lesson = id.lesson().to_owned();
            }
            state.exercise = Some(ExerciseChoice { id, seed: None });
        }
        "seed" => {
            let seed = parse_seed(value).map_err(|e| feedback::exercise_error(&e))?;
            let choice = state
                .exercise
                .as_mut()
                .ok_or_else(|| t.link_seed_alone.to_owned())?;
            choice.seed = Some(seed);
        }
        "room" => {
            use crate::class::room::{ROOM_ALPHABET, RoomCode, RoomError};
            state.room = Some(RoomCode::parse(value).map_err(|e| match e {
                RoomError::Length(n) => fill(t.link_room_length, &[&n.to_string()]),
                RoomError::Character(c) => fill(t.link_room_char, &[&c.to_string(), ROOM_ALPHABET]),
            })?);
        }
        _ => {
            for lesson in crate::lessons::LESSONS {
                if let Some(result) = lesson.apply_link_key(state, key, value) {
                    return result;
                }
            }
            return Err(fill(t.link_unknown_key, &[&all_key_names().join(", ")]));
        }
    }
    Ok(())
}

/// `az,el,dist` or `az,el,dist,tx,ty,tz`, each in its range.
fn camera(value: &str) -> Result<CameraState, String> {
    let t = tr();
    let parts: Vec<&str> = value.split(',').map(str::trim).collect();
    if parts.len() != 3 && parts.len() != 6 {
        return Err(fill(t.link_cam_count, &[&parts.len().to_string()]));
    }
    let mut numbers = Vec::with_capacity(parts.len());
    for (i, part) in parts.iter().enumerate() {
        match part.parse::<f64>() {
            Ok(v) if v.is_finite() => numbers.push(v),
            _ => {
                return Err(fill(
                    t.link_cam_number,
                    &[&(i + 1).to_string(), &shorten(part)],
                ));
            }
        }
    }
    let check = |v: f64, lo: f64, hi: f64, name: &str| {
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(fill(
                t.link_cam_range,
                &[name, &v.to_string(), &lo.to_string(), &hi.to_string()],
            ))
        }
    };
    let target = if numbers.len() == 6 {
        [numbers[3], numbers[4], numbers[5]]
    } else {
        CameraState::HOME.target
    };
    for v in target {
        check(v, -100.0, 100.0, t.link_cam_target)?;
    }
    Ok(CameraState {
        azimuth_deg: check(numbers[0], -360.0, 360.0, t.link_cam_azimuth)?,
        elevation_deg: check(numbers[1], -89.0, 89.0, t.link_cam_elevation)?,
        distance: check(
            numbers[2],
            OrbitCamera::MIN_DISTANCE,
            OrbitCamera::MAX_DISTANCE,
            t.link_cam_distance,
        )?,
        target,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_state_writes_every_key() {
        let fragment = to_fragment(&State::default());
        assert_eq!(
            fragment,
            "lesson=matrix&rotation=quat:1,0,0,0&convention=ZYX&cam=-55,22,6.6&unit=deg&decimals=4&present=0&theme=system"
        );
        let (state, issues) = state_from_fragment(&State::default(), &fragment);
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(state, State::default());
    }

    #[test]
    fn a_chosen_language_is_written_after_the_frame_keys_and_read_back() {
        let state = State {
            lang: Some(Lang::De),
            ..State::default()
        };
        let fragment = to_fragment(&state);
        assert!(fragment.ends_with("&theme=system&lang=de"), "{fragment}");
        assert_eq!(state_from_fragment(&State::default(), &fragment).0, state);
        // A link without `lang` keeps the language chosen where it opens.
        let (kept, _) = state_from_fragment(&state, "lesson=euler");
        assert_eq!(kept.lang, Some(Lang::De));
    }

    #[test]
    fn good_keys_apply_beside_bad_ones() {
        let (state, issues) = state_from_fragment(
            &State::default(),
            "#lesson=euler&rotation=bogus:1&decimals=2&zoom=3",
        );
        assert_eq!(state.lesson, "euler");
        assert_eq!(state.decimals, 2);
        let keys: Vec<&str> = issues.iter().map(|i| i.key.as_str()).collect();
        assert_eq!(keys, ["rotation", "zoom"]);
        assert!(issues[0].message.contains("bogus"), "{}", issues[0]);
    }

    #[test]
    fn percent_encoded_values_decode() {
        let (state, issues) =
            state_from_fragment(&State::default(), "rotation=axis%3A0%2C0%2C1%2C90");
        assert!(issues.is_empty(), "{issues:?}");
        let angle = state
            .rotation
            .rotation()
            .axis_angle()
            .angle_rad
            .to_degrees();
        assert!((angle - 90.0).abs() < 1e-12);
    }
}
