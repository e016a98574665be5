//! Answers: typed to an exercise, or a class's in `gimbal grade`'s CSV.

use crate::text;
use gimbal_app::cli::grade::grade;
use gimbal_math::exercise::{Exercise, ExerciseId};

/// The first byte picks the exercise, the next two its seed, the rest is the
/// answer typed: it is judged, or refused as malformed, and a verdict is
/// right without a diagnosis or wrong with one.
pub fn answer(data: &[u8]) {
    let [pick, high, low, typed @ ..] = data else {
        return;
    };
    let id = ExerciseId::ALL[usize::from(*pick) % ExerciseId::ALL.len()];
    let seed = u32::from(u16::from_be_bytes([*high, *low]));
    let exercise = Exercise::new(id, seed);
    let typed = text(typed);
    if let Ok(verdict) = exercise.check_text(&typed) {
        assert_eq!(
            verdict.correct,
            verdict.diagnosis.is_none(),
            "{id} seed {seed}: {typed:?} judged {verdict:?}"
        );
    }
}

/// Any CSV is graded, as CSV and as JSON lines, or refused with a reason.
pub fn grading_csv(data: &[u8]) {
    let text = text(data);
    for as_json in [false, true] {
        if let Err(why) = grade(&text, as_json) {
            assert!(!why.is_empty(), "{text:?} was refused for no reason");
        }
    }
}
