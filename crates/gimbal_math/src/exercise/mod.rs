//! Exercises: each an id, parameters drawn from a seed, the given data, the
//! asked form, the expected answer and a checker that compares answers as
//! what they mean and names the mistake behind a wrong one.
//!
//! Generation is deterministic: [`SplitMix64`] seeded from the id and the
//! seed, and given data computed with the square-root trigonometry of
//! [`cos_sin_deg`], so a seed draws the same numbers natively and in wasm.
//! Given data are numbers a student can work by hand: angles in multiples
//! of 15°, small whole translations, axes from a short list.
//!
//! A wrong answer is diagnosed by applying each known mistake to the
//! expected answer and comparing, in [`Diagnosis`]'s order; the generator
//! draws again while a mistake would give the right answer or another
//! mistake's (each kept three tolerances apart), so every mistake that
//! applies is told apart.
//!
//! ```
//! use gimbal_math::exercise::{Exercise, ExerciseId};
//! let exercise = Exercise::new(ExerciseId::QuatOf, 7);
//! let right = exercise.expected().to_string();
//! assert!(exercise.check_text(&right).unwrap().correct);
//! ```

mod answer;
mod check;
mod diagnosis;
mod given;
mod rng;
mod tasks;
mod trig;

pub use answer::{Answer, AnswerError, AnswerForm, Choice, NumbersForm, form_words, parse_answer};
pub use check::{Detail, Off, Tolerance, Verdict};
pub use diagnosis::{Diagnosis, method_trait};
pub use given::{Given, GivenValue, tidy};
pub use rng::SplitMix64;
pub use trig::cos_sin_deg;

use crate::rotation::Rotation;
use std::fmt;
use tasks::Task;

/// Every exercise, by its stable id; ordered as [`ExerciseId::ALL`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ExerciseId {
    /// `affine-matrix`: the 4 × 4 matrix of a stack.
    AffineMatrix,
    /// `affine-point`: the image of a point or direction under a stack.
    AffinePoint,
    /// `affine-order`: which product, T·R or R·T, a picture shows.
    AffineOrder,
    /// `matrix-of`: the matrix of an axis–angle rotation.
    MatrixOf,
    /// `matrix-inverse`: the inverse of a rotation matrix.
    MatrixInverse,
    /// `matrix-is-rotation`: is it a rotation, and if not which test fails.
    MatrixIsRotation,
    /// `euler-angles`: the Euler angles of a matrix in a convention.
    EulerAngles,
    /// `euler-lock`: two triples of a locked orientation.
    EulerLock,
    /// `axis-angle-of`: the axis and angle of a matrix.
    AxisAngleOf,
    /// `rodrigues-point`: a point turned by the Rodrigues formula.
    RodriguesPoint,
    /// `rotvec-of`: the rotation vector (radians) of a rotation.
    RotvecOf,
    /// `quat-of`: the quaternion of a rotation.
    QuatOf,
    /// `quat-product`: the product of two quaternions.
    QuatProduct,
    /// `quat-rotate`: a vector turned by the sandwich product.
    QuatRotate,
    /// `interp-slerp`: slerp at t.
    InterpSlerp,
    /// `interp-method`: which method drew a path.
    InterpMethod,
    /// `match-ghost`: turn the object onto a ghost.
    MatchGhost,
    /// `view-matrix-of`: the view matrix of a camera.
    ViewMatrixOf,
    /// `project-point`: a point's clip and NDC coordinates.
    ProjectPoint,
    /// `ndc-depth`: a point's depth in NDC, in one depth range.
    NdcDepth,
}

impl ExerciseId {
    /// All of them, lesson by lesson in the lecture's order.
    pub const ALL: [Self; 20] = [
        Self::AffineMatrix,
        Self::AffinePoint,
        Self::AffineOrder,
        Self::MatrixOf,
        Self::MatrixInverse,
        Self::MatrixIsRotation,
        Self::EulerAngles,
        Self::EulerLock,
        Self::AxisAngleOf,
        Self::RodriguesPoint,
        Self::RotvecOf,
        Self::QuatOf,
        Self::QuatProduct,
        Self::QuatRotate,
        Self::InterpSlerp,
        Self::InterpMethod,
        Self::MatchGhost,
        Self::ViewMatrixOf,
        Self::ProjectPoint,
        Self::NdcDepth,
    ];

    /// The id as links, the CLI and the JSON write it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::AffineMatrix => "affine-matrix",
            Self::AffinePoint => "affine-point",
            Self::AffineOrder => "affine-order",
            Self::MatrixOf => "matrix-of",
            Self::MatrixInverse => "matrix-inverse",
            Self::MatrixIsRotation => "matrix-is-rotation",
            Self::EulerAngles => "euler-angles",
            Self::EulerLock => "euler-lock",
            Self::AxisAngleOf => "axis-angle-of",
            Self::RodriguesPoint => "rodrigues-point",
            Self::RotvecOf => "rotvec-of",
            Self::QuatOf => "quat-of",
            Self::QuatProduct => "quat-product",
            Self::QuatRotate => "quat-rotate",
            Self::InterpSlerp => "interp-slerp",
            Self::InterpMethod => "interp-method",
            Self::MatchGhost => "match-ghost",
            Self::ViewMatrixOf => "view-matrix-of",
            Self::ProjectPoint => "project-point",
            Self::NdcDepth => "ndc-depth",
        }
    }

    /// The id named `name`.
    ///
    /// # Errors
    /// An unknown name.
    pub fn parse(name: &str) -> Result<Self, ExerciseError> {
        Self::ALL
            .into_iter()
            .find(|id| id.name() == name.trim())
            .ok_or_else(|| ExerciseError::UnknownId(name.to_owned()))
    }

    /// The lessons that offer it (their link ids), the first its home.
    #[must_use]
    pub fn lessons(self) -> &'static [&'static str] {
        match self {
            Self::AffineMatrix | Self::AffinePoint | Self::AffineOrder => &["affine"],
            Self::MatrixOf | Self::MatrixInverse | Self::MatrixIsRotation => &["matrix"],
            Self::EulerAngles | Self::EulerLock => &["euler"],
            Self::AxisAngleOf | Self::RodriguesPoint | Self::RotvecOf => &["rodrigues"],
            Self::QuatOf | Self::QuatProduct | Self::QuatRotate => &["quat"],
            Self::InterpSlerp | Self::InterpMethod => &["interp"],
            Self::MatchGhost => &["matrix", "euler", "rodrigues", "quat"],
            Self::ViewMatrixOf | Self::ProjectPoint | Self::NdcDepth => &["view"],
        }
    }

    /// The codes of the mistakes it tells apart (besides `none`, which
    /// every exercise gives for a wrong answer of no known cause).
    #[must_use]
    pub fn diagnoses(self) -> &'static [&'static str] {
        match self {
            Self::AffineMatrix | Self::AffineOrder => &["order"],
            Self::AffinePoint => &["order", "w"],
            Self::MatrixOf => &["inverse", "half_angle", "not_unit"],
            Self::MatrixInverse | Self::MatchGhost => &["inverse"],
            Self::MatrixIsRotation => &[],
            Self::EulerAngles => &[
                "inverse",
                "extrinsic",
                "angle_order",
                "convention",
                "radians",
            ],
            Self::EulerLock => &["inverse", "extrinsic", "radians"],
            Self::AxisAngleOf => &["inverse", "radians", "half_angle"],
            Self::RodriguesPoint => &["inverse", "half_angle", "not_unit"],
            Self::RotvecOf => &["inverse", "degrees", "half_angle", "not_unit"],
            Self::QuatOf => &["inverse", "scalar_last", "half_angle", "not_unit"],
            Self::QuatProduct => &["inverse", "scalar_last", "not_unit", "order"],
            Self::QuatRotate => &["inverse", "scalar_last", "half_angle"],
            Self::InterpSlerp => &["scalar_last", "not_unit", "long_way", "method"],
            Self::InterpMethod => &["method"],
            Self::ViewMatrixOf => &["camera_matrix", "forward"],
            Self::ProjectPoint | Self::NdcDepth => &["no_divide", "depth_range", "forward"],
        }
    }

    /// Its home lesson.
    #[must_use]
    pub fn lesson(self) -> &'static str {
        self.lessons()[0]
    }

    /// The ids a lesson offers, in order.
    pub fn of_lesson(lesson: &str) -> impl Iterator<Item = Self> + '_ {
        Self::ALL
            .into_iter()
            .filter(move |id| id.lessons().contains(&lesson))
    }
}

impl fmt::Display for ExerciseId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A bad exercise id or seed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExerciseError {
    /// No exercise has this id.
    UnknownId(String),
    /// Not a whole number from 0 to 4294967295.
    BadSeed(String),
}

impl fmt::Display for ExerciseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownId(id) => write!(
                f,
                "there is no exercise `{id}`: use one of {}",
                ExerciseId::ALL.map(ExerciseId::name).join(", ")
            ),
            Self::BadSeed(seed) => write!(
                f,
                "the seed `{seed}` is not a whole number from 0 to 4294967295"
            ),
        }
    }
}

impl std::error::Error for ExerciseError {}

/// Reads a seed: a whole number from 0 to `u32::MAX`.
///
/// # Errors
/// Anything else.
pub fn parse_seed(text: &str) -> Result<u32, ExerciseError> {
    text.trim()
        .parse()
        .map_err(|_| ExerciseError::BadSeed(text.to_owned()))
}

/// What an exercise draws in the view as part of its given data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Picture {
    /// The object placed by this transform (`affine-order`).
    Placed(glam::DMat4),
    /// The path `method` takes from one rotation to another (`interp-method`).
    Path {
        /// The method that drew it.
        method: crate::interpolate::Method,
        /// At t = 0.
        from: Rotation,
        /// At t = 1.
        to: Rotation,
    },
    /// A ghost at this rotation, to be covered (`match-ghost`).
    Target(Rotation),
}

/// How many draws the generator tries before it keeps the last one.
const MAX_DRAWS: usize = 400;

/// One exercise, drawn from its id and seed.
pub struct Exercise {
    id: ExerciseId,
    seed: u32,
    task: Box<dyn Task>,
}

impl fmt::Debug for Exercise {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Its id and seed say which it is: the rest is drawn from them.
        f.debug_struct("Exercise")
            .field("id", &self.id)
            .field("seed", &self.seed)
            .finish_non_exhaustive()
    }
}

impl Clone for Exercise {
    fn clone(&self) -> Self {
        Self::new(self.id, self.seed)
    }
}

impl PartialEq for Exercise {
    fn eq(&self, other: &Self) -> bool {
        (self.id, self.seed) == (other.id, other.seed)
    }
}

/// FNV-1a of the id, so that each exercise draws its own numbers from a seed.
fn id_hash(id: ExerciseId) -> u64 {
    id.name().bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01B3)
    })
}

impl Exercise {
    /// The exercise `id` with the parameters `seed` draws.
    #[must_use]
    pub fn new(id: ExerciseId, seed: u32) -> Self {
        let mut rng = SplitMix64::new(id_hash(id) ^ u64::from(seed));
        let draw = tasks::drawer(id);
        let mut task = draw(&mut rng);
        for _ in 1..MAX_DRAWS {
            if tasks::is_clear(task.as_ref()) {
                break;
            }
            task = draw(&mut rng);
        }
        Self { id, seed, task }
    }

    /// Its id.
    #[must_use]
    pub fn id(&self) -> ExerciseId {
        self.id
    }

    /// Its seed.
    #[must_use]
    pub fn seed(&self) -> u32 {
        self.seed
    }

    /// The given data, by name.
    #[must_use]
    pub fn given(&self) -> Vec<Given> {
        self.task.given()
    }

    /// What the answer is.
    #[must_use]
    pub fn form(&self) -> AnswerForm {
        self.task.form()
    }

    /// The expected answer, in the asked form.
    #[must_use]
    pub fn expected(&self) -> Answer {
        self.task.expected()
    }

    /// How close an answer must be.
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        self.task.tolerance()
    }

    /// The rotation the exercise is about, where it has one (the target of
    /// `match-ghost`, the rotation whose angles are asked, …).
    #[must_use]
    pub fn target(&self) -> Option<Rotation> {
        self.task.target()
    }

    /// What the exercise draws as part of its given data, if anything.
    #[must_use]
    pub fn picture(&self) -> Option<Picture> {
        self.task.picture()
    }

    /// The answers a student gives who makes each known mistake that applies.
    #[must_use]
    pub fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        self.task.mistakes()
    }

    /// Reads `text` as an answer of this exercise's form.
    ///
    /// # Errors
    /// A malformed answer, or one of another form: no attempt.
    pub fn parse_answer(&self, text: &str) -> Result<Answer, AnswerError> {
        parse_answer(text, self.form())
    }

    /// The verdict on `answer`.
    #[must_use]
    pub fn check(&self, answer: &Answer) -> Verdict {
        let judged = self.task.judge(answer, &self.task.tolerance());
        Verdict {
            correct: judged.is_ok(),
            diagnosis: judged.err(),
            off: self.task.off(answer),
            detail: judged.err().and_then(|_| self.task.detail(answer)),
            answer_rotation: self.task.answer_rotation(answer),
        }
    }

    /// Reads `text` and judges it.
    ///
    /// # Errors
    /// A malformed answer, or one of another form.
    pub fn check_text(&self, text: &str) -> Result<Verdict, AnswerError> {
        Ok(self.check(&self.parse_answer(text)?))
    }

    /// The link that opens it: `exercise=ID&seed=N`.
    #[must_use]
    pub fn link(&self) -> String {
        format!("exercise={}&seed={}", self.id, self.seed)
    }
}

impl fmt::Display for Answer {
    /// Numbers joined by commas, or a spec: the text [`parse_answer`] reads
    /// back. A choice is written `#index` here, for it knows no ids; use
    /// [`answer_text`] for the choice's id.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Numbers(values) => f.write_str(&given::list(values)),
            Self::Choice(index) => write!(f, "#{index}"),
            Self::Rotation(spec) => spec.fmt(f),
        }
    }
}

impl Exercise {
    /// The expected answer as text the checker reads back (a choice by its id).
    #[must_use]
    pub fn expected_text(&self) -> String {
        answer_text(&self.expected(), self.form())
    }
}

/// `answer` as text of `form` (a choice by its id).
#[must_use]
pub fn answer_text(answer: &Answer, form: AnswerForm) -> String {
    match (answer, form) {
        (Answer::Choice(index), AnswerForm::Choice(choices)) => choices
            .get(*index)
            .map_or_else(|| answer.to_string(), |c| c.id.to_owned()),
        _ => answer.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_and_bad_ones_are_named() {
        for id in ExerciseId::ALL {
            assert_eq!(ExerciseId::parse(id.name()), Ok(id));
        }
        let e = ExerciseId::parse("euler-angle").expect_err("unknown");
        assert!(e.to_string().contains("no exercise `euler-angle`"), "{e}");
        assert_eq!(parse_seed("42"), Ok(42));
        for bad in ["-1", "4294967296", "1.5", "x", ""] {
            assert!(parse_seed(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn every_draw_kept_is_clear() {
        // The generator never falls back to an unclear last draw.
        for id in ExerciseId::ALL {
            for seed in 0..1000 {
                let exercise = Exercise::new(id, seed);
                assert!(tasks::is_clear(exercise.task.as_ref()), "{id} {seed}");
            }
        }
    }

    #[test]
    fn every_lesson_offers_exercises() {
        for lesson in [
            "affine",
            "matrix",
            "euler",
            "rodrigues",
            "quat",
            "interp",
            "view",
        ] {
            assert!(ExerciseId::of_lesson(lesson).count() >= 2, "{lesson}");
        }
    }
}
