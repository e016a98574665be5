//! The quaternion lesson's exercises: the quaternion of a rotation, a
//! product of two, and a vector turned by the sandwich product.

use super::super::{
    Answer, AnswerForm, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64, Tolerance,
};
use super::{
    AXES, COORDINATE_AXES, TURN_ANGLES, Task, Turn, either_sign, first, is_unit, matrix_spec,
    off_degrees, quat_numbers, quat_rotation, rotation_of, scalar_last_numbers,
    scalar_last_rotation, small_vector,
};
use crate::rotation::Rotation;
use crate::spec::RotationSpec;
use glam::{DQuat, DVec3};

/// The spec `quat:w,x,y,z` of `q`.
fn quat_spec(q: DQuat) -> RotationSpec {
    RotationSpec::Quat([q.w, q.x, q.y, q.z].map(super::super::tidy))
}

/// How a typed quaternion compares: the readings every quaternion answer
/// shares, in the order of [`Diagnosis`].
fn quat_mistake(a: &[f64], right: Rotation, tolerance: &Tolerance) -> [(bool, Diagnosis); 3] {
    let rotation = quat_rotation(a);
    [
        (
            tolerance.rotations(rotation, right.inverse()),
            Diagnosis::Inverse,
        ),
        (
            tolerance.rotations(scalar_last_rotation(a), right),
            Diagnosis::ScalarLast,
        ),
        (
            !is_unit(a, tolerance) && tolerance.rotations(rotation, right),
            Diagnosis::NotUnit,
        ),
    ]
}

/// A right quaternion: unit, and the rotation (either sign).
fn quat_right(a: &[f64], right: Rotation, tolerance: &Tolerance) -> bool {
    is_unit(a, tolerance) && tolerance.rotations(quat_rotation(a), right)
}

/// `quat-of`: the quaternion of a rotation given as axis–angle or matrix.
#[derive(Debug)]
pub(crate) struct QuatOf {
    turn: Turn,
    as_matrix: bool,
}

impl QuatOf {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
            as_matrix: rng.coin(),
        }
    }

    /// What the half-angle slip gives: cos ω and sin ω · n, a turn by 2ω.
    fn full_angle(&self) -> DQuat {
        self.turn.with_angle(self.turn.angle_deg * 2.0).quat()
    }
}

impl Task for QuatOf {
    fn given(&self) -> Vec<Given> {
        let spec = if self.as_matrix {
            matrix_spec(&self.turn.matrix())
        } else {
            self.turn.spec()
        };
        vec![Given::new("rotation", GivenValue::Rotation(spec))]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Quat)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(quat_numbers(self.turn.rotation().quat()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let right = self.turn.rotation();
        if quat_right(a, right, tolerance) {
            return Ok(());
        }
        let rotation = quat_rotation(a);
        let half = self.turn.with_angle(self.turn.angle_deg / 2.0).rotation();
        let [inverse, scalar_last, not_unit] = quat_mistake(a, right, tolerance);
        let (c, s) = super::super::trig::cos_sin_deg(self.turn.angle_deg / 2.0);
        let raw = self.turn.raw_axis() * s;
        let unnormalised_axis =
            !self.turn.axis_is_unit() && either_sign(tolerance, a, &[c, raw.x, raw.y, raw.z]);
        Err(first([
            inverse,
            scalar_last,
            (
                tolerance.rotations(rotation, rotation_of(self.full_angle()))
                    || tolerance.rotations(rotation, half),
                Diagnosis::HalfAngle,
            ),
            (not_unit.0 || unnormalised_axis, Diagnosis::NotUnit),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let q = self.turn.rotation().quat();
        let not_unit = if self.turn.axis_is_unit() {
            q * 2.0
        } else {
            let (c, s) = super::super::trig::cos_sin_deg(self.turn.angle_deg / 2.0);
            let raw = self.turn.raw_axis() * s;
            DQuat::from_xyzw(raw.x, raw.y, raw.z, c)
        };
        vec![
            (
                Diagnosis::Inverse,
                Answer::Numbers(quat_numbers(q.conjugate())),
            ),
            (
                Diagnosis::ScalarLast,
                Answer::Numbers(scalar_last_numbers(q)),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(quat_numbers(self.full_angle())),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(quat_numbers(
                    self.turn.with_angle(self.turn.angle_deg / 2.0).quat(),
                )),
            ),
            (Diagnosis::NotUnit, Answer::Numbers(quat_numbers(not_unit))),
        ]
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(self.answer_rotation(answer), self.turn.rotation())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        quat_rotation(answer.numbers())
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }
}

/// `quat-product`: q₁q₂ of two quaternions about different axes.
#[derive(Debug)]
pub(crate) struct QuatProduct {
    q1: Turn,
    q2: Turn,
}

impl QuatProduct {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let angles = [60.0, 90.0, 120.0, 180.0];
        let q1 = Turn::draw(rng, &COORDINATE_AXES, &angles);
        let q2 = loop {
            let q2 = Turn::draw(rng, &AXES, &angles);
            if q2.axis != q1.axis {
                break q2;
            }
        };
        Self { q1, q2 }
    }

    fn product(&self) -> Rotation {
        rotation_of(self.q1.quat() * self.q2.quat())
    }
}

impl Task for QuatProduct {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("q1", GivenValue::Rotation(quat_spec(self.q1.quat()))),
            Given::new("q2", GivenValue::Rotation(quat_spec(self.q2.quat()))),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Quat)
    }

    fn expected(&self) -> Answer {
        // The product as multiplied, not its canonical sign: what the
        // student's arithmetic gives (either sign is right).
        Answer::Numbers(quat_numbers(self.q1.quat() * self.q2.quat()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let right = self.product();
        if quat_right(a, right, tolerance) {
            return Ok(());
        }
        let [inverse, scalar_last, not_unit] = quat_mistake(a, right, tolerance);
        let reversed = rotation_of(self.q2.quat() * self.q1.quat());
        Err(first([
            inverse,
            scalar_last,
            not_unit,
            (quat_right(a, reversed, tolerance), Diagnosis::Order),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let q = self.q1.quat() * self.q2.quat();
        vec![
            (
                Diagnosis::Inverse,
                Answer::Numbers(quat_numbers(q.conjugate())),
            ),
            (
                Diagnosis::ScalarLast,
                Answer::Numbers(scalar_last_numbers(q)),
            ),
            (Diagnosis::NotUnit, Answer::Numbers(quat_numbers(q * 2.0))),
            (
                Diagnosis::Order,
                Answer::Numbers(quat_numbers(self.q2.quat() * self.q1.quat())),
            ),
        ]
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(self.answer_rotation(answer), self.product())
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        quat_rotation(answer.numbers())
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.product())
    }
}

/// `quat-rotate`: q v q⁻¹.
#[derive(Debug)]
pub(crate) struct QuatRotate {
    turn: Turn,
    v: DVec3,
}

impl QuatRotate {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
            v: small_vector(rng, -2, 2),
        }
    }

    fn turned(&self, q: DQuat) -> Vec<f64> {
        (rotation_of(q).matrix() * self.v).to_array().to_vec()
    }

    /// The given quaternion read scalar last: (x, y, z, w) taken as (w, x, y, z).
    fn misread(&self) -> DQuat {
        let q = self.turn.quat();
        DQuat::from_xyzw(q.w, q.x, q.y, q.z)
    }
}

impl Task for QuatRotate {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new(
                "rotation",
                GivenValue::Rotation(quat_spec(self.turn.quat())),
            ),
            Given::new("v", GivenValue::Vector(self.v)),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Vector)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(self.turned(self.turn.quat()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let near = |q: DQuat| tolerance.numbers(a, &self.turned(q));
        if near(self.turn.quat()) {
            return Ok(());
        }
        let angle = self.turn.angle_deg;
        Err(first([
            (near(self.turn.quat().conjugate()), Diagnosis::Inverse),
            (
                self.misread().length() > 0.1 && near(self.misread()),
                Diagnosis::ScalarLast,
            ),
            (
                near(self.turn.with_angle(angle / 2.0).quat())
                    || near(self.turn.with_angle(angle * 2.0).quat()),
                Diagnosis::HalfAngle,
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let mut mistakes = vec![
            (
                Diagnosis::Inverse,
                Answer::Numbers(self.turned(self.turn.quat().conjugate())),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(
                    self.turned(self.turn.with_angle(self.turn.angle_deg / 2.0).quat()),
                ),
            ),
            (
                Diagnosis::HalfAngle,
                Answer::Numbers(
                    self.turned(self.turn.with_angle(self.turn.angle_deg * 2.0).quat()),
                ),
            ),
        ];
        if self.misread().length() > 0.1 {
            mistakes.push((
                Diagnosis::ScalarLast,
                Answer::Numbers(self.turned(self.misread())),
            ));
        }
        mistakes
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }

    fn well_posed(&self) -> bool {
        self.turn.moves(self.v)
    }
}
