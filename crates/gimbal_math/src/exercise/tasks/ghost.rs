//! `match-ghost`: turn the object with a lesson's own controls until it
//! covers a ghost drawn at the target.

use super::super::{Answer, AnswerForm, Diagnosis, Given, Off, SplitMix64, Tolerance};
use super::{AXES, Task, Turn, off_degrees};
use crate::rotation::Rotation;

/// The target's angles: far enough from 0° and 180° that the inverse is
/// another orientation.
const ANGLES: [f64; 6] = [45.0, 60.0, 75.0, 90.0, 105.0, 120.0];

/// `match-ghost`.
#[derive(Debug)]
pub(crate) struct MatchGhost {
    turn: Turn,
}

impl MatchGhost {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &ANGLES),
        }
    }

    fn rotation_of(answer: &Answer) -> Option<Rotation> {
        match answer {
            Answer::Rotation(spec) => spec.rotation().ok().map(|(r, _)| r),
            _ => None,
        }
    }
}

impl Task for MatchGhost {
    fn given(&self) -> Vec<Given> {
        // The target is drawn, never written: its numbers are the solution.
        Vec::new()
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Rotation
    }

    fn expected(&self) -> Answer {
        Answer::Rotation(self.turn.spec())
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let rotation = Self::rotation_of(answer);
        if tolerance.rotations(rotation, self.turn.rotation()) {
            return Ok(());
        }
        Err(super::first([(
            tolerance.rotations(rotation, self.turn.rotation().inverse()),
            Diagnosis::Inverse,
        )]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        vec![(
            Diagnosis::Inverse,
            Answer::Rotation(self.turn.with_angle(-self.turn.angle_deg).spec()),
        )]
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(Self::rotation_of(answer), self.turn.rotation())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        Self::rotation_of(answer)
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }

    fn picture(&self) -> Option<super::super::Picture> {
        Some(super::super::Picture::Target(self.turn.rotation()))
    }

    fn tolerance(&self) -> Tolerance {
        Tolerance {
            rotation_deg: 2.0,
            number: 0.005,
        }
    }
}
