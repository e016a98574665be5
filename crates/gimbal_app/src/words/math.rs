//! gimbal_math's messages in the language in use: what is wrong with a
//! typed or pasted spec, a matrix that is no rotation, an Euler sequence,
//! and what was adjusted. gimbal_math words them in English (the command
//! line prints those, unchanged); its errors are typed, so the UI words
//! each in German from its fields, with the terms of [`super::de`].

use super::numbers::localized;
use super::{Lang, lang};
use gimbal_math::euler::EulerSequenceError;
use gimbal_math::matrix_check::{MAX_PROJECTED_ERROR, MatrixError};
use gimbal_math::rotation::QuatError;
use gimbal_math::spec::{RotationProblem, SpecError, SpecWarning};

/// Why a spec names no rotation or transform.
#[must_use]
pub fn spec_error(error: &SpecError) -> String {
    match lang() {
        Lang::En => error.to_string(),
        Lang::De => german_spec_error(error),
    }
}

/// What was adjusted in a spec that still names a rotation.
#[must_use]
pub fn spec_warning(warning: &SpecWarning) -> String {
    match (lang(), warning) {
        (Lang::En, _) => warning.to_string(),
        (Lang::De, SpecWarning::Normalised { length }) => format!(
            "die Länge des Quaternions ist {}, nicht 1; es wurde normiert",
            localized(length.to_string())
        ),
        (
            Lang::De,
            SpecWarning::Projected {
                orthogonality_error,
            },
        ) => format!(
            "die Matrix ist nicht genau orthonormal (‖MᵀM − I‖ = {}); verwendet wurde die nächstgelegene Drehung",
            localized(format!("{orthogonality_error:.3e}"))
        ),
    }
}

/// Why a matrix is no rotation.
#[must_use]
pub fn matrix_error(error: &MatrixError) -> String {
    if lang() == Lang::En {
        return error.to_string();
    }
    match error {
        MatrixError::NotFinite => {
            "die Matrix hat einen Eintrag, der keine endliche Zahl ist".into()
        }
        MatrixError::Singular { det } => format!(
            "die Matrix ist singulär (det = {}): sie plättet den Raum, also ist sie keine Drehung",
            localized(format!("{det:e}"))
        ),
        MatrixError::Reflection { det } => format!(
            "die Matrix ist eine Spiegelung (det = {} < 0), keine Drehung",
            localized(det.to_string())
        ),
        MatrixError::NotOrthonormal {
            orthogonality_error,
        } => format!(
            "die Matrix ist weit von orthonormal entfernt (‖MᵀM − I‖ = {}, mehr als {}): ihre Spalten müssen die Länge 1 haben und aufeinander senkrecht stehen",
            localized(format!("{orthogonality_error:.3}")),
            localized(MAX_PROJECTED_ERROR.to_string())
        ),
    }
}

/// Why a text is no Euler sequence.
#[must_use]
pub fn sequence_error(error: &EulerSequenceError) -> String {
    if lang() == Lang::En {
        return error.to_string();
    }
    match error {
        EulerSequenceError::Length(s) => format!(
            "eine Euler-Folge hat drei Achsenbuchstaben, `{s}` hat {}",
            s.chars().count()
        ),
        EulerSequenceError::Letter(c) => {
            format!("`{c}` ist keine Achse: verwenden Sie x, y oder z")
        }
        EulerSequenceError::MixedCase(s) => format!(
            "`{s}` mischt Groß- und Kleinbuchstaben: schreiben Sie alles groß für intrinsisch („ZXZ“) oder alles klein für extrinsisch („zxz“)"
        ),
        EulerSequenceError::RepeatedAxis(s) => format!(
            "`{s}` dreht zweimal nacheinander um dieselbe Achse; aufeinanderfolgende Achsen müssen verschieden sein"
        ),
    }
}

fn quat_error(error: &QuatError) -> &'static str {
    match error {
        QuatError::NotFinite => "das Quaternion hat eine Komponente, die keine endliche Zahl ist",
        QuatError::Zero => "das Nullquaternion ist keine Drehung (seine Länge darf nicht 0 sein)",
    }
}

/// What the numbers of a kind are, as gimbal_math names them in a count
/// error, in German.
fn what(english: &str) -> &str {
    match english {
        "w,x,y,z, scalar first" => "w,x,y,z, Skalar zuerst",
        "r11,r12,r13,r21,…,r33, row by row" => "r11,r12,r13,r21,…,r33, zeilenweise",
        "nx,ny,nz,degrees" => "nx,ny,nz,Grad",
        "x,y,z in radians" => "x,y,z im Bogenmaß",
        "three angles in degrees" => "drei Winkel in Grad",
        "degrees" => "Grad",
        other => other,
    }
}

const ROTATION_KINDS: &str = "quat, matrix, axis, rotvec oder euler";

fn german_spec_error(error: &SpecError) -> String {
    match error {
        SpecError::Empty => {
            "die Angabe ist leer: schreiben Sie z. B. quat:1,0,0,0 oder euler:ZXZ:10,20,30".into()
        }
        SpecError::MissingColon { text } => {
            format!("`{text}` hat keinen `:`: schreiben Sie ART:ZAHLEN, z. B. axis:0,0,1,90")
        }
        SpecError::UnknownKind {
            kind,
            transform: false,
        } => format!("unbekannte Art von Drehung `{kind}`: verwenden Sie {ROTATION_KINDS}"),
        SpecError::UnknownKind {
            kind,
            transform: true,
        } => format!(
            "unbekannte Transformation `{kind}`: verwenden Sie translate, scale, shearx, sheary, shearz, rotx, roty, rotz oder eine Drehung ({ROTATION_KINDS})"
        ),
        SpecError::Count {
            kind,
            expected,
            got,
            what: names,
        } => {
            let numbers = if *expected == 1 { "Zahl" } else { "Zahlen" };
            format!(
                "{kind} braucht {expected} {numbers} ({}), erhalten: {got}",
                what(names)
            )
        }
        SpecError::MissingNumber { kind, position, of } => {
            format!("{kind}: Zahl {position} von {of} fehlt")
        }
        SpecError::NotANumber {
            kind,
            position,
            of,
            text,
        } => format!("{kind}: Zahl {position} von {of}, `{text}`, ist keine Zahl"),
        SpecError::NotFinite {
            kind,
            position,
            of,
            text,
        } => format!(
            "{kind}: Zahl {position} von {of} ist `{text}`; nur endliche Zahlen sind erlaubt"
        ),
        SpecError::EulerForm { body } => format!(
            "euler braucht eine Folge und Winkel: euler:SEQ:a,b,c (z. B. euler:ZXZ:10,20,30), nicht `euler:{body}`"
        ),
        SpecError::Sequence(error) => format!("euler: {}", sequence_error(error)),
        SpecError::NoRotation { kind, problem } => {
            let problem = match problem {
                RotationProblem::Quat(error) => quat_error(error).to_owned(),
                RotationProblem::Matrix(error) => matrix_error(error),
                RotationProblem::ZeroAxis => {
                    "die Achse (nx,ny,nz) darf nicht der Nullvektor sein".to_owned()
                }
            };
            format!("{kind}: {problem}")
        }
        SpecError::EmptyFactor { position, of } => {
            format!("Faktor {position} von {of} ist leer: steht ein `*` zu viel da?")
        }
        SpecError::InFactor {
            position,
            of,
            text,
            error,
        } => format!(
            "Faktor {position} von {of} (`{text}`): {}",
            german_spec_error(error)
        ),
    }
}

/// Why eye, target and up give no camera.
#[must_use]
pub fn camera_error(error: &gimbal_math::view::CameraError) -> String {
    use gimbal_math::view::CameraError;
    match (lang(), error) {
        (Lang::En, _) => error.to_string(),
        (Lang::De, CameraError::NotFinite) => {
            "die Zahlen der Kamera müssen endlich sein".into()
        }
        (Lang::De, CameraError::EyeAtTarget) => {
            "das Auge liegt im Ziel: eine Kamera braucht eine Blickrichtung".into()
        }
        (Lang::De, CameraError::UpAlongView) => {
            "„oben“ zeigt entlang der Blickrichtung (oder ist null): so lässt sich rechts nicht von links unterscheiden; wähle ein „oben“ quer zum Blick".into()
        }
    }
}

/// Why a projection is no projection.
#[must_use]
pub fn projection_error(error: &gimbal_math::view::ProjectionError) -> String {
    use gimbal_math::view::ProjectionError;
    match (lang(), error) {
        (Lang::En, _) => error.to_string(),
        (Lang::De, ProjectionError::NotFinite) => {
            "die Zahlen der Projektion müssen endlich sein".into()
        }
        (Lang::De, ProjectionError::FieldOfView) => {
            "der Öffnungswinkel muss echt zwischen 0° und 180° liegen".into()
        }
        (Lang::De, ProjectionError::Aspect) => {
            "das Seitenverhältnis (Breite durch Höhe) muss positiv sein".into()
        }
        (Lang::De, ProjectionError::HalfHeight) => "die halbe Höhe muss positiv sein".into(),
        (Lang::De, ProjectionError::Near) => {
            "near muss positiv sein: die nahe Ebene liegt vor dem Auge".into()
        }
        (Lang::De, ProjectionError::Far) => "far muss größer als near sein".into(),
        (Lang::De, ProjectionError::Overflow) => {
            "die Matrix läuft über: Öffnungswinkel, halbe Höhe oder der Abstand von near zu far ist zu klein".into()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::words::speaking;
    use gimbal_math::spec::{RotationSpec, TransformSpec};

    fn rotation_error(text: &str) -> SpecError {
        match text.parse::<RotationSpec>() {
            Err(error) => error,
            Ok(spec) => spec.rotation().expect_err("no rotation"),
        }
    }

    #[test]
    fn english_is_gimbal_math_own_words() {
        let error = rotation_error("quat:1,0,0");
        assert_eq!(spec_error(&error), error.to_string());
    }

    #[test]
    fn every_kind_of_error_has_german_words() {
        let german = |text: &str| speaking(Lang::De, || spec_error(&rotation_error(text)));
        assert_eq!(
            german(""),
            "die Angabe ist leer: schreiben Sie z. B. quat:1,0,0,0 oder euler:ZXZ:10,20,30"
        );
        assert!(german("quat 1,0,0,0").contains("hat keinen `:`"));
        assert!(german("quaternion:1").contains("unbekannte Art von Drehung `quaternion`"));
        assert_eq!(
            german("quat:1,0,0"),
            "quat braucht 4 Zahlen (w,x,y,z, Skalar zuerst), erhalten: 3"
        );
        assert!(german("quat:1,,0,0").contains("Zahl 2 von 4 fehlt"));
        assert!(german("quat:1,x,0,0").contains("`x`, ist keine Zahl"));
        assert!(german("quat:NaN,0,0,0").contains("nur endliche Zahlen"));
        assert!(german("euler:ZYX").contains("euler braucht eine Folge und Winkel"));
        assert!(german("euler:ZQZ:1,2,3").contains("`Q` ist keine Achse"));
        assert!(german("euler:ZxZ:1,2,3").contains("mischt Groß- und Kleinbuchstaben"));
        assert!(german("euler:XXY:1,2,3").contains("zweimal nacheinander"));
        assert!(german("euler:ABCD:1,2,3").contains("drei Achsenbuchstaben"));
        assert!(german("quat:0,0,0,0").contains("Nullquaternion"));
        assert!(german("axis:0,0,0,1").contains("Nullvektor"));
        assert!(german("matrix:1,0,0,0,1,0,0,0,-1").contains("Spiegelung (det = -1 < 0)"));
        assert!(german("matrix:0,0,0,0,0,0,0,0,0").contains("singulär"));
        assert!(german("matrix:2,0,0,0,1,0,0,0,1").contains("weit von orthonormal"));
        let transform = |text: &str| {
            let error = text.parse::<TransformSpec>().expect_err("no transform");
            speaking(Lang::De, || spec_error(&error))
        };
        assert!(transform("spin:1").contains("unbekannte Transformation `spin`"));
        assert!(transform("rotx:1 * ").contains("ist leer"));
        assert!(
            transform("scale:1,2 * rotz:1")
                .starts_with("Faktor 1 von 2 (`scale:1,2`): scale braucht 3 Zahlen")
        );
    }

    #[test]
    fn warnings_in_german_keep_their_numbers_with_a_decimal_comma() {
        let (_, warnings) = "quat:2,0,0,0"
            .parse::<RotationSpec>()
            .expect("parses")
            .rotation()
            .expect("a rotation");
        let text = speaking(Lang::De, || spec_warning(&warnings[0]));
        assert_eq!(
            text,
            "die Länge des Quaternions ist 2, nicht 1; es wurde normiert"
        );
        let (_, warnings) = "matrix:1.001,0,0,0,1,0,0,0,1"
            .parse::<RotationSpec>()
            .expect("parses")
            .rotation()
            .expect("a rotation");
        let text = speaking(Lang::De, || spec_warning(&warnings[0]));
        assert!(text.contains("= 2,001e-3)"), "{text}");
    }
}
