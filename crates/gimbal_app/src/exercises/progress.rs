//! Which exercises were tried and solved, kept on the device only: the
//! desktop's saved state, the browser's local storage. No accounts; nothing
//! is sent anywhere.

use gimbal_math::exercise::ExerciseId;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How far an exercise got.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// Not answered yet.
    New,
    /// Answered, never right.
    Tried,
    /// Answered right at least once.
    Solved,
}

/// Answers judged and answers right, per exercise id.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Progress {
    /// `id → (judged, right)`.
    pub counts: BTreeMap<String, (u32, u32)>,
}

impl Progress {
    /// Counts one judged answer.
    pub fn record(&mut self, id: ExerciseId, correct: bool) {
        let (tried, solved) = self.counts.entry(id.name().to_owned()).or_default();
        *tried = tried.saturating_add(1);
        if correct {
            *solved = solved.saturating_add(1);
        }
    }

    /// How far `id` got.
    #[must_use]
    pub fn mark(&self, id: ExerciseId) -> Mark {
        match self.counts.get(id.name()) {
            Some((_, solved)) if *solved > 0 => Mark::Solved,
            Some((tried, _)) if *tried > 0 => Mark::Tried,
            _ => Mark::New,
        }
    }

    /// As the browser keeps it: `id:judged:right` joined by `;` (no JSON
    /// parser in the bundle for this).
    #[must_use]
    pub fn to_text(&self) -> String {
        self.counts
            .iter()
            .map(|(id, (tried, solved))| format!("{id}:{tried}:{solved}"))
            .collect::<Vec<_>>()
            .join(";")
    }

    /// Reads [`Self::to_text`]'s text; parts that are not of a known
    /// exercise with two counts are dropped (storage is the user's to edit).
    #[must_use]
    pub fn from_text(text: &str) -> Self {
        let mut progress = Self::default();
        // One by one: collecting into the map would sort, and bring a sort
        // into the web bundle for this alone.
        for part in text.split(';') {
            let mut pieces = part.split(':');
            let mut read = || -> Option<(ExerciseId, u32, u32)> {
                let id = ExerciseId::parse(pieces.next()?).ok()?;
                let tried: u32 = pieces.next()?.parse().ok()?;
                let solved: u32 = pieces.next()?.parse().ok()?;
                (pieces.next().is_none() && solved <= tried).then_some((id, tried, solved))
            };
            if let Some((id, tried, solved)) = read() {
                progress
                    .counts
                    .insert(id.name().to_owned(), (tried, solved));
            }
        }
        progress
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_counts_and_survives_its_text() {
        let mut progress = Progress::default();
        assert_eq!(progress.mark(ExerciseId::QuatOf), Mark::New);
        progress.record(ExerciseId::QuatOf, false);
        assert_eq!(progress.mark(ExerciseId::QuatOf), Mark::Tried);
        progress.record(ExerciseId::QuatOf, true);
        progress.record(ExerciseId::EulerLock, false);
        assert_eq!(progress.mark(ExerciseId::QuatOf), Mark::Solved);
        let text = progress.to_text();
        assert_eq!(text, "euler-lock:1:0;quat-of:2:1");
        assert_eq!(Progress::from_text(&text), progress);
        let kept = Progress::from_text(
            "quat-of:2:1;nonsense;quat-of:x:1;euler-lock:1:5;match-ghost:3:3:3",
        );
        assert_eq!(kept.to_text(), "quat-of:2:1");
    }
}
