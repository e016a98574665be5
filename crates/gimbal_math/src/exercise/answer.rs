//! What an exercise asks for, and a student's answer read from text: a
//! list of numbers (commas, semicolons or spaces between them, brackets
//! allowed, as pasted from numpy or MATLAB), the text format's spec of the
//! kind asked, or one of a few named choices.

use crate::euler::EulerSequence;
use crate::spec::{RotationProblem, RotationSpec, SpecError};
use std::fmt;

/// The form of an answer made of numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumbersForm {
    /// A 4 × 4 matrix, 16 numbers row by row.
    Matrix4,
    /// A 3 × 3 matrix, 9 numbers row by row (or a `matrix:` spec).
    Matrix3,
    /// A vector or point, 3 numbers.
    Vector,
    /// θ₁, θ₂, θ₃ in degrees in this convention (or its `euler:` spec).
    Euler(EulerSequence),
    /// Two triples of the convention, 6 numbers.
    EulerPair(EulerSequence),
    /// nx, ny, nz, ω in degrees (or an `axis:` spec).
    AxisAngle,
    /// A rotation vector in radians (or a `rotvec:` spec).
    RotVec,
    /// A quaternion w, x, y, z (or a `quat:` spec).
    Quat,
    /// A point's clip coordinates x, y, z, w and then its NDC x, y, z:
    /// 7 numbers.
    ClipNdc,
    /// One number.
    Scalar,
}

impl NumbersForm {
    /// How many numbers it takes.
    #[must_use]
    pub fn count(self) -> usize {
        match self {
            Self::Matrix4 => 16,
            Self::Matrix3 => 9,
            Self::Vector | Self::Euler(_) | Self::RotVec => 3,
            Self::EulerPair(_) => 6,
            Self::AxisAngle | Self::Quat => 4,
            Self::ClipNdc => 7,
            Self::Scalar => 1,
        }
    }

    /// The text format's kind that writes it, if one does.
    #[must_use]
    pub fn spec_kind(self) -> Option<&'static str> {
        match self {
            Self::Matrix3 => Some("matrix"),
            Self::Euler(_) => Some("euler"),
            Self::AxisAngle => Some("axis"),
            Self::RotVec => Some("rotvec"),
            Self::Quat => Some("quat"),
            Self::Matrix4 | Self::Vector | Self::EulerPair(_) | Self::ClipNdc | Self::Scalar => {
                None
            }
        }
    }
}

/// One choice of a multiple-choice exercise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    /// Its id, the text the CLI and the JSON use.
    pub id: &'static str,
    /// Other spellings accepted (compared without case, spaces, `*` or `·`).
    pub aliases: &'static [&'static str],
}

/// What an exercise asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnswerForm {
    /// Numbers.
    Numbers(NumbersForm),
    /// One of these.
    Choice(&'static [Choice]),
    /// A rotation, set with the lesson's controls or typed as any spec.
    Rotation,
}

/// A student's answer, read.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    /// The numbers, in the asked order.
    Numbers(Vec<f64>),
    /// The index of the choice.
    Choice(usize),
    /// A rotation.
    Rotation(RotationSpec),
}

impl Answer {
    /// The numbers, or none for a choice or a rotation.
    #[must_use]
    pub fn numbers(&self) -> &[f64] {
        match self {
            Self::Numbers(n) => n,
            _ => &[],
        }
    }
}

/// Why a text is no answer of the asked form: not a wrong answer, so no
/// attempt is counted.
#[derive(Clone, Debug, PartialEq)]
pub enum AnswerError {
    /// Nothing typed.
    Empty,
    /// The wrong count of numbers.
    Count {
        /// What is asked.
        form: NumbersForm,
        /// How many were given.
        got: usize,
    },
    /// A part that is no number.
    NotANumber {
        /// 1-based position.
        position: usize,
        /// The text.
        text: String,
    },
    /// NaN or an infinity.
    NotFinite {
        /// 1-based position.
        position: usize,
    },
    /// A spec that does not parse, or names no rotation.
    Spec(SpecError),
    /// A spec of another kind than the one asked: converting is the exercise.
    OtherKind {
        /// The kind given, e.g. `matrix`.
        given: String,
        /// What is asked.
        asked: AnswerForm,
    },
    /// Euler angles in another convention than the one asked.
    OtherConvention {
        /// The convention given.
        given: EulerSequence,
        /// The one asked.
        asked: EulerSequence,
    },
    /// An axis of length zero.
    ZeroAxis,
    /// A quaternion of length zero.
    ZeroQuat,
    /// Not one of the choices.
    UnknownChoice {
        /// The text.
        text: String,
        /// The choices' ids.
        choices: Vec<&'static str>,
    },
}

/// What a form is, in words, for messages.
#[must_use]
pub fn form_words(form: AnswerForm) -> String {
    match form {
        AnswerForm::Numbers(n) => match n {
            NumbersForm::Matrix4 => "a 4 × 4 matrix, 16 numbers row by row".into(),
            NumbersForm::Matrix3 => "a 3 × 3 matrix, 9 numbers row by row".into(),
            NumbersForm::Vector => "a vector, 3 numbers x, y, z".into(),
            NumbersForm::Euler(seq) => format!("three {seq} angles θ₁, θ₂, θ₃ in degrees"),
            NumbersForm::EulerPair(seq) => {
                format!("two triples of {seq} angles, 6 numbers in degrees")
            }
            NumbersForm::AxisAngle => "an axis and an angle: nx, ny, nz, ω in degrees".into(),
            NumbersForm::RotVec => "a rotation vector, 3 numbers in radians".into(),
            NumbersForm::Quat => "a quaternion, 4 numbers w, x, y, z".into(),
            NumbersForm::ClipNdc => "clip x, y, z, w and NDC x, y, z: 7 numbers".into(),
            NumbersForm::Scalar => "one number".into(),
        },
        AnswerForm::Choice(choices) => format!(
            "one of {}",
            choices.iter().map(|c| c.id).collect::<Vec<_>>().join(", ")
        ),
        AnswerForm::Rotation => "a rotation".into(),
    }
}

impl fmt::Display for AnswerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("the answer is empty"),
            Self::Count { form, got } => write!(
                f,
                "the answer is {}; {got} {} given",
                form_words(AnswerForm::Numbers(*form)),
                if *got == 1 {
                    "number is"
                } else {
                    "numbers are"
                }
            ),
            Self::NotANumber { position, text } => {
                write!(
                    f,
                    "number {position} of the answer, `{text}`, is not a number"
                )
            }
            Self::NotFinite { position } => write!(
                f,
                "number {position} of the answer is not finite: use only finite numbers"
            ),
            Self::Spec(error) => error.fmt(f),
            Self::OtherKind { given, asked } => write!(
                f,
                "this is a `{given}:` spec, and the exercise asks for {}: converting is the exercise",
                form_words(*asked)
            ),
            Self::OtherConvention { given, asked } => write!(
                f,
                "these are {given} angles, and the exercise asks for {asked}: converting is the exercise"
            ),
            Self::ZeroAxis => f.write_str("the axis (nx, ny, nz) must not be the zero vector"),
            Self::ZeroQuat => f.write_str("the zero quaternion is no rotation"),
            Self::UnknownChoice { text, choices } => write!(
                f,
                "`{text}` is not one of the choices: {}",
                choices.join(", ")
            ),
        }
    }
}

impl std::error::Error for AnswerError {}

/// The kinds a spec may start with, rotation or transform.
const SPEC_KINDS: [&str; 13] = [
    "quat",
    "matrix",
    "axis",
    "rotvec",
    "euler",
    "translate",
    "scale",
    "shearx",
    "sheary",
    "shearz",
    "rotx",
    "roty",
    "rotz",
];

/// Reads `text` as an answer of `form`.
///
/// ```
/// # use gimbal_math::exercise::{parse_answer, Answer, AnswerForm, NumbersForm};
/// let quat = AnswerForm::Numbers(NumbersForm::Quat);
/// assert_eq!(parse_answer("[0.5, 0.5; 0.5 0.5]", quat), Ok(Answer::Numbers(vec![0.5; 4])));
/// assert_eq!(parse_answer("quat:1,0,0,0", quat), Ok(Answer::Numbers(vec![1.0, 0.0, 0.0, 0.0])));
/// assert!(parse_answer("matrix:1,0,0,0,1,0,0,0,1", quat).is_err());
/// ```
///
/// # Errors
/// Text that is no answer of the form: [`AnswerError`] says why.
pub fn parse_answer(text: &str, form: AnswerForm) -> Result<Answer, AnswerError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(AnswerError::Empty);
    }
    match form {
        AnswerForm::Choice(choices) => choice(text, choices),
        AnswerForm::Rotation => {
            let spec = RotationSpec::parse_rotation(text).map_err(AnswerError::from)?;
            Ok(Answer::Rotation(spec))
        }
        AnswerForm::Numbers(numbers_form) => {
            let values = match spec_kind_of(text) {
                Some(kind) => spec_numbers(text, &kind, numbers_form)?,
                None => numbers(text, numbers_form)?,
            };
            refuse_non_rotations(&values, numbers_form)?;
            Ok(Answer::Numbers(values))
        }
    }
}

/// The kind before the colon, when the text starts like a spec.
fn spec_kind_of(text: &str) -> Option<String> {
    let (kind, _) = text.split_once(':')?;
    let kind = kind.trim().to_ascii_lowercase();
    (!kind.is_empty() && kind.chars().all(|c| c.is_ascii_alphabetic())).then_some(kind)
}

/// The numbers of a spec of the asked kind.
fn spec_numbers(text: &str, kind: &str, form: NumbersForm) -> Result<Vec<f64>, AnswerError> {
    if form.spec_kind() != Some(kind) {
        if SPEC_KINDS.contains(&kind) {
            return Err(AnswerError::OtherKind {
                given: kind.to_owned(),
                asked: AnswerForm::Numbers(form),
            });
        }
        return Err(AnswerError::Spec(SpecError::UnknownKind {
            kind: kind.to_owned(),
            transform: false,
        }));
    }
    let spec: RotationSpec = text.parse().map_err(AnswerError::Spec)?;
    Ok(match spec {
        RotationSpec::Quat(q) => q.to_vec(),
        RotationSpec::Matrix(m) => m.to_vec(),
        RotationSpec::AxisAngle { axis, angle_deg } => vec![axis.x, axis.y, axis.z, angle_deg],
        RotationSpec::RotVec(v) => v.to_array().to_vec(),
        RotationSpec::Euler {
            sequence,
            angles_deg,
        } => {
            if let NumbersForm::Euler(asked) = form
                && asked != sequence
            {
                return Err(AnswerError::OtherConvention {
                    given: sequence,
                    asked,
                });
            }
            angles_deg.to_vec()
        }
    })
}

/// Plain numbers between commas, semicolons or white space.
fn numbers(text: &str, form: NumbersForm) -> Result<Vec<f64>, AnswerError> {
    let stripped: String = text
        .chars()
        .map(|c| if "[](){}".contains(c) { ' ' } else { c })
        .collect();
    let parts: Vec<&str> = stripped
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|p| !p.is_empty())
        .collect();
    let mut values = Vec::with_capacity(parts.len());
    for (i, part) in parts.iter().enumerate() {
        let value: f64 = part
            .replace('−', "-")
            .parse()
            .map_err(|_| AnswerError::NotANumber {
                position: i + 1,
                text: (*part).to_owned(),
            })?;
        if !value.is_finite() {
            return Err(AnswerError::NotFinite { position: i + 1 });
        }
        values.push(value);
    }
    if values.len() != form.count() {
        return Err(AnswerError::Count {
            form,
            got: values.len(),
        });
    }
    Ok(values)
}

/// An axis or quaternion of length zero names no rotation.
fn refuse_non_rotations(values: &[f64], form: NumbersForm) -> Result<(), AnswerError> {
    let zero = |v: &[f64]| v.iter().all(|x| *x == 0.0);
    match form {
        NumbersForm::AxisAngle if zero(&values[..3]) => Err(AnswerError::ZeroAxis),
        NumbersForm::Quat if zero(values) => Err(AnswerError::ZeroQuat),
        _ => Ok(()),
    }
}

/// The choice whose id or alias `text` spells.
fn choice(text: &str, choices: &[Choice]) -> Result<Answer, AnswerError> {
    let squeeze = |s: &str| -> String {
        s.chars()
            .filter(|c| !c.is_whitespace() && !"*·⋅×".contains(*c))
            .map(|c| c.to_ascii_lowercase())
            .collect()
    };
    let typed = squeeze(text);
    choices
        .iter()
        .position(|c| squeeze(c.id) == typed || c.aliases.iter().any(|a| squeeze(a) == typed))
        .map(Answer::Choice)
        .ok_or_else(|| AnswerError::UnknownChoice {
            text: text.to_owned(),
            choices: choices.iter().map(|c| c.id).collect(),
        })
}

/// A spec error that names no rotation: a zero axis, as the answer's own.
impl From<SpecError> for AnswerError {
    fn from(error: SpecError) -> Self {
        match error {
            SpecError::NoRotation {
                problem: RotationProblem::ZeroAxis,
                ..
            } => Self::ZeroAxis,
            other => Self::Spec(other),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EULER: AnswerForm = AnswerForm::Numbers(NumbersForm::Euler(EulerSequence::ALL[5]));

    #[test]
    fn numbers_come_in_any_usual_punctuation() {
        for text in [
            "30, -45, 60",
            "[30 -45 60]",
            "(30; −45; 60)",
            "euler:ZYX:30,-45,60",
        ] {
            assert_eq!(
                parse_answer(text, EULER),
                Ok(Answer::Numbers(vec![30.0, -45.0, 60.0])),
                "{text}"
            );
        }
    }

    #[test]
    fn malformed_answers_say_why() {
        let err = |text: &str, form| parse_answer(text, form).expect_err(text).to_string();
        assert!(err("", EULER).contains("empty"));
        assert!(
            err("1,2", EULER).contains("three ZYX angles")
                && err("1,2", EULER).contains("2 numbers are given")
        );
        assert!(err("1,x,3", EULER).contains("number 2 of the answer, `x`"));
        assert!(err("1,inf,3", EULER).contains("not finite"));
        assert!(err("matrix:1,0,0,0,1,0,0,0,1", EULER).contains("converting is the exercise"));
        assert!(err("euler:XYZ:1,2,3", EULER).contains("these are XYZ angles"));
        assert!(err("spin:1,2,3", EULER).contains("unknown rotation kind"));
        let axis = AnswerForm::Numbers(NumbersForm::AxisAngle);
        assert_eq!(parse_answer("0,0,0,90", axis), Err(AnswerError::ZeroAxis));
        assert_eq!(
            parse_answer("axis:0,0,0,90", axis),
            Err(AnswerError::ZeroAxis)
        );
    }

    #[test]
    fn choices_match_without_case_or_spaces() {
        const ORDER: &[Choice] = &[
            Choice {
                id: "TR",
                aliases: &["T R"],
            },
            Choice {
                id: "RT",
                aliases: &[],
            },
        ];
        let form = AnswerForm::Choice(ORDER);
        assert_eq!(parse_answer("t · r", form), Ok(Answer::Choice(0)));
        assert_eq!(parse_answer("R*T", form), Ok(Answer::Choice(1)));
        assert!(
            parse_answer("TT", form)
                .expect_err("no")
                .to_string()
                .contains("TR, RT")
        );
    }
}
