//! The Euler lesson's exercises: the angles of a matrix in a convention,
//! and two triples of a locked orientation.

use super::super::trig::cos_sin_deg;
use super::super::{
    Answer, AnswerForm, Detail, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64,
    Tolerance,
};
use super::{Task, first, matrix_spec, rotation_of};
use crate::euler::EulerSequence;
use crate::gimbal::{equivalent, other_frame};
use crate::rotation::Rotation;
use glam::DQuat;

/// The rotation of `degrees` in `sequence`, from square roots only.
fn exact(sequence: EulerSequence, degrees: [f64; 3]) -> Rotation {
    let [q1, q2, q3] = [0, 1, 2].map(|i| {
        let (c, s) = cos_sin_deg(degrees[i] / 2.0);
        let n = sequence.axes()[i].unit() * s;
        DQuat::from_xyzw(n.x, n.y, n.z, c)
    });
    rotation_of(match sequence.frame() {
        crate::euler::Frame::Intrinsic => q1 * q2 * q3,
        crate::euler::Frame::Extrinsic => q3 * q2 * q1,
    })
}

/// The rotation of a typed triple (degrees) in `sequence`.
fn read(sequence: EulerSequence, degrees: &[f64]) -> Option<Rotation> {
    let angles: [f64; 3] = degrees.get(..3)?.try_into().ok()?;
    Rotation::from_euler(sequence, angles.map(f64::to_radians)).ok()
}

/// The angles of `rotation` in `sequence`, in degrees.
fn angles_of(rotation: &Rotation, sequence: EulerSequence) -> [f64; 3] {
    rotation.euler(sequence).angles_rad.map(f64::to_degrees)
}

/// What a wrong triple of `sequence` for `right` most likely is.
fn diagnose(
    sequence: EulerSequence,
    right: Rotation,
    t: &[f64],
    tolerance: &Tolerance,
) -> Diagnosis {
    let near = |r: Option<Rotation>, target: Rotation| tolerance.rotations(r, target);
    let swapped = [t[2], t[1], t[0]];
    let convention = EulerSequence::ALL
        .into_iter()
        .filter(|k| *k != sequence)
        .find(|k| near(read(*k, t), right));
    let radians = Rotation::from_euler(sequence, [t[0], t[1], t[2]]).ok();
    first([
        (near(read(sequence, t), right.inverse()), Diagnosis::Inverse),
        (
            near(read(other_frame(sequence), t), right),
            Diagnosis::Extrinsic { asked: sequence },
        ),
        (
            near(read(sequence, &swapped), right),
            Diagnosis::AngleOrder { asked: sequence },
        ),
        (
            convention.is_some(),
            Diagnosis::Convention {
                used: convention.unwrap_or(sequence),
                asked: sequence,
            },
        ),
        (near(radians, right), Diagnosis::Radians),
    ])
}

/// The triples a student gives for `right` with each known mistake.
fn triple_mistakes(
    sequence: EulerSequence,
    right: &Rotation,
    expected: [f64; 3],
) -> Vec<(Diagnosis, [f64; 3])> {
    let mut mistakes = vec![
        (Diagnosis::Inverse, angles_of(&right.inverse(), sequence)),
        (
            Diagnosis::Extrinsic { asked: sequence },
            angles_of(right, other_frame(sequence)),
        ),
        (
            Diagnosis::AngleOrder { asked: sequence },
            [expected[2], expected[1], expected[0]],
        ),
    ];
    // The other conventions, but for the one that is the swapped triple's
    // (XYZ's angles backwards are zyx's).
    for used in EulerSequence::ALL {
        if used != sequence && used != other_frame(sequence) && used != equivalent(sequence) {
            mistakes.push((
                Diagnosis::Convention {
                    used,
                    asked: sequence,
                },
                angles_of(right, used),
            ));
        }
    }
    mistakes.push((Diagnosis::Radians, expected.map(f64::to_radians)));
    mistakes
}

/// The given data of both: the rotation as a matrix, and the convention.
fn given(rotation: &Rotation, sequence: EulerSequence) -> Vec<Given> {
    vec![
        Given::new(
            "rotation",
            GivenValue::Rotation(matrix_spec(&rotation.matrix())),
        ),
        Given::new("convention", GivenValue::Convention(sequence)),
    ]
}

/// A convention, for drawing.
fn draw_sequence(rng: &mut SplitMix64) -> EulerSequence {
    rng.pick(&EulerSequence::ALL)
}

/// First and third angles: multiples of 15°, not 0.
fn draw_outer(rng: &mut SplitMix64) -> f64 {
    let steps = loop {
        let s = rng.int(-11, 12);
        if s != 0 {
            break s;
        }
    };
    f64::from(steps) * 15.0
}

/// `euler-angles`: θ₁, θ₂, θ₃ of a matrix in a convention.
#[derive(Debug)]
pub(crate) struct EulerAnglesTask {
    sequence: EulerSequence,
    degrees: [f64; 3],
}

impl EulerAnglesTask {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let sequence = draw_sequence(rng);
        let middle = if sequence.is_proper() {
            f64::from(rng.int(1, 11)) * 15.0
        } else {
            let s = loop {
                let s = rng.int(-5, 5);
                if s != 0 {
                    break s;
                }
            };
            f64::from(s) * 15.0
        };
        Self {
            sequence,
            degrees: [draw_outer(rng), middle, draw_outer(rng)],
        }
    }

    fn rotation(&self) -> Rotation {
        exact(self.sequence, self.degrees)
    }
}

impl Task for EulerAnglesTask {
    fn given(&self) -> Vec<Given> {
        given(&self.rotation(), self.sequence)
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Euler(self.sequence))
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(self.degrees.to_vec())
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let t = answer.numbers();
        if t.len() != 3 {
            return Err(Diagnosis::None);
        }
        if tolerance.rotations(read(self.sequence, t), self.rotation()) {
            return Ok(());
        }
        Err(diagnose(self.sequence, self.rotation(), t, tolerance))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        triple_mistakes(self.sequence, &self.rotation(), self.degrees)
            .into_iter()
            .map(|(d, t)| (d, Answer::Numbers(t.to_vec())))
            .collect()
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        super::off_degrees(self.answer_rotation(answer), self.rotation())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        read(self.sequence, answer.numbers())
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.rotation())
    }
}

/// Whether two triples are the same up to whole turns of each angle.
fn same_triple(a: &[f64], b: &[f64], tolerance: &Tolerance) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| ((x - y + 180.0).rem_euclid(360.0) - 180.0).abs() <= tolerance.rotation_deg)
}

/// `euler-lock`: two different triples of an orientation at gimbal lock.
#[derive(Debug)]
pub(crate) struct EulerLock {
    sequence: EulerSequence,
    degrees: [f64; 3],
    /// The second triple: θ₁ and θ₃ moved together by the same amount.
    second: [f64; 3],
}

impl EulerLock {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let sequence = draw_sequence(rng);
        let middle = if sequence.is_proper() {
            rng.pick(&[0.0, 180.0])
        } else {
            rng.pick(&[90.0, -90.0])
        };
        let degrees = [draw_outer(rng), middle, draw_outer(rng)];
        let shift = rng.pick(&[30.0, 45.0, 60.0, 90.0]);
        let right = exact(sequence, degrees);
        // At lock only θ₁ + θ₃ or θ₁ − θ₃ is fixed: one of these keeps it.
        let plus = [degrees[0] + shift, middle, degrees[2] - shift];
        let minus = [degrees[0] + shift, middle, degrees[2] + shift];
        let second = if exact(sequence, plus).angle_to(&right) < 1e-9 {
            plus
        } else {
            minus
        };
        // Into (−180°, 180°], as a student would write them.
        let second = second.map(|a| 180.0 - (180.0 - a).rem_euclid(360.0));
        Self {
            sequence,
            degrees,
            second,
        }
    }

    fn rotation(&self) -> Rotation {
        exact(self.sequence, self.degrees)
    }
}

impl Task for EulerLock {
    fn given(&self) -> Vec<Given> {
        given(&self.rotation(), self.sequence)
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::EulerPair(self.sequence))
    }

    fn expected(&self) -> Answer {
        Answer::Numbers([self.degrees, self.second].concat())
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let t = answer.numbers();
        if t.len() != 6 {
            return Err(Diagnosis::None);
        }
        let right = self.rotation();
        let (a, b) = t.split_at(3);
        let wrong = [a, b]
            .into_iter()
            .find(|triple| !tolerance.rotations(read(self.sequence, triple), right));
        match wrong {
            None if same_triple(a, b, tolerance) => Err(Diagnosis::None),
            None => Ok(()),
            Some(triple) => Err(diagnose(self.sequence, right, triple, tolerance)),
        }
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let right = self.rotation();
        // Each mistake in the first triple, the second right.
        let mut mistakes: Vec<(Diagnosis, Answer)> =
            triple_mistakes(self.sequence, &right, self.degrees)
                .into_iter()
                .filter(|(d, _)| {
                    matches!(
                        d,
                        Diagnosis::Inverse | Diagnosis::Radians | Diagnosis::Extrinsic { .. }
                    )
                })
                .map(|(d, t)| (d, Answer::Numbers([t, self.second].concat())))
                .collect();
        mistakes.push((
            Diagnosis::None,
            Answer::Numbers([self.degrees, self.degrees].concat()),
        ));
        mistakes
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        let t = answer.numbers();
        let right = self.rotation();
        let worst = t
            .chunks(3)
            .filter_map(|triple| read(self.sequence, triple))
            .map(|r| r.angle_to(&right).to_degrees())
            .fold(None, |m: Option<f64>, a| Some(m.map_or(a, |m| m.max(a))));
        worst.map(Off::Degrees)
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        read(self.sequence, answer.numbers())
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.rotation())
    }

    fn detail(&self, answer: &Answer) -> Option<Detail> {
        let t = answer.numbers();
        let tolerance = self.tolerance();
        let right = self.rotation();
        let both_right = t.len() == 6
            && t.chunks(3)
                .all(|triple| tolerance.rotations(read(self.sequence, triple), right));
        (both_right && same_triple(&t[..3], &t[3..], &tolerance)).then_some(Detail::SameTriple)
    }
}
