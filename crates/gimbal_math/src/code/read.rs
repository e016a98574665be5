//! Reading what the libraries print: glm's `to_string`, Eigen's `<<`,
//! numpy's `repr`, three.js's `elements` and `toArray()`, gl-matrix's
//! arrays and `str`, mathutils' `repr`, scipy's `as_quat()`, Unity's
//! `ToString()`. Each library's printing is read in its own order (rows or
//! columns, the scalar first or last, Euler orders intrinsic or
//! extrinsic) into Gimbal's text format, with a [`ReadNote`] that says how
//! it was read. [`From::Automatic`] recognises a printing by its shape.

use super::Library;
use super::frame::{CodeFrame, Target};
use super::tokens::{Token, tokens};
use crate::euler::{Axis, EulerSequence, Frame};
use crate::rotation::Rotation;
use crate::spec::RotationSpec;
use glam::{DMat3, DQuat};

/// Whose printing a text is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum From {
    /// Recognised by its shape (`mat3x3(`, `Quaternion(`, `array(`, …).
    Automatic,
    /// This library's.
    Library(Library),
}

/// How the numbers of a printing were taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reading {
    /// An n × n matrix, row by row.
    Rows(usize),
    /// An n × n matrix, column by column.
    Columns(usize),
    /// A quaternion `w, x, y, z`.
    ScalarFirst,
    /// A quaternion `x, y, z, w`.
    ScalarLast,
    /// Eigen's `xi + yj + zk + w`.
    ImaginaryUnits,
    /// Radians about x, y and z, with an intrinsic order (three.js's `Euler`).
    EulerIntrinsic(EulerSequence),
    /// Radians about x, y and z, with an extrinsic order (mathutils' `Euler`).
    EulerExtrinsic(EulerSequence),
}

/// How a printing was read, for the reader to check.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadNote {
    /// Whose printing (none: a bare list of numbers).
    pub library: Option<Library>,
    /// The printing's name: `"mat3x3"`, `"Matrix4.elements"`.
    pub printing: &'static str,
    /// How its numbers were taken.
    pub reading: Reading,
    /// The other reading the text allows, where it cannot tell: choose
    /// `other.0`'s From to read it as `other.1`.
    pub other: Option<(Library, Reading)>,
    /// The frame the numbers were in, converted to Gimbal's.
    pub converted_from: Option<Converted>,
    /// A 4 × 4's translation, left out.
    pub translation: Option<[f64; 3]>,
}

/// A frame a printing's numbers were converted from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Converted {
    /// Right-handed, y up (three.js, glTF).
    YUp,
    /// Unity's: left-handed, y up.
    Unity,
}

impl Converted {
    /// The frame's name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::YUp => "a y-up frame",
            Self::Unity => "Unity's left-handed y-up frame",
        }
    }
}

/// Why a printing could not be read.
#[derive(Clone, Debug, PartialEq)]
pub enum ReadError {
    /// No numbers at all.
    NoNumbers,
    /// `nan` or `inf` among them.
    NotFinite,
    /// A count no rotation printing has.
    Count {
        /// How many numbers were found.
        found: usize,
        /// Whose printing was asked for.
        library: Option<Library>,
    },
    /// An Euler order the library does not have.
    Order(String),
    /// A 4 × 4 whose last row (in the reading asked for, or in either
    /// reading, automatically) is not `0 0 0 1`.
    NotAffine,
    /// A y-up frame asked of Unity or Blender, whose frames are their own.
    FixedFrame(Library),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoNumbers => write!(
                f,
                "no numbers: paste what the library printed (a matrix, a quaternion or Euler angles)"
            ),
            Self::NotFinite => write!(
                f,
                "the printing holds nan or inf: the library's rotation was not finite"
            ),
            Self::Count { found, library } => {
                let whose = library.map_or("a library".to_owned(), |l| l.title().to_owned());
                write!(
                    f,
                    "{found} numbers: {whose} prints a rotation as 4 (a quaternion), 9 (3 × 3), 16 (4 × 4), or 3 with an order (Euler angles)"
                )
            }
            Self::Order(order) => write!(
                f,
                "'{order}' is not an Euler order: write one of XYZ, XZY, YXZ, YZX, ZXY, ZYX"
            ),
            Self::NotAffine => write!(
                f,
                "16 numbers, but no reading of them ends in the row 0 0 0 1 of an affine 4 × 4"
            ),
            Self::FixedFrame(library) => write!(
                f,
                "{}'s frame is its own: --frame does not apply",
                library.title()
            ),
        }
    }
}

impl std::error::Error for ReadError {}

impl Reading {
    /// The words for how the numbers were taken.
    #[must_use]
    pub fn words(self) -> String {
        match self {
            Self::Rows(n) => format!("{n} × {n}, row by row"),
            Self::Columns(n) => format!("{n} × {n}, column by column"),
            Self::ScalarFirst => "a quaternion w, x, y, z (scalar first)".into(),
            Self::ScalarLast => "a quaternion x, y, z, w (scalar last)".into(),
            Self::ImaginaryUnits => "a quaternion xi + yj + zk + w".into(),
            Self::EulerIntrinsic(s) => format!("radians about x, y and z, intrinsic {s}"),
            Self::EulerExtrinsic(s) => format!("radians about x, y and z, extrinsic {s}"),
        }
    }
}

impl std::fmt::Display for ReadNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.library {
            Some(library) => write!(
                f,
                "read as {}'s {}: {}",
                library.title(),
                self.printing,
                self.reading.words()
            )?,
            None => write!(f, "read as {}", self.reading.words())?,
        }
        if let Some((library, reading)) = self.other {
            write!(
                f,
                "; to read it as {}, choose From: {}",
                reading.words(),
                library.title()
            )?;
        }
        if let Some(frame) = self.converted_from {
            write!(
                f,
                "; converted from {} to Gimbal's z-up frame",
                frame.name()
            )?;
        }
        if let Some([x, y, z]) = self.translation {
            write!(f, "; its translation ({x}, {y}, {z}) is left out")?;
        }
        Ok(())
    }
}

/// The printing's parts: its first word, its numbers, its quoted order,
/// and whether it has braces or Eigen's `i`, `j`, `k`.
struct Parts {
    head: Option<String>,
    numbers: Vec<f64>,
    order: Option<String>,
    braces: bool,
    units: bool,
    /// The text is laid out as a square matrix's rows: n lines of n numbers.
    row_lines: Option<usize>,
}

fn parts(text: &str) -> Result<Parts, ReadError> {
    let tokens = tokens(text);
    let counts: Vec<usize> = text
        .lines()
        .map(|line| {
            super::tokens::tokens(line)
                .iter()
                .filter(|t| matches!(t, Token::Number(_)))
                .count()
        })
        .filter(|n| *n > 0)
        .collect();
    let row_lines = (counts.iter().all(|n| *n == counts.len())
        && (counts.len() == 3 || counts.len() == 4))
        .then_some(counts.len());
    let mut parts = Parts {
        head: None,
        numbers: Vec::new(),
        order: None,
        braces: false,
        units: false,
        row_lines,
    };
    for (i, token) in tokens.iter().enumerate() {
        match token {
            Token::Number(v) => parts.numbers.push(*v),
            Token::Word(word) => {
                let lower = word.to_ascii_lowercase();
                if ["nan", "inf", "infinity"].contains(&lower.as_str()) {
                    return Err(ReadError::NotFinite);
                }
                if matches!(word.as_str(), "i" | "j" | "k")
                    && i > 0
                    && matches!(tokens[i - 1], Token::Number(_))
                {
                    parts.units = true;
                } else if parts.head.is_none() && parts.numbers.is_empty() {
                    parts.head = Some(word.clone());
                } else if parts.order.is_none() && is_order(word) {
                    parts.order = Some(word.clone());
                }
            }
            Token::Quoted(text) => parts.order = Some(text.clone()),
            Token::Mark('{') => parts.braces = true,
            Token::Mark(_) => {}
        }
    }
    if parts.numbers.is_empty() {
        return Err(ReadError::NoNumbers);
    }
    if parts.numbers.iter().any(|v| !v.is_finite()) {
        return Err(ReadError::NotFinite);
    }
    Ok(parts)
}

fn is_order(word: &str) -> bool {
    word.len() == 3 && word.chars().all(|c| "XYZ".contains(c.to_ascii_uppercase()))
}

/// The Euler sequence of `order` (`'ZYX'`) in `frame`: Tait–Bryan only, as
/// three.js and Blender have.
fn sequence(order: &str, frame: Frame) -> Result<EulerSequence, ReadError> {
    let axis = |c: char| match c.to_ascii_uppercase() {
        'X' => Some(Axis::X),
        'Y' => Some(Axis::Y),
        'Z' => Some(Axis::Z),
        _ => None,
    };
    let axes: Vec<Axis> = order.chars().filter_map(axis).collect();
    match axes[..] {
        [a, b, c] if a != b && b != c && a != c => {
            EulerSequence::new([a, b, c], frame).ok_or_else(|| ReadError::Order(order.to_owned()))
        }
        _ => Err(ReadError::Order(order.to_owned())),
    }
}

/// The reading `from` takes for `parts`: the library (if known), the
/// printing's name, the reading, and the other reading a bare list allows.
type Choice = (
    Option<Library>,
    &'static str,
    Reading,
    Option<(Library, Reading)>,
);

fn automatic(parts: &Parts) -> Result<Choice, ReadError> {
    let n = parts.numbers.len();
    let size = |n: usize| if n == 16 { 4 } else { 3 };
    let head = parts.head.as_deref().unwrap_or("");
    Ok(match head {
        "mat3x3" | "dmat3x3" | "mat4x4" | "dmat4x4" => (
            Some(Library::Glm),
            "to_string",
            Reading::Columns(size(n)),
            None,
        ),
        "quat" | "dquat" if parts.braces => {
            (Some(Library::Glm), "to_string", Reading::ScalarFirst, None)
        }
        "quat" => (
            Some(Library::GlMatrix),
            "quat.str",
            Reading::ScalarLast,
            None,
        ),
        "mat3" | "mat4" => (
            Some(Library::GlMatrix),
            "str",
            Reading::Columns(size(n)),
            None,
        ),
        "Matrix" => (
            Some(Library::Blender),
            "Matrix",
            Reading::Rows(size(n)),
            None,
        ),
        "Quaternion" => (
            Some(Library::Blender),
            "Quaternion",
            Reading::ScalarFirst,
            None,
        ),
        "Euler" => {
            let order = sequence(parts.order.as_deref().unwrap_or("XYZ"), Frame::Extrinsic)?;
            (
                Some(Library::Blender),
                "Euler",
                Reading::EulerExtrinsic(order),
                None,
            )
        }
        "array" if n == 4 => (Some(Library::Scipy), "as_quat()", Reading::ScalarLast, None),
        "array" => (Some(Library::Numpy), "array", Reading::Rows(size(n)), None),
        "Float32Array" | "Float64Array" if n == 4 => {
            (Some(Library::GlMatrix), "quat", Reading::ScalarLast, None)
        }
        "Float32Array" | "Float64Array" => (
            Some(Library::GlMatrix),
            "array",
            Reading::Columns(size(n)),
            None,
        ),
        _ if parts.units => (
            Some(Library::Eigen),
            "Quaterniond",
            Reading::ImaginaryUnits,
            None,
        ),
        _ if n == 3 && parts.order.is_some() => {
            let order = sequence(parts.order.as_deref().unwrap_or("XYZ"), Frame::Intrinsic)?;
            (
                Some(Library::Three),
                "Euler.toArray()",
                Reading::EulerIntrinsic(order),
                None,
            )
        }
        // n lines of n numbers (Eigen's <<, Unity's ToString): the rows.
        _ if parts.row_lines.is_some_and(|rows| rows * rows == n) => {
            (None, "", Reading::Rows(size(n)), None)
        }
        _ if n == 16 => {
            // The reading that ends in 0 0 0 1; column by column (three.js's
            // and gl-matrix's elements) where both do.
            let v = &parts.numbers;
            let last_row =
                |a: f64, b: f64, c: f64, d: f64| a == 0.0 && b == 0.0 && c == 0.0 && d == 1.0;
            match (
                last_row(v[3], v[7], v[11], v[15]),
                last_row(v[12], v[13], v[14], v[15]),
            ) {
                (true, true) => (
                    None,
                    "",
                    Reading::Columns(4),
                    Some((Library::Numpy, Reading::Rows(4))),
                ),
                (true, false) => (None, "", Reading::Columns(4), None),
                (false, true) => (None, "", Reading::Rows(4), None),
                (false, false) => return Err(ReadError::NotAffine),
            }
        }
        _ if n == 9 => (
            None,
            "",
            Reading::Rows(3),
            Some((Library::Three, Reading::Columns(3))),
        ),
        _ if n == 4 => (
            None,
            "",
            Reading::ScalarFirst,
            Some((Library::Scipy, Reading::ScalarLast)),
        ),
        // Any other count: no printing has it.
        _ => {
            return Err(ReadError::Count {
                found: n,
                library: None,
            });
        }
    })
}

/// How `library` prints a rotation of `parts`' count.
fn of_library(library: Library, parts: &Parts) -> Result<Choice, ReadError> {
    let n = parts.numbers.len();
    let count = || ReadError::Count {
        found: n,
        library: Some(library),
    };
    let size = match n {
        9 => 3,
        16 => 4,
        _ => 0,
    };
    let matrix =
        |reading: fn(usize) -> Reading, printing: &'static str| -> Result<Choice, ReadError> {
            if size == 0 {
                Err(count())
            } else {
                Ok((Some(library), printing, reading(size), None))
            }
        };
    match (library, n) {
        (Library::Glm, 4) => Ok((Some(library), "to_string", Reading::ScalarFirst, None)),
        (Library::Glm, _) => matrix(Reading::Columns, "to_string"),
        (Library::Eigen, 4) if parts.units => {
            Ok((Some(library), "Quaterniond", Reading::ImaginaryUnits, None))
        }
        (Library::Eigen, 4) => Ok((Some(library), "coeffs()", Reading::ScalarLast, None)),
        (Library::Eigen, _) => matrix(Reading::Rows, "Matrix"),
        (Library::Three, 4) => Ok((
            Some(library),
            "Quaternion.toArray()",
            Reading::ScalarLast,
            None,
        )),
        (Library::Three, 3) => {
            let order = sequence(parts.order.as_deref().unwrap_or("XYZ"), Frame::Intrinsic)?;
            Ok((
                Some(library),
                "Euler.toArray()",
                Reading::EulerIntrinsic(order),
                None,
            ))
        }
        (Library::Three, _) => matrix(Reading::Columns, "elements"),
        (Library::GlMatrix | Library::Glam, 4) => {
            Ok((Some(library), "quat", Reading::ScalarLast, None))
        }
        (Library::GlMatrix | Library::Glam | Library::Glsl | Library::Wgsl, _) => {
            matrix(Reading::Columns, "matrix")
        }
        (Library::Unity, 4) => Ok((
            Some(library),
            "Quaternion.ToString()",
            Reading::ScalarLast,
            None,
        )),
        (Library::Unity, _) => matrix(Reading::Rows, "Matrix4x4.ToString()"),
        (Library::Blender, 4) => Ok((Some(library), "Quaternion", Reading::ScalarFirst, None)),
        (Library::Blender, 3) => {
            let order = sequence(parts.order.as_deref().unwrap_or("XYZ"), Frame::Extrinsic)?;
            Ok((Some(library), "Euler", Reading::EulerExtrinsic(order), None))
        }
        (Library::Blender, _) => matrix(Reading::Rows, "Matrix"),
        (Library::Scipy, 4) => Ok((Some(library), "as_quat()", Reading::ScalarLast, None)),
        (Library::Nalgebra, 4) => Ok((Some(library), "Quaternion", Reading::ScalarFirst, None)),
        (Library::Numpy | Library::Scipy | Library::Nalgebra, _) => matrix(Reading::Rows, "matrix"),
    }
}

/// The spec of `numbers` read as `reading`, and a 4 × 4's translation.
fn spec_of(
    numbers: &[f64],
    reading: Reading,
) -> Result<(RotationSpec, Option<[f64; 3]>), ReadError> {
    let v = numbers;
    Ok(match reading {
        Reading::Rows(3) => (
            RotationSpec::Matrix(v.try_into().map_err(|_| ReadError::NoNumbers)?),
            None,
        ),
        Reading::Columns(3) => {
            let columns: [f64; 9] = v.try_into().map_err(|_| ReadError::NoNumbers)?;
            (
                RotationSpec::Matrix(DMat3::from_cols_array(&columns).transpose().to_cols_array()),
                None,
            )
        }
        Reading::Rows(_) | Reading::Columns(_) => {
            // Entry (row, column) of the 4 × 4.
            let at = |row: usize, column: usize| match reading {
                Reading::Rows(_) => v[row * 4 + column],
                _ => v[column * 4 + row],
            };
            if [at(3, 0), at(3, 1), at(3, 2), at(3, 3)] != [0.0, 0.0, 0.0, 1.0] {
                return Err(ReadError::NotAffine);
            }
            let rows = [0, 1, 2].map(|r| [0, 1, 2].map(|c| at(r, c)));
            let translation = [at(0, 3), at(1, 3), at(2, 3)];
            (
                RotationSpec::Matrix(rows.concat().try_into().map_err(|_| ReadError::NoNumbers)?),
                (translation != [0.0; 3]).then_some(translation),
            )
        }
        Reading::ScalarFirst => (RotationSpec::Quat([v[0], v[1], v[2], v[3]]), None),
        Reading::ScalarLast | Reading::ImaginaryUnits => {
            (RotationSpec::Quat([v[3], v[0], v[1], v[2]]), None)
        }
        Reading::EulerIntrinsic(sequence) | Reading::EulerExtrinsic(sequence) => {
            let angles_deg = sequence.axes().map(|axis| v[axis.index()].to_degrees());
            (
                RotationSpec::Euler {
                    sequence,
                    angles_deg,
                },
                None,
            )
        }
    })
}

/// The library's printing in `text`, read from `from` in `frame` (the
/// frame the library's numbers are in; Unity's is always its own), as a
/// spec in Gimbal's frame and the note that says how it was read.
///
/// ```
/// # use gimbal_math::code::read::{read, From};
/// # use gimbal_math::code::{CodeFrame, Library};
/// let (spec, note) = read("[0, 0, 0.7071067811865476, 0.7071067811865476]", From::Library(Library::Three), CodeFrame::ZUp).unwrap();
/// assert_eq!(spec.to_string(), "quat:0.7071067811865476,0,0,0.7071067811865476");
/// assert!(note.to_string().contains("x, y, z, w (scalar last)"));
/// ```
///
/// # Errors
/// No numbers, `nan`, a count no printing has, an unknown Euler order, a
/// 4 × 4 that is not affine, or a y-up frame for Unity or Blender.
pub fn read(
    text: &str,
    from: From,
    frame: CodeFrame,
) -> Result<(RotationSpec, ReadNote), ReadError> {
    let parts = parts(text)?;
    let (library, printing, reading, other) = match from {
        From::Automatic => automatic(&parts)?,
        From::Library(library) => of_library(library, &parts)?,
    };
    let expected = match reading {
        Reading::Rows(n) | Reading::Columns(n) => n * n,
        Reading::ScalarFirst | Reading::ScalarLast | Reading::ImaginaryUnits => 4,
        Reading::EulerIntrinsic(_) | Reading::EulerExtrinsic(_) => 3,
    };
    if parts.numbers.len() != expected {
        return Err(ReadError::Count {
            found: parts.numbers.len(),
            library,
        });
    }
    let (spec, translation) = spec_of(&parts.numbers, reading)?;
    let target = match library {
        Some(Library::Unity) => Target::Unity,
        Some(fixed) if fixed.frame_is_fixed() && frame != CodeFrame::ZUp => {
            return Err(ReadError::FixedFrame(fixed));
        }
        _ => Target::Reader(frame),
    };
    let (spec, converted_from) = match target.note() {
        None => (spec, None),
        Some(_) => {
            let converted = if target == Target::Unity {
                Converted::Unity
            } else {
                Converted::YUp
            };
            (back_to_gimbal(&spec, target), Some(converted))
        }
    };
    Ok((
        spec,
        ReadNote {
            library,
            printing,
            reading,
            other,
            converted_from,
            translation,
        },
    ))
}

/// `spec`, whose numbers are in `target`'s frame, in Gimbal's: its
/// quaternion's parts moved back (a spec that is no rotation stays, for
/// its own message).
fn back_to_gimbal(spec: &RotationSpec, target: Target) -> RotationSpec {
    let Ok((rotation, _)) = spec.rotation() else {
        return *spec;
    };
    let q = rotation.quat();
    let back = match target {
        Target::Unity => DQuat::from_xyzw(-q.x, -q.z, -q.y, q.w),
        _ => DQuat::from_xyzw(q.x, -q.z, q.y, q.w),
    };
    let back = Rotation::from_quat(back).map_or(q, |r| r.quat());
    RotationSpec::Quat([back.w, back.x, back.y, back.z])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ZYX (0.5, 0.3, −0.2) rad: what the printings below hold.
    fn expected() -> Rotation {
        let sequence = EulerSequence::parse("ZYX").expect("valid");
        Rotation::from_euler(sequence, [0.5, 0.3, -0.2]).expect("finite")
    }

    fn angle_to_expected(text: &str, from: From) -> (f64, ReadNote) {
        let (spec, note) =
            read(text, from, CodeFrame::ZUp).unwrap_or_else(|e| panic!("{text}: {e}"));
        let (rotation, _) = spec.rotation().unwrap_or_else(|e| panic!("{text}: {e}"));
        (rotation.angle_to(&expected()), note)
    }

    // Printed by the libraries themselves (glm 0.9.9.8, Eigen 3.4.0, numpy
    // 2.4, mathutils 3.3.0, three.js 0.187, gl-matrix 3.4.4); the library
    // tests print them anew.
    const PRINTED: [(&str, Library, Reading); 10] = [
        (
            "dmat3x3((0.838387, 0.458013, -0.295520), (-0.521393, 0.831942, -0.189796), (0.158927, 0.313205, 0.936293))",
            Library::Glm,
            Reading::Columns(3),
        ),
        (
            "mat4x4((0.838387, 0.458013, -0.295520, 0.000000), (-0.521393, 0.831942, -0.189796, 0.000000), (0.158927, 0.313204, 0.936293, 0.000000), (0.000000, 0.000000, 0.000000, 1.000000))",
            Library::Glm,
            Reading::Columns(4),
        ),
        (
            "dquat(0.949555, {-0.132431, 0.119647, 0.257859})",
            Library::Glm,
            Reading::ScalarFirst,
        ),
        (
            " 0.838387 -0.521393  0.158927\n 0.458013  0.831942  0.313205\n -0.29552 -0.189796  0.936293",
            Library::Eigen,
            Reading::Rows(3),
        ),
        (
            "-0.132431i + 0.119647j + 0.257859k + 0.949555",
            Library::Eigen,
            Reading::ImaginaryUnits,
        ),
        (
            "array([[ 0.83838664, -0.52139252,  0.15892663],\n       [ 0.45801271,  0.83194188,  0.31320451],\n       [-0.29552021, -0.18979606,  0.93629336]])",
            Library::Numpy,
            Reading::Rows(3),
        ),
        (
            "array([-0.13243055,  0.11964727,  0.2578589 ,  0.94955541])",
            Library::Scipy,
            Reading::ScalarLast,
        ),
        (
            "Matrix(((0.8383866548538208, -0.5213925242424011, 0.15892663598060608),\n        (0.4580127000808716, 0.8319419026374817, 0.3132045269012451),\n        (-0.29552021622657776, -0.1897960603237152, 0.936293363571167)))",
            Library::Blender,
            Reading::Rows(3),
        ),
        (
            "Euler((-0.20000000298023224, 0.30000001192092896, 0.5), 'XYZ')",
            Library::Blender,
            Reading::EulerExtrinsic(EulerSequence::ALL[0]),
        ),
        (
            "[-0.2,0.3,0.5,\"ZYX\"]",
            Library::Three,
            Reading::EulerIntrinsic(EulerSequence::ALL[0]),
        ),
    ];

    #[test]
    fn each_printing_is_recognised_and_read_as_its_library_reads_it() {
        for (text, library, reading) in PRINTED {
            for from in [From::Automatic, From::Library(library)] {
                let (angle, note) = angle_to_expected(text, from);
                // glm and Eigen print six digits, mathutils float.
                assert!(angle < 2e-6, "{from:?} {text}: off by {angle:e}");
                // Eigen's matrix is a bare list of numbers: no name to tell.
                let bare = from == From::Automatic
                    && reading == Reading::Rows(3)
                    && library == Library::Eigen;
                assert_eq!(note.library, (!bare).then_some(library), "{from:?} {text}");
                if !matches!(
                    reading,
                    Reading::EulerExtrinsic(_) | Reading::EulerIntrinsic(_)
                ) {
                    assert_eq!(note.reading, reading, "{from:?} {text}");
                }
            }
        }
    }

    #[test]
    fn a_bare_list_is_read_as_its_last_row_says_or_as_chosen() {
        let r = expected().matrix();
        let columns: Vec<String> = glam::DMat4::from_mat3(r)
            .to_cols_array()
            .iter()
            .map(f64::to_string)
            .collect();
        let text = format!("[{}]", columns.join(", "));
        // Both readings of a rotation's 4 × 4 end in 0 0 0 1: columns, and the note says how to choose rows.
        let (angle, note) = angle_to_expected(&text, From::Automatic);
        assert!(angle < 1e-12);
        assert_eq!(note.reading, Reading::Columns(4));
        assert_eq!(note.other, Some((Library::Numpy, Reading::Rows(4))));
        assert!(note.to_string().contains("choose From: numpy"), "{note}");
        // With a translation only one reading is affine.
        let mut translated = glam::DMat4::from_mat3(r);
        translated.w_axis = glam::DVec4::new(1.0, 2.0, 3.0, 1.0);
        let rows: Vec<String> = translated
            .transpose()
            .to_cols_array()
            .iter()
            .map(f64::to_string)
            .collect();
        let (angle, note) = angle_to_expected(&rows.join(" "), From::Automatic);
        assert!(angle < 1e-12);
        assert_eq!(
            (note.reading, note.other, note.translation),
            (Reading::Rows(4), None, Some([1.0, 2.0, 3.0]))
        );
        // Nine numbers: row by row, as Gimbal's matrix: format, or columns when chosen.
        let nine: Vec<String> = r.to_cols_array().iter().map(f64::to_string).collect();
        let (angle, _) = angle_to_expected(&nine.join(","), From::Library(Library::Three));
        assert!(angle < 1e-12);
        let (_, note) = read(&nine.join(","), From::Automatic, CodeFrame::ZUp).expect("reads");
        assert_eq!(
            (note.reading, note.other),
            (
                Reading::Rows(3),
                Some((Library::Three, Reading::Columns(3)))
            )
        );
    }

    #[test]
    fn unity_and_y_up_printings_come_back_to_gimbals_frame() {
        let r = expected();
        for (library, frame) in [
            (Library::Unity, CodeFrame::ZUp),
            (Library::Three, CodeFrame::YUp),
        ] {
            let code = super::super::snippet(
                library,
                &r,
                crate::export::Representation::Quaternion,
                frame,
            )
            .expect("code");
            let line = code.lines().last().expect("a line");
            let (spec, note) = read(line, From::Library(library), frame).expect("reads");
            let (back, _) = spec.rotation().expect("a rotation");
            assert!(
                back.angle_to(&r) < 1e-6,
                "{library:?}: {line} read as {spec}"
            );
            assert!(note.converted_from.is_some(), "{note}");
        }
    }

    #[test]
    fn a_bad_printing_says_what_is_wrong() {
        let cases: [(&str, From, ReadError); 6] = [
            ("array([])", From::Automatic, ReadError::NoNumbers),
            (
                "quat(nan, {0, 0, 0})",
                From::Automatic,
                ReadError::NotFinite,
            ),
            (
                "1 2 3 4 5",
                From::Automatic,
                ReadError::Count {
                    found: 5,
                    library: None,
                },
            ),
            (
                "[0.1, 0.2, 0.3, 'XXY']",
                From::Library(Library::Three),
                ReadError::Order("XXY".into()),
            ),
            (
                "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16",
                From::Automatic,
                ReadError::NotAffine,
            ),
            (
                "1 0 0 0",
                From::Library(Library::Numpy),
                ReadError::Count {
                    found: 4,
                    library: Some(Library::Numpy),
                },
            ),
        ];
        for (text, from, expected) in cases {
            assert_eq!(
                read(text, from, CodeFrame::ZUp).map(|_| ()),
                Err(expected.clone()),
                "{text}"
            );
            assert!(!expected.to_string().is_empty());
        }
        assert_eq!(
            read("1 0 0 0", From::Library(Library::Blender), CodeFrame::YUp).map(|_| ()),
            Err(ReadError::FixedFrame(Library::Blender))
        );
    }
}
