//! An exercise's feedback in the language in use: the verdict, each
//! mistake's diagnosis, why an answer is malformed, a bad id or seed.
//! English is gimbal_math's own wording (the command line prints it); the
//! types carry what German needs, worded here with the glossary's terms.

use super::numbers::fixed;
use super::{Lang, lang};
use gimbal_math::euler::{EulerSequence, Frame};
use gimbal_math::exercise::{
    AnswerError, AnswerForm, Detail, Diagnosis, ExerciseError, ExerciseId, NumbersForm, Off,
    Verdict, form_words,
};
use gimbal_math::interpolate::Method;

/// The whole message of a verdict: right, or the diagnosis, the detail and,
/// for no known mistake, how far off the answer is.
#[must_use]
pub fn verdict(verdict: &Verdict) -> String {
    if lang() == Lang::En {
        return verdict.to_string();
    }
    let mut text = match verdict.diagnosis {
        None => "Richtig.".to_owned(),
        Some(d) => diagnosis(&d),
    };
    if let Some(d) = verdict.detail {
        text.push(' ');
        text.push_str(&detail(&d));
    }
    if verdict.diagnosis == Some(Diagnosis::None)
        && let Some(off) = verdict.off
    {
        text.push(' ');
        text.push_str(&off_words(off));
    }
    text
}

/// "It is 12.3° off." in the language in use.
#[must_use]
pub fn off_words(off: Off) -> String {
    match (lang(), off) {
        (Lang::En, Off::Degrees(d)) => format!("It is {}° off.", fixed(d, 1)),
        (Lang::En, Off::Distance(d)) => format!("It is {} off.", fixed(d, 3)),
        (Lang::De, Off::Degrees(d)) => format!("Sie liegt {}° daneben.", fixed(d, 1)),
        (Lang::De, Off::Distance(d)) => format!("Sie liegt um {} daneben.", fixed(d, 3)),
    }
}

fn frame_word(sequence: EulerSequence) -> &'static str {
    match sequence.frame() {
        Frame::Intrinsic => "intrinsisch",
        Frame::Extrinsic => "extrinsisch",
    }
}

/// What makes a method's path recognisable, in German.
fn method_trait(method: Method) -> &'static str {
    match method {
        Method::MatrixLerp => {
            "Matrix-lerp mischt die Einträge, also staucht und schert es das Objekt zwischen den Enden"
        }
        Method::MatrixLerpOrthonormalised => {
            "orthonormiertes Matrix-lerp bleibt eine Drehung, dreht aber ungleichmäßig"
        }
        Method::EulerLerp(_) => {
            "Euler-lerp mischt die drei Winkel, also verlässt es den kürzesten Bogen und macht einen Umweg"
        }
        Method::QuatLerp => {
            "Quaternionen-lerp wird nicht normiert: Zwischen den Enden ist sein Quaternion kürzer als 1"
        }
        Method::Nlerp => {
            "nlerp folgt dem kürzesten Bogen, in der Mitte aber schneller als an den Enden"
        }
        Method::Slerp => "slerp dreht gleichmäßig schnell auf dem kürzesten Bogen",
        Method::SlerpLong => {
            "slerp auf dem langen Weg dreht gleichmäßig schnell auf dem längeren Bogen"
        }
    }
}

/// A diagnosis's message.
#[must_use]
pub fn diagnosis(diagnosis: &Diagnosis) -> String {
    if lang() == Lang::En {
        return diagnosis.to_string();
    }
    match *diagnosis {
        Diagnosis::Inverse => "Das ist die inverse Drehung (Rᵀ, q* oder der Winkel negiert): Sie dreht in die Gegenrichtung. Die Spalten in der Lektion zur Drehmatrix zeigen, wohin jede Achse geht.".into(),
        Diagnosis::Extrinsic { asked } => {
            let other = gimbal_math::gimbal::other_frame(asked);
            format!(
                "Diese Winkel passen zu {other} ({}), nicht zu {asked}: dieselben Buchstaben um feste statt um mitbewegte Achsen oder umgekehrt. Siehe die Ansicht intrinsisch und extrinsisch in der Euler-Lektion.",
                frame_word(other)
            )
        }
        Diagnosis::AngleOrder { asked } => {
            let [first, _, third] = asked.axes();
            format!(
                "Der erste und der dritte Winkel sind vertauscht: In {asked} dreht θ₁ um {} und θ₃ um {}. Die Euler-Lektion spielt die drei Drehungen der Reihe nach vor.",
                first.name(),
                third.name()
            )
        }
        Diagnosis::Convention { used, asked } => format!(
            "Das sind die Winkel in {used} ({}), nicht in {asked} ({}). Die Euler-Lektion zeigt die Formeln jeder Konvention.",
            frame_word(used),
            frame_word(asked)
        ),
        Diagnosis::Radians => "Diese Zahlen sind im Bogenmaß, gefragt ist die Antwort in Grad: Multiplizieren Sie mit 180/π.".into(),
        Diagnosis::Degrees => "Diese Zahlen sind in Grad, ein Drehvektor steht aber im Bogenmaß: Multiplizieren Sie mit π/180.".into(),
        Diagnosis::ScalarLast => "Der Skalar steht zuletzt (x, y, z, w, wie scipy schreibt); hier kommt w zuerst: w, x, y, z. Die Quaternion-Lektion zeigt seine Teile.".into(),
        Diagnosis::HalfAngle => "Der Winkel ist um den Faktor zwei falsch: Ein Quaternion enthält den halben Winkel (w = cos(ω/2), der Vektorteil sin(ω/2)·n), die Drehung dreht um ω. Siehe die doppelte Überlagerung in der Quaternion-Lektion.".into(),
        Diagnosis::NotUnit => "Die Richtung stimmt, die Länge ist aber nicht 1: Normieren Sie (das Quaternion oder die Achse vor der Rodrigues-Formel). Siehe die Rodrigues-Lektion.".into(),
        Diagnosis::Order => "Die Faktoren stehen in umgekehrter Reihenfolge: Mit Spaltenvektoren wirkt in A · B zuerst B. Der Stapel der affinen Lektion zeigt jeden Schritt.".into(),
        Diagnosis::W { as_direction: true } => "Der Punkt wurde als Richtung behandelt (w = 0), also fehlt die Verschiebung. Die affine Lektion zeigt Punkte (w = 1) und Richtungen (w = 0).".into(),
        Diagnosis::W { as_direction: false } => "Die Richtung wurde als Punkt behandelt (w = 1), also wurde sie verschoben; eine Richtung (w = 0) wird nur gedreht und gestreckt. Die affine Lektion zeigt beides.".into(),
        Diagnosis::LongWay => "Das ist slerp auf dem langen Bogen: Ist q₀ · q₁ < 0, negieren Sie zuerst ein Ende, damit der Weg den kurzen Bogen nimmt. Siehe die Bögen in der Interpolations-Lektion.".into(),
        Diagnosis::Method { answered, right } => format!(
            "Das ist das Ergebnis von {answered}, nicht von {right}: {}; {}. Die Interpolations-Lektion zeichnet beide.",
            method_trait(right),
            method_trait(answered)
        ),
        Diagnosis::CameraMatrix => "Das ist die Weltmatrix der Kamera (Spalten s, u, −f und das Auge); die Sichtmatrix ist ihre Inverse: Zeilen sᵀ, uᵀ, −fᵀ und −Rᵀ · Auge als Verschiebung. Die Kamera-Lektion zeigt beide.".into(),
        Diagnosis::NoDivide => "Das sind Clip-Koordinaten: NDC sind Clip-x, -y und -z geteilt durch Clip-w. Die Kamera-Lektion verfolgt einen Punkt durch beide.".into(),
        Diagnosis::DepthRange { asked } => format!(
            "Diese Tiefe liegt im Bereich {}, gefragt war {}: OpenGL bildet near und far auf −1 und 1 ab, WebGPU, Vulkan, Direct3D und Metal auf 0 und 1. Die Kamera-Lektion schaltet zwischen beiden um.",
            asked.other().interval(),
            asked.interval()
        ),
        Diagnosis::Forward => "Diese Kamera blickt entlang +z (eine linkshändige Sicht wie glms lookAtLH und perspectiveLH); bei Gimbal und OpenGL blickt sie entlang −z, die dritte Zeile ist also −f, und Punkte vor der Kamera haben z < 0. Siehe die Kamera-Achsen in der Kamera-Lektion.".into(),
        Diagnosis::None => "Das ist nicht die Antwort und auch keiner der Fehler, die Gimbal kennt.".into(),
    }
}

/// A fact beyond the diagnosis.
#[must_use]
pub fn detail(detail: &Detail) -> String {
    if lang() == Lang::En {
        return detail.to_string();
    }
    let three = |v: &[f64; 3]| {
        v.iter()
            .map(|x| fixed(*x, 3))
            .collect::<Vec<_>>()
            .join("; ")
    };
    match detail {
        Detail::MatrixTests { lengths, dots, det } => format!(
            "Ihre Spalten haben die Längen {}, ihre Skalarprodukte sind {}, und ihre Determinante ist {}.",
            three(lengths),
            three(dots),
            fixed(*det, 3)
        ),
        Detail::SameTriple => "Beide Tripel sind richtig, aber es ist dasselbe Tripel: Ändern Sie bei kardanischer Blockade θ₁ und θ₃ gemeinsam, um ein anderes zu finden.".into(),
    }
}

/// What the asked form is, in words.
#[must_use]
pub fn form(form: AnswerForm) -> String {
    if lang() == Lang::En {
        return form_words(form);
    }
    match form {
        AnswerForm::Numbers(n) => match n {
            NumbersForm::Matrix4 => "eine 4 × 4-Matrix, 16 Zahlen zeilenweise".into(),
            NumbersForm::Matrix3 => "eine 3 × 3-Matrix, 9 Zahlen zeilenweise".into(),
            NumbersForm::Vector => "ein Vektor, 3 Zahlen x, y, z".into(),
            NumbersForm::Euler(seq) => format!("drei {seq}-Winkel θ₁, θ₂, θ₃ in Grad"),
            NumbersForm::EulerPair(seq) => {
                format!("zwei Tripel von {seq}-Winkeln, 6 Zahlen in Grad")
            }
            NumbersForm::AxisAngle => "eine Achse und ein Winkel: nx, ny, nz, ω in Grad".into(),
            NumbersForm::RotVec => "ein Drehvektor, 3 Zahlen im Bogenmaß".into(),
            NumbersForm::Quat => "ein Quaternion, 4 Zahlen w, x, y, z".into(),
            NumbersForm::ClipNdc => "Clip-x, -y, -z, -w und NDC-x, -y, -z: 7 Zahlen".into(),
            NumbersForm::Scalar => "eine Zahl".into(),
        },
        AnswerForm::Choice(choices) => format!(
            "eine von {}",
            choices.iter().map(|c| c.id).collect::<Vec<_>>().join(", ")
        ),
        AnswerForm::Rotation => "eine Drehung".into(),
    }
}

/// Why a text is no answer.
#[must_use]
pub fn answer_error(error: &AnswerError) -> String {
    if lang() == Lang::En {
        return error.to_string();
    }
    match error {
        AnswerError::Empty => "die Antwort ist leer".into(),
        AnswerError::Count { form: f, got } => format!(
            "die Antwort ist {}; angegeben {}: {got}",
            form(AnswerForm::Numbers(*f)),
            if *got == 1 {
                "ist eine Zahl"
            } else {
                "sind Zahlen"
            }
        ),
        AnswerError::NotANumber { position, text } => {
            format!("Zahl {position} der Antwort, `{text}`, ist keine Zahl")
        }
        AnswerError::NotFinite { position } => format!(
            "Zahl {position} der Antwort ist nicht endlich: verwenden Sie nur endliche Zahlen"
        ),
        AnswerError::Spec(e) => super::math::spec_error(e),
        AnswerError::OtherKind { given, asked } => format!(
            "das ist eine `{given}:`-Angabe, gefragt ist {}: Das Umrechnen ist die Aufgabe",
            form(*asked)
        ),
        AnswerError::OtherConvention { given, asked } => {
            format!("das sind {given}-Winkel, gefragt ist {asked}: Das Umrechnen ist die Aufgabe")
        }
        AnswerError::ZeroAxis => "die Achse (nx, ny, nz) darf nicht der Nullvektor sein".into(),
        AnswerError::ZeroQuat => "das Nullquaternion ist keine Drehung".into(),
        AnswerError::UnknownChoice { text, choices } => {
            format!(
                "`{text}` ist keine der Möglichkeiten: {}",
                choices.join(", ")
            )
        }
    }
}

/// A bad id or seed.
#[must_use]
pub fn exercise_error(error: &ExerciseError) -> String {
    if lang() == Lang::En {
        return error.to_string();
    }
    match error {
        ExerciseError::UnknownId(id) => format!(
            "es gibt keine Übung `{id}`: verwenden Sie eine von {}",
            ExerciseId::ALL.map(ExerciseId::name).join(", ")
        ),
        ExerciseError::BadSeed(seed) => {
            format!("der Startwert `{seed}` ist keine ganze Zahl von 0 bis 4294967295")
        }
    }
}
