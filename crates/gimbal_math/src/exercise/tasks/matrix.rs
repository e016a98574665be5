//! The rotation-matrix lesson's exercises: the matrix of an axis and
//! angle, the inverse of a matrix, and whether a matrix is a rotation.

use super::super::trig::cos_sin_deg;
use super::super::{
    Answer, AnswerForm, Choice, Detail, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64,
    Tolerance,
};
use super::{AXES, COORDINATE_AXES, TURN_ANGLES, Task, Turn, first, from_rows, matrix_spec, rows};
use crate::matrix_check::OrthonormalityReport;
use crate::rodrigues::skew;
use crate::rotation::Rotation;
use glam::{DMat3, DVec3};

/// The off of a typed matrix: the angle when it is a rotation, else the
/// distance of its entries.
fn matrix_off(answer: &[f64], right: &DMat3) -> Off {
    match (
        Rotation::from_matrix(from_rows(answer)),
        Rotation::from_matrix(*right),
    ) {
        (Ok((answer, _)), Ok((right, _))) => Off::Degrees(answer.angle_to(&right).to_degrees()),
        _ => Off::between(answer, &rows(right)),
    }
}

/// The rotation of a typed matrix, if it is one.
fn matrix_rotation(answer: &Answer) -> Option<Rotation> {
    let a = answer.numbers();
    (a.len() == 9)
        .then(|| Rotation::from_matrix(from_rows(a)).ok().map(|(r, _)| r))
        .flatten()
}

/// The Rodrigues formula with the axis as written, not normalised: the
/// matrix a student gets who forgets to normalise.
pub(crate) fn rodrigues_unnormalised(turn: &Turn) -> DMat3 {
    let (c, s) = cos_sin_deg(turn.angle_deg);
    let k = skew(turn.raw_axis());
    DMat3::IDENTITY + k * s + k * k * (1.0 - c)
}

/// `matrix-of`: R of a rotation given as axis and angle.
#[derive(Debug)]
pub(crate) struct MatrixOf {
    turn: Turn,
}

impl MatrixOf {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
        }
    }
}

impl Task for MatrixOf {
    fn given(&self) -> Vec<Given> {
        vec![Given::new(
            "rotation",
            GivenValue::Rotation(self.turn.spec()),
        )]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Matrix3)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(rows(&self.turn.matrix()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let near = |m: DMat3| tolerance.numbers(a, &rows(&m));
        if near(self.turn.matrix()) {
            return Ok(());
        }
        let angle = self.turn.angle_deg;
        Err(first([
            (near(self.turn.matrix().transpose()), Diagnosis::Inverse),
            (
                near(self.turn.with_angle(angle / 2.0).matrix())
                    || near(self.turn.with_angle(angle * 2.0).matrix()),
                Diagnosis::HalfAngle,
            ),
            (
                !self.turn.axis_is_unit() && near(rodrigues_unnormalised(&self.turn)),
                Diagnosis::NotUnit,
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let numbers = |m: DMat3| Answer::Numbers(rows(&m));
        let mut mistakes = vec![
            (Diagnosis::Inverse, numbers(self.turn.matrix().transpose())),
            (
                Diagnosis::HalfAngle,
                numbers(self.turn.with_angle(self.turn.angle_deg / 2.0).matrix()),
            ),
            (
                Diagnosis::HalfAngle,
                numbers(self.turn.with_angle(self.turn.angle_deg * 2.0).matrix()),
            ),
        ];
        if !self.turn.axis_is_unit() {
            mistakes.push((
                Diagnosis::NotUnit,
                numbers(rodrigues_unnormalised(&self.turn)),
            ));
        }
        mistakes
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        Some(matrix_off(answer.numbers(), &self.turn.matrix()))
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        matrix_rotation(answer)
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation())
    }
}

/// `matrix-inverse`: R⁻¹ of a rotation matrix.
#[derive(Debug)]
pub(crate) struct MatrixInverse {
    turn: Turn,
}

impl MatrixInverse {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            turn: Turn::draw(rng, &AXES, &TURN_ANGLES),
        }
    }

    fn inverse(&self) -> DMat3 {
        self.turn.matrix().transpose()
    }
}

impl Task for MatrixInverse {
    fn given(&self) -> Vec<Given> {
        vec![Given::new(
            "rotation",
            GivenValue::Rotation(matrix_spec(&self.turn.matrix())),
        )]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Matrix3)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(rows(&self.inverse()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        if tolerance.numbers(a, &rows(&self.inverse())) {
            return Ok(());
        }
        Err(first([(
            tolerance.numbers(a, &rows(&self.turn.matrix())),
            Diagnosis::Inverse,
        )]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        vec![(
            Diagnosis::Inverse,
            Answer::Numbers(rows(&self.turn.matrix())),
        )]
    }

    fn off(&self, answer: &Answer) -> Option<Off> {
        Some(matrix_off(answer.numbers(), &self.inverse()))
    }

    fn answer_rotation(&self, answer: &Answer) -> Option<Rotation> {
        matrix_rotation(answer)
    }

    fn target(&self) -> Option<Rotation> {
        Some(self.turn.rotation().inverse())
    }
}

/// The choices of `matrix-is-rotation`, in the order the tests run: the
/// first test that fails is the answer.
pub(crate) const ROTATION_TEST_CHOICES: &[Choice] = &[
    Choice {
        id: "rotation",
        aliases: &["yes", "is a rotation", "none"],
    },
    Choice {
        id: "lengths",
        aliases: &["length", "unit", "norms", "unit columns"],
    },
    Choice {
        id: "perpendicular",
        aliases: &["orthogonal", "dot", "dot products"],
    },
    Choice {
        id: "determinant",
        aliases: &["det", "reflection", "det = 1"],
    },
];

/// `matrix-is-rotation`: a rotation, or one with a column stretched, two
/// columns not perpendicular, or a column flipped.
#[derive(Debug)]
pub(crate) struct MatrixIsRotation {
    matrix: DMat3,
    /// Index into [`ROTATION_TEST_CHOICES`].
    fails: usize,
}

impl MatrixIsRotation {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let angles = [30.0, 45.0, 60.0, 90.0, 120.0, 180.0];
        let turn = Turn::draw(rng, &COORDINATE_AXES, &angles);
        let r = turn.matrix();
        let fails = rng.below(4);
        let column = rng.below(3);
        let mut cols = [r.x_axis, r.y_axis, r.z_axis];
        let matrix = match fails {
            0 => r,
            1 => {
                cols[column] *= rng.pick(&[2.0, 0.5, 3.0]);
                DMat3::from_cols(cols[0], cols[1], cols[2])
            }
            2 => {
                // Unit columns, one pair at 45° or 60° instead of 90°.
                let (c, s) = cos_sin_deg(rng.pick(&[45.0, 60.0]));
                let skewed = DMat3::from_cols(DVec3::X, DVec3::new(c, s, 0.0), DVec3::Z);
                r * skewed
            }
            _ => {
                cols[column] = -cols[column];
                DMat3::from_cols(cols[0], cols[1], cols[2])
            }
        };
        Self { matrix, fails }
    }

    fn report(&self) -> OrthonormalityReport {
        OrthonormalityReport::of(&self.matrix)
    }
}

impl Task for MatrixIsRotation {
    fn given(&self) -> Vec<Given> {
        vec![Given::new("matrix", GivenValue::Matrix(self.matrix))]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Choice(ROTATION_TEST_CHOICES)
    }

    fn expected(&self) -> Answer {
        Answer::Choice(self.fails)
    }

    fn judge(&self, answer: &Answer, _: &Tolerance) -> Result<(), Diagnosis> {
        super::judge_choice(answer, self.fails, |_| Diagnosis::None)
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        super::other_choices(ROTATION_TEST_CHOICES.len(), self.fails, |_| Diagnosis::None)
    }

    fn off(&self, _: &Answer) -> Option<Off> {
        None
    }

    fn detail(&self, _: &Answer) -> Option<Detail> {
        let report = self.report();
        Some(Detail::MatrixTests {
            lengths: report.column_norms,
            dots: report.column_dots,
            det: report.det,
        })
    }

    fn well_posed(&self) -> bool {
        // The first failing test is the one drawn, by a clear margin.
        let report = self.report();
        let lengths_ok = report.column_norms.iter().all(|n| (n - 1.0).abs() < 1e-9);
        let dots_ok = report.column_dots.iter().all(|d| d.abs() < 1e-9);
        let first_failing = if !lengths_ok {
            1
        } else if !dots_ok {
            2
        } else if report.det < 0.0 {
            3
        } else {
            0
        };
        first_failing == self.fails
    }
}
