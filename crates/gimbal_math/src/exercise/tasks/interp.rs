//! The interpolation lesson's exercises: slerp at t, and which method
//! drew a path.

use super::super::{
    Answer, AnswerForm, Choice, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64,
    Tolerance,
};
use super::{
    AXES, COORDINATE_AXES, Task, Turn, either_sign, first, is_unit, off_degrees, quat_numbers,
    quat_rotation, scalar_last_numbers, scalar_last_rotation,
};
use crate::euler::EulerSequence;
use crate::interpolate::{Arc, Endpoint, Method, interpolate, matrix, slerp};
use crate::rotation::Rotation;
use glam::DMat3;

/// Fractions of the way: never ½, where nlerp and slerp agree.
const TS: [f64; 8] = [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8];

/// Angles of the endpoints: large, so that the methods part.
const END_ANGLES: [f64; 6] = [90.0, 120.0, 135.0, 150.0, 165.0, 180.0];

/// The conventions whose Euler lerp a student may have done instead.
const EULER_LERPS: [&str; 4] = ["ZYX", "XYZ", "zyx", "xyz"];

/// Whether Euler lerp in `sequence` is well defined between `from` and
/// `to`: no angle at ±180° (where the last bit decides its sign, and so the
/// whole path) and neither end at gimbal lock.
fn euler_lerp_is_defined(sequence: EulerSequence, ends: [&Turn; 2]) -> bool {
    ends.iter().all(|end| {
        let angles = end.rotation().euler(sequence);
        !angles.gimbal_lock
            && angles
                .angles_rad
                .iter()
                .all(|a| (a.abs() - std::f64::consts::PI).abs() > 1e-6)
    })
}

/// An endpoint, given as axis and angle.
fn ends_given(name: &'static str, end: &Turn) -> Given {
    Given::new(name, GivenValue::Rotation(end.spec()))
}

/// `interp-slerp`: slerp from one rotation to another at t.
#[derive(Debug)]
pub(crate) struct InterpSlerp {
    from: Turn,
    to: Turn,
    t: f64,
}

impl InterpSlerp {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            from: Turn::draw(rng, &COORDINATE_AXES, &[30.0, 45.0, 60.0, 90.0]),
            to: Turn::draw(rng, &AXES, &END_ANGLES),
            t: rng.pick(&TS),
        }
    }

    fn ends(&self) -> (Endpoint, Endpoint) {
        (self.from.rotation().into(), self.to.rotation().into())
    }

    fn result(&self, arc: Arc) -> Rotation {
        slerp(&self.from.rotation(), &self.to.rotation(), self.t, arc)
    }

    /// The other methods' results: qlerp's own (not unit) quaternion, and
    /// the rotations of nlerp, Euler lerps and orthonormalised matrix lerp.
    fn others(&self) -> Vec<(Method, Vec<f64>)> {
        let (a, b) = self.ends();
        let mut methods = vec![Method::QuatLerp, Method::Nlerp];
        methods.extend(
            EULER_LERPS
                .iter()
                .filter_map(|name| EulerSequence::parse(name).ok())
                .map(Method::EulerLerp),
        );
        methods.push(Method::MatrixLerpOrthonormalised);
        methods
            .into_iter()
            .filter_map(|method| {
                let sample = interpolate(method, &a, &b, self.t);
                let q = sample.quat.or_else(|| {
                    Rotation::from_matrix(sample.matrix)
                        .ok()
                        .map(|(r, _)| r.quat())
                })?;
                Some((method, quat_numbers(q)))
            })
            .collect()
    }
}

impl Task for InterpSlerp {
    fn given(&self) -> Vec<Given> {
        vec![
            ends_given("from", &self.from),
            ends_given("to", &self.to),
            Given::new("t", GivenValue::Number(self.t)),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Quat)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(quat_numbers(self.result(Arc::Short).quat()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let right = self.result(Arc::Short);
        let rotation = quat_rotation(a);
        if is_unit(a, tolerance) && tolerance.rotations(rotation, right) {
            return Ok(());
        }
        let method = self.others().into_iter().find(|(method, q)| match method {
            Method::QuatLerp => either_sign(tolerance, a, q),
            _ => {
                is_unit(a, tolerance)
                    && tolerance.rotations(rotation, quat_rotation(q).unwrap_or(right))
            }
        });
        Err(first([
            (
                tolerance.rotations(scalar_last_rotation(a), right),
                Diagnosis::ScalarLast,
            ),
            (
                !is_unit(a, tolerance) && tolerance.rotations(rotation, right),
                Diagnosis::NotUnit,
            ),
            (
                tolerance.rotations(rotation, self.result(Arc::Long)),
                Diagnosis::LongWay,
            ),
            (
                method.is_some(),
                Diagnosis::Method {
                    answered: method.map_or(Method::Slerp, |(m, _)| m),
                    right: Method::Slerp,
                },
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let q = self.result(Arc::Short).quat();
        let mut mistakes = vec![
            (
                Diagnosis::ScalarLast,
                Answer::Numbers(scalar_last_numbers(q)),
            ),
            (Diagnosis::NotUnit, Answer::Numbers(quat_numbers(q * 0.5))),
            (
                Diagnosis::LongWay,
                Answer::Numbers(quat_numbers(self.result(Arc::Long).quat())),
            ),
        ];
        for (method, numbers) in self.others() {
            mistakes.push((
                Diagnosis::Method {
                    answered: method,
                    right: Method::Slerp,
                },
                Answer::Numbers(numbers),
            ));
        }
        mistakes
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        off_degrees(self.answer_rotation(answer), self.result(Arc::Short))
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        quat_rotation(answer.numbers())
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.result(Arc::Short))
    }

    fn well_posed(&self) -> bool {
        EULER_LERPS
            .iter()
            .filter_map(|name| EulerSequence::parse(name).ok())
            .all(|sequence| euler_lerp_is_defined(sequence, [&self.from, &self.to]))
    }
}

/// The choices of `interp-method`.
pub(crate) const METHOD_CHOICES: &[Choice] = &[
    Choice {
        id: "mlerp",
        aliases: &["matrix", "matrix lerp"],
    },
    Choice {
        id: "euler",
        aliases: &["euler lerp", "euler angles"],
    },
    Choice {
        id: "nlerp",
        aliases: &["normalised lerp", "normalized lerp"],
    },
    Choice {
        id: "slerp",
        aliases: &["spherical", "spherical lerp"],
    },
];

/// Where along the path the given samples are.
pub(crate) const PATH_TS: [f64; 3] = [0.25, 0.5, 0.75];

/// `interp-method`: which method drew the path between two rotations.
#[derive(Debug)]
pub(crate) struct InterpMethod {
    from: Turn,
    to: Turn,
    convention: EulerSequence,
    /// Index into [`METHOD_CHOICES`].
    drawn: usize,
}

impl InterpMethod {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let conventions = ["ZYX", "XYZ", "ZXZ"];
        Self {
            from: Turn::draw(rng, &COORDINATE_AXES, &[30.0, 45.0, 60.0]),
            to: Turn::draw(rng, &AXES, &[120.0, 135.0, 150.0]),
            convention: EulerSequence::parse(rng.pick(&conventions))
                .unwrap_or(EulerSequence::ALL[5]),
            drawn: rng.below(METHOD_CHOICES.len()),
        }
    }

    /// The method of a choice.
    pub fn method(&self, choice: usize) -> Method {
        match choice {
            0 => Method::MatrixLerp,
            1 => Method::EulerLerp(self.convention),
            2 => Method::Nlerp,
            _ => Method::Slerp,
        }
    }

    /// What choosing `choice` instead of the drawn method is.
    fn mistaken(&self, choice: usize) -> Diagnosis {
        Diagnosis::Method {
            answered: self.method(choice),
            right: self.method(self.drawn),
        }
    }

    fn path(&self, choice: usize) -> Vec<DMat3> {
        let (a, b): (Endpoint, Endpoint) = (self.from.rotation().into(), self.to.rotation().into());
        PATH_TS
            .iter()
            .map(|&t| matrix(self.method(choice), &a, &b, t))
            .collect()
    }
}

impl Task for InterpMethod {
    fn given(&self) -> Vec<Given> {
        vec![
            ends_given("from", &self.from),
            ends_given("to", &self.to),
            Given::new("convention", GivenValue::Convention(self.convention)),
            Given::new("path", GivenValue::Path(self.path(self.drawn))),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Choice(METHOD_CHOICES)
    }

    fn expected(&self) -> Answer {
        Answer::Choice(self.drawn)
    }

    fn judge(&self, answer: &Answer, _: &Tolerance) -> Result<(), Diagnosis> {
        super::judge_choice(answer, self.drawn, |c| self.mistaken(c))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        super::other_choices(METHOD_CHOICES.len(), self.drawn, |c| self.mistaken(c))
    }

    fn off(&self, _: &Answer) -> Option<Off> {
        None
    }

    fn picture(&self) -> Option<super::super::Picture> {
        Some(super::super::Picture::Path {
            method: self.method(self.drawn),
            from: self.from.rotation(),
            to: self.to.rotation(),
        })
    }

    fn well_posed(&self) -> bool {
        if !euler_lerp_is_defined(self.convention, [&self.from, &self.to]) {
            return false;
        }
        // Every other method's samples are visibly elsewhere.
        let drawn = self.path(self.drawn);
        (0..METHOD_CHOICES.len())
            .filter(|c| *c != self.drawn)
            .all(|c| {
                let gap = self
                    .path(c)
                    .iter()
                    .zip(&drawn)
                    .map(|(a, b)| {
                        let d = *a - *b;
                        (d.x_axis.length_squared()
                            + d.y_axis.length_squared()
                            + d.z_axis.length_squared())
                        .sqrt()
                    })
                    .fold(0.0, f64::max);
                gap > 0.1
            })
    }
}
