//! The exercises themselves, a file per lesson, each behind [`Task`]; and
//! what they share: the pools of hand-friendly numbers, a turn drawn from
//! them, and the readings of an answer as a rotation.

mod affine;
mod euler;
mod ghost;
mod interp;
mod matrix;
mod quat;
mod rodrigues;
mod view;

use super::trig::cos_sin_deg;
use super::{Answer, AnswerForm, Detail, Diagnosis, ExerciseId, Given, Off, SplitMix64, Tolerance};
use crate::rotation::Rotation;
use crate::spec::RotationSpec;
use glam::{DMat3, DQuat, DVec3};

/// One kind of exercise, drawn. (No `Debug` bound: each vtable would keep
/// its struct's formatting code in the web bundle, never called.)
pub(crate) trait Task {
    /// The given data.
    fn given(&self) -> Vec<Given>;
    /// What is asked.
    fn form(&self) -> AnswerForm;
    /// The right answer.
    fn expected(&self) -> Answer;
    /// `Ok` when `answer` is right within `tolerance`; else the first known
    /// mistake (in [`Diagnosis`]'s order) it fits, or [`Diagnosis::None`].
    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis>;
    /// The answer each known mistake gives.
    fn mistakes(&self) -> Vec<(Diagnosis, Answer)>;
    /// How far off `answer` is: by default the distance of its numbers
    /// from the expected ones (a rotation's angle, or none for a choice,
    /// where a task says so).
    fn off(&self, answer: &Answer) -> Option<Off> {
        Some(Off::between(answer.numbers(), self.expected().numbers()))
    }
    /// The answer's rotation, where it has one.
    fn answer_rotation(&self, _answer: &Answer) -> Option<Rotation> {
        None
    }
    /// The rotation the exercise is about.
    fn target(&self) -> Option<Rotation> {
        None
    }
    /// A fact that explains a wrong answer.
    fn detail(&self, _answer: &Answer) -> Option<Detail> {
        None
    }
    /// How close is right.
    fn tolerance(&self) -> Tolerance {
        Tolerance::default()
    }
    /// What it draws as part of its given data.
    fn picture(&self) -> Option<super::Picture> {
        None
    }
    /// Conditions beyond the mistakes' (a picture that tells the choices apart).
    fn well_posed(&self) -> bool {
        true
    }
}

/// Draws one task of `id`.
pub(crate) type Draw = fn(&mut SplitMix64) -> Box<dyn Task>;

/// The drawer of `id`.
pub(crate) fn drawer(id: ExerciseId) -> Draw {
    fn boxed<T: Task + 'static>(task: T) -> Box<dyn Task> {
        Box::new(task)
    }
    match id {
        ExerciseId::AffineMatrix => |r| boxed(affine::AffineMatrix::draw(r)),
        ExerciseId::AffinePoint => |r| boxed(affine::AffinePoint::draw(r)),
        ExerciseId::AffineOrder => |r| boxed(affine::AffineOrder::draw(r)),
        ExerciseId::MatrixOf => |r| boxed(matrix::MatrixOf::draw(r)),
        ExerciseId::MatrixInverse => |r| boxed(matrix::MatrixInverse::draw(r)),
        ExerciseId::MatrixIsRotation => |r| boxed(matrix::MatrixIsRotation::draw(r)),
        ExerciseId::EulerAngles => |r| boxed(euler::EulerAnglesTask::draw(r)),
        ExerciseId::EulerLock => |r| boxed(euler::EulerLock::draw(r)),
        ExerciseId::AxisAngleOf => |r| boxed(rodrigues::AxisAngleOf::draw(r)),
        ExerciseId::RodriguesPoint => |r| boxed(rodrigues::RodriguesPoint::draw(r)),
        ExerciseId::RotvecOf => |r| boxed(rodrigues::RotvecOf::draw(r)),
        ExerciseId::QuatOf => |r| boxed(quat::QuatOf::draw(r)),
        ExerciseId::QuatProduct => |r| boxed(quat::QuatProduct::draw(r)),
        ExerciseId::QuatRotate => |r| boxed(quat::QuatRotate::draw(r)),
        ExerciseId::InterpSlerp => |r| boxed(interp::InterpSlerp::draw(r)),
        ExerciseId::InterpMethod => |r| boxed(interp::InterpMethod::draw(r)),
        ExerciseId::MatchGhost => |r| boxed(ghost::MatchGhost::draw(r)),
        ExerciseId::ViewMatrixOf => |r| boxed(view::ViewMatrixOf::draw(r)),
        ExerciseId::ProjectPoint => |r| boxed(view::ProjectPoint::draw(r)),
        ExerciseId::NdcDepth => |r| boxed(view::NdcDepth::draw(r)),
    }
}

/// Whether every mistake of `task` is told apart: the right answer is
/// right, and each mistake's answer gets its own diagnosis even with three
/// times the tolerance (so it is that far from the right answer and from
/// every mistake tried before it).
pub(crate) fn is_clear(task: &dyn Task) -> bool {
    let tolerance = task.tolerance();
    let wide = tolerance.widened(3.0);
    task.well_posed()
        && task.judge(&task.expected(), &tolerance).is_ok()
        && task.mistakes().iter().all(|(diagnosis, answer)| {
            matches!(task.judge(answer, &wide), Err(found) if found.code() == diagnosis.code())
        })
}

/// The first diagnosis whose case holds, else [`Diagnosis::None`].
pub(crate) fn first(cases: impl IntoIterator<Item = (bool, Diagnosis)>) -> Diagnosis {
    cases
        .into_iter()
        .find_map(|(holds, diagnosis)| holds.then_some(diagnosis))
        .unwrap_or(Diagnosis::None)
}

/// The verdict on a choice: right when it is `right`, else what `wrong`
/// says of the one chosen.
pub(crate) fn judge_choice(
    answer: &Answer,
    right: usize,
    wrong: impl Fn(usize) -> Diagnosis,
) -> Result<(), Diagnosis> {
    match answer {
        Answer::Choice(c) if *c == right => Ok(()),
        Answer::Choice(c) => Err(wrong(*c)),
        _ => Err(Diagnosis::None),
    }
}

/// Every choice but `right`, with what `wrong` says of it.
pub(crate) fn other_choices(
    count: usize,
    right: usize,
    wrong: impl Fn(usize) -> Diagnosis,
) -> Vec<(Diagnosis, Answer)> {
    (0..count)
        .filter(|c| *c != right)
        .map(|c| (wrong(c), Answer::Choice(c)))
        .collect()
}

/// Axes a student can work with: the coordinate axes and a few diagonals.
pub(crate) const AXES: [[i32; 3]; 11] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 0],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
    [1, -1, 0],
    [0, 1, -1],
    [-1, 0, 1],
    [1, 1, -1],
];

/// The coordinate axes alone.
pub(crate) const COORDINATE_AXES: [[i32; 3]; 3] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/// Angles in degrees of a turn: multiples of 15° short of a half turn, positive.
pub(crate) const TURN_ANGLES: [f64; 10] = [
    30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0, 150.0, 165.0,
];

/// A rotation by `angle_deg` about a whole-numbered axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Turn {
    /// As given, not normalised.
    pub axis: [i32; 3],
    /// Degrees.
    pub angle_deg: f64,
}

impl Turn {
    /// A turn about one of `axes` by one of `angles`, either sign.
    pub fn draw(rng: &mut SplitMix64, axes: &[[i32; 3]], angles: &[f64]) -> Self {
        let sign = if rng.coin() { 1.0 } else { -1.0 };
        Self {
            axis: rng.pick(axes),
            angle_deg: sign * rng.pick(angles),
        }
    }

    /// The axis as written.
    pub fn raw_axis(&self) -> DVec3 {
        DVec3::new(
            f64::from(self.axis[0]),
            f64::from(self.axis[1]),
            f64::from(self.axis[2]),
        )
    }

    /// The unit axis.
    pub fn unit_axis(&self) -> DVec3 {
        let raw = self.raw_axis();
        raw / raw.length()
    }

    /// Whether the axis as written has length 1.
    pub fn axis_is_unit(&self) -> bool {
        self.axis.iter().map(|c| c.abs()).sum::<i32>() == 1
    }

    /// Whether turning moves `v` visibly: a vector on the axis stays put,
    /// and leaves nothing to compute.
    pub fn moves(&self, v: DVec3) -> bool {
        self.unit_axis().cross(v).length() > 0.5
    }

    /// The same axis, another angle.
    pub fn with_angle(&self, angle_deg: f64) -> Self {
        Self {
            axis: self.axis,
            angle_deg,
        }
    }

    /// The unit quaternion, from square roots only.
    pub fn quat(&self) -> DQuat {
        let (c, s) = cos_sin_deg(self.angle_deg / 2.0);
        let n = self.unit_axis() * s;
        DQuat::from_xyzw(n.x, n.y, n.z, c)
    }

    /// The rotation.
    pub fn rotation(&self) -> Rotation {
        rotation_of(self.quat())
    }

    /// Its matrix.
    pub fn matrix(&self) -> DMat3 {
        DMat3::from_quat(self.quat())
    }

    /// As the text format writes it: `axis:1,1,0,90`.
    pub fn spec(&self) -> RotationSpec {
        RotationSpec::AxisAngle {
            axis: self.raw_axis(),
            angle_deg: self.angle_deg,
        }
    }
}

/// The rotation of a quaternion built here (finite, not zero).
pub(crate) fn rotation_of(q: DQuat) -> Rotation {
    Rotation::from_quat(q).unwrap_or(Rotation::IDENTITY)
}

/// The rows of `m`, top to bottom.
pub(crate) fn rows(m: &DMat3) -> Vec<f64> {
    crate::format::rows3(m).concat()
}

/// The matrix of 9 numbers row by row.
pub(crate) fn from_rows(values: &[f64]) -> DMat3 {
    let mut columns = [0.0; 9];
    for (i, v) in values.iter().take(9).enumerate() {
        columns[(i % 3) * 3 + i / 3] = *v;
    }
    DMat3::from_cols_array(&columns)
}

/// The given `matrix:` spec of `m`.
pub(crate) fn matrix_spec(m: &DMat3) -> RotationSpec {
    let mut values = [0.0; 9];
    for (value, x) in values.iter_mut().zip(rows(m)) {
        *value = super::tidy(x);
    }
    RotationSpec::Matrix(values)
}

/// `w, x, y, z`.
pub(crate) fn quat_numbers(q: DQuat) -> Vec<f64> {
    vec![q.w, q.x, q.y, q.z]
}

/// The quaternion of `w, x, y, z`.
pub(crate) fn quat_from(values: &[f64]) -> Option<DQuat> {
    (values.len() == 4).then(|| DQuat::from_xyzw(values[1], values[2], values[3], values[0]))
}

/// The rotation of `w, x, y, z`, normalised; none for a zero quaternion.
pub(crate) fn quat_rotation(values: &[f64]) -> Option<Rotation> {
    Rotation::from_quat(quat_from(values)?).ok()
}

/// Whether `w, x, y, z` has length 1 within the tolerance.
pub(crate) fn is_unit(values: &[f64], tolerance: &Tolerance) -> bool {
    quat_from(values).is_some_and(|q| (q.length() - 1.0).abs() <= tolerance.number)
}

/// `w, x, y, z` read as `x, y, z, w`'s rotation (the scalar typed last).
pub(crate) fn scalar_last_rotation(values: &[f64]) -> Option<Rotation> {
    (values.len() == 4)
        .then(|| {
            Rotation::from_quat(DQuat::from_xyzw(values[0], values[1], values[2], values[3])).ok()
        })
        .flatten()
}

/// A quaternion's numbers written scalar last.
pub(crate) fn scalar_last_numbers(q: DQuat) -> Vec<f64> {
    vec![q.x, q.y, q.z, q.w]
}

/// The angle between two rotations, as an [`Off`].
pub(crate) fn off_degrees(answer: Option<Rotation>, right: Rotation) -> Option<Off> {
    answer.map(|a| Off::Degrees(a.angle_to(&right).to_degrees()))
}

/// Whether two answers of numbers match, either sign (quaternions).
pub(crate) fn either_sign(tolerance: &Tolerance, a: &[f64], b: &[f64]) -> bool {
    let negated: Vec<f64> = b.iter().map(|x| -x).collect();
    tolerance.numbers(a, b) || tolerance.numbers(a, &negated)
}

/// A whole-numbered vector, each part in `low..=high`, not zero.
pub(crate) fn small_vector(rng: &mut SplitMix64, low: i32, high: i32) -> DVec3 {
    loop {
        let v = DVec3::new(
            f64::from(rng.int(low, high)),
            f64::from(rng.int(low, high)),
            f64::from(rng.int(low, high)),
        );
        if v != DVec3::ZERO {
            return v;
        }
    }
}
