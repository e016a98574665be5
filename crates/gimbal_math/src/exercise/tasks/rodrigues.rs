//! The Rodrigues lesson's exercises: the axis and angle of a matrix, a
//! point turned by the formula, and the rotation vector.

use super::super::trig::cos_sin_deg;
use super::super::{
    Answer, AnswerForm, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64, Tolerance,
};
use super::{AXES, TURN_ANGLES, Task, Turn, first, matrix_spec, off_degrees, small_vector};
use crate::rotation::Rotation;
use glam::DVec3;

/// The rotation of a typed `nx, ny, nz, ω` with the angle scaled by `factor`
/// (1 for degrees as asked; 180/π reads the angle as radians).
fn axis_angle(a: &[f64], factor: f64) -> Option<Rotation> {
    (a.len() == 4)
        .then(|| {
            Rotation::from_axis_angle(DVec3::new(a[0], a[1], a[2]), (a[3] * factor).to_radians())
                .ok()
        })
        .flatten()
}

/// `axis-angle-of`: the axis and angle of a rotation matrix.
#[derive(Debug)]
pub(crate) struct AxisAngleOf {
    turn: Turn,
}

impl AxisAngleOf {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
        }
    }

    fn numbers(&self, angle_deg: f64) -> Answer {
        let n = self.turn.unit_axis();
        Answer::Numbers(vec![n.x, n.y, n.z, angle_deg])
    }
}

impl Task for AxisAngleOf {
    fn given(&self) -> Vec<Given> {
        vec![Given::new(
            "rotation",
            GivenValue::Rotation(matrix_spec(&self.turn.matrix())),
        )]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::AxisAngle)
    }

    fn expected(&self) -> Answer {
        self.numbers(self.turn.angle_deg)
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let right = self.turn.rotation();
        let near =
            |factor: f64, target: Rotation| tolerance.rotations(axis_angle(a, factor), target);
        if near(1.0, right) {
            return Ok(());
        }
        Err(first([
            (near(1.0, right.inverse()), Diagnosis::Inverse),
            (
                near(180.0 / std::f64::consts::PI, right),
                Diagnosis::Radians,
            ),
            (near(2.0, right) || near(0.5, right), Diagnosis::HalfAngle),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let angle = self.turn.angle_deg;
        vec![
            (Diagnosis::Inverse, self.numbers(-angle)),
            (Diagnosis::Radians, self.numbers(angle.to_radians())),
            (Diagnosis::HalfAngle, self.numbers(angle / 2.0)),
            (Diagnosis::HalfAngle, self.numbers(angle * 2.0)),
        ]
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(self.answer_rotation(answer), self.turn.rotation())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        axis_angle(answer.numbers(), 1.0)
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }
}

/// The Rodrigues formula with the axis as written (not normalised):
/// `p cos ω + (n × p) sin ω + n (n · p)(1 − cos ω)`.
fn rodrigues_raw(turn: &Turn, p: DVec3) -> DVec3 {
    let (c, s) = cos_sin_deg(turn.angle_deg);
    let n = turn.raw_axis();
    p * c + n.cross(p) * s + n * n.dot(p) * (1.0 - c)
}

/// `rodrigues-point`: p turned about an axis.
#[derive(Debug)]
pub(crate) struct RodriguesPoint {
    turn: Turn,
    p: DVec3,
}

impl RodriguesPoint {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
            p: small_vector(rng, -2, 2),
        }
    }

    fn turned(&self, turn: &Turn) -> Vec<f64> {
        (turn.matrix() * self.p).to_array().to_vec()
    }
}

impl Task for RodriguesPoint {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("rotation", GivenValue::Rotation(self.turn.spec())),
            Given::new("p", GivenValue::Vector(self.p)),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Vector)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(self.turned(&self.turn))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let angle = self.turn.angle_deg;
        let near =
            |angle_deg: f64| tolerance.numbers(a, &self.turned(&self.turn.with_angle(angle_deg)));
        if near(angle) {
            return Ok(());
        }
        Err(first([
            (near(-angle), Diagnosis::Inverse),
            (near(angle / 2.0) || near(angle * 2.0), Diagnosis::HalfAngle),
            (
                !self.turn.axis_is_unit()
                    && tolerance.numbers(a, &rodrigues_raw(&self.turn, self.p).to_array()),
                Diagnosis::NotUnit,
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let angle = self.turn.angle_deg;
        let mut mistakes = vec![
            (
                Diagnosis::Inverse,
                Answer::Numbers(self.turned(&self.turn.with_angle(-angle))),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(self.turned(&self.turn.with_angle(angle / 2.0))),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(self.turned(&self.turn.with_angle(angle * 2.0))),
            ),
        ];
        if !self.turn.axis_is_unit() {
            let raw = rodrigues_raw(&self.turn, self.p).to_array().to_vec();
            mistakes.push((Diagnosis::NotUnit, Answer::Numbers(raw)));
        }
        mistakes
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }

    fn well_posed(&self) -> bool {
        self.turn.moves(self.p)
    }
}

/// `rotvec-of`: the rotation vector, in radians, of an axis and angle.
#[derive(Debug)]
pub(crate) struct RotvecOf {
    turn: Turn,
}

impl RotvecOf {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
        }
    }

    /// ω · n̂ with ω scaled by `factor`, in radians.
    fn vector(&self, factor: f64) -> Vec<f64> {
        (self.turn.unit_axis() * (self.turn.angle_deg * factor).to_radians())
            .to_array()
            .to_vec()
    }
}

/// The rotation of a typed rotation vector scaled by `factor`.
fn rotvec(a: &[f64], factor: f64) -> Option<Rotation> {
    (a.len() == 3)
        .then(|| Rotation::from_rotvec(DVec3::new(a[0], a[1], a[2]) * factor).ok())
        .flatten()
}

impl Task for RotvecOf {
    fn given(&self) -> Vec<Given> {
        vec![Given::new(
            "rotation",
            GivenValue::Rotation(self.turn.spec()),
        )]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::RotVec)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(self.vector(1.0))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let right = self.turn.rotation();
        let near = |factor: f64, target: Rotation| tolerance.rotations(rotvec(a, factor), target);
        if near(1.0, right) {
            return Ok(());
        }
        let raw = (self.turn.raw_axis() * self.turn.angle_deg.to_radians()).to_array();
        Err(first([
            (near(1.0, right.inverse()), Diagnosis::Inverse),
            (
                near(std::f64::consts::PI / 180.0, right),
                Diagnosis::Degrees,
            ),
            (near(2.0, right) || near(0.5, right), Diagnosis::HalfAngle),
            (
                !self.turn.axis_is_unit() && tolerance.numbers(a, &raw),
                Diagnosis::NotUnit,
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let mut mistakes = vec![
            (Diagnosis::Inverse, Answer::Numbers(self.vector(-1.0))),
            (
                Diagnosis::Degrees,
                Answer::Numbers(self.vector(180.0 / std::f64::consts::PI)),
            ),
            (Diagnosis::HalfAngle, Answer::Numbers(self.vector(0.5))),
            (Diagnosis::HalfAngle, Answer::Numbers(self.vector(2.0))),
        ];
        if !self.turn.axis_is_unit() {
            let raw = self.turn.raw_axis() * self.turn.angle_deg.to_radians();
            mistakes.push((Diagnosis::NotUnit, Answer::Numbers(raw.to_array().to_vec())));
        }
        mistakes
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(self.answer_rotation(answer), self.turn.rotation())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        rotvec(answer.numbers(), 1.0)
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }
}
