//! How a library's printing was read, and why it could not be, in the
//! reader's language: English is gimbal_math's own words
//! ([`ReadNote`]'s and [`ReadError`]'s `Display`), German is here.

use super::numbers::localized;
use super::{Lang, lang};
use gimbal_math::code::compare::Mistake;
use gimbal_math::code::read::{Converted, ReadError, ReadNote, Reading};
use gimbal_math::exercise::Diagnosis;
use gimbal_math::gimbal::other_frame;

/// How a printing was read.
#[must_use]
pub fn read_note(note: &ReadNote) -> String {
    match lang() {
        Lang::En => note.to_string(),
        Lang::De => german_note(note),
    }
}

/// Why a printing could not be read.
#[must_use]
pub fn read_error(error: &ReadError) -> String {
    match lang() {
        Lang::En => error.to_string(),
        Lang::De => german_error(error),
    }
}

/// The likely mistake between what was wanted and what the code gives.
#[must_use]
pub fn mistake(mistake: &Mistake) -> String {
    match lang() {
        Lang::En => mistake.to_string(),
        Lang::De => german_mistake(mistake),
    }
}

fn frame_word(sequence: gimbal_math::euler::EulerSequence) -> &'static str {
    match sequence.frame() {
        gimbal_math::euler::Frame::Intrinsic => "intrinsisch",
        gimbal_math::euler::Frame::Extrinsic => "extrinsisch",
    }
}

fn german_mistake(mistake: &Mistake) -> String {
    match mistake {
        Mistake::Diagnosis(Diagnosis::Inverse) => "Ihr Code liefert die Inverse (Rᵀ, q*): eine zeilenweise Matrix spaltenweise gelesen, ein konjugiertes Quaternion, oder R⁻¹, wo R gemeint war".into(),
        Mistake::Diagnosis(Diagnosis::Extrinsic { asked }) => format!(
            "Ihr Code liest die Winkel als {} ({}): dieselben Buchstaben im anderen System",
            other_frame(*asked),
            frame_word(other_frame(*asked))
        ),
        Mistake::Diagnosis(Diagnosis::AngleOrder { asked }) => {
            format!("Ihr Code nimmt die Winkel von {asked} in umgekehrter Reihenfolge: der erste und der dritte vertauscht")
        }
        Mistake::Diagnosis(Diagnosis::Convention { used, asked }) => {
            format!("Ihr Code liest die Winkel als {used} ({}), nicht als {asked}", frame_word(*used))
        }
        Mistake::Diagnosis(Diagnosis::Radians) => "Ihr Code nimmt die Grad als Bogenmaß: rechnen Sie sie um (glm::radians, THREE.MathUtils.degToRad, np.deg2rad)".into(),
        Mistake::Diagnosis(Diagnosis::Degrees) => "Ihr Code rechnet zweimal ins Bogenmaß um, oder gibt Bogenmaß, wo die Bibliothek Grad nimmt (Unity, gl-matrix' fromEuler, scipys degrees=True)".into(),
        Mistake::Diagnosis(Diagnosis::ScalarLast) => "Ihr Code liest die Teile des Quaternions verschoben: x, y, z, w, wo w, x, y, z gemeint war, oder umgekehrt (glms Konstruktor nimmt w zuerst, sein Speicher und three.js x, y, z, w)".into(),
        Mistake::Diagnosis(Diagnosis::HalfAngle) => "Ihr Code dreht um den doppelten oder halben Winkel: ein Quaternion enthält cos(θ/2) und sin(θ/2)".into(),
        Mistake::Diagnosis(other) => super::feedback::diagnosis(other),
        Mistake::Axes => "Die Drehung Ihres Codes ist in einem System mit vertauschten y und z geschrieben: die Zahlen einer Engine mit y nach oben (three.js, glTF, Unity) in einem System mit z nach oben gelesen, oder umgekehrt".into(),
        Mistake::Handedness { axis } => format!(
            "Die Drehung Ihres Codes hat die {}-Achse gespiegelt: die Drehung eines linkshändigen Systems (Unitys) in einem rechtshändigen gelesen, wo sie andersherum dreht",
            axis.name()
        ),
    }
}

fn german_reading(reading: Reading) -> String {
    match reading {
        Reading::Rows(n) => format!("{n} × {n}, Zeile für Zeile"),
        Reading::Columns(n) => format!("{n} × {n}, Spalte für Spalte"),
        Reading::ScalarFirst => "ein Quaternion w, x, y, z (Skalar zuerst)".into(),
        Reading::ScalarLast => "ein Quaternion x, y, z, w (Skalar zuletzt)".into(),
        Reading::ImaginaryUnits => "ein Quaternion xi + yj + zk + w".into(),
        Reading::EulerIntrinsic(s) => format!("Radiant um x, y und z, intrinsisch {s}"),
        Reading::EulerExtrinsic(s) => format!("Radiant um x, y und z, extrinsisch {s}"),
    }
}

fn german_note(note: &ReadNote) -> String {
    let mut text = match note.library {
        Some(library) => format!(
            "gelesen als {} von {}: {}",
            note.printing,
            library.title(),
            german_reading(note.reading)
        ),
        None => format!("gelesen als {}", german_reading(note.reading)),
    };
    if let Some((library, reading)) = note.other {
        text.push_str(&format!(
            "; um es als {} zu lesen, wählen Sie „Aus: {}“",
            german_reading(reading),
            library.title()
        ));
    }
    if let Some(frame) = note.converted_from {
        let from = match frame {
            Converted::YUp => "einem System mit y nach oben",
            Converted::Unity => "Unitys linkshändigem System mit y nach oben",
        };
        text.push_str(&format!(
            "; aus {from} in Gimbals System mit z nach oben umgerechnet"
        ));
    }
    if let Some([x, y, z]) = note.translation {
        let [x, y, z] = [x, y, z].map(|v| localized(v.to_string()));
        text.push_str(&format!("; die Verschiebung ({x}; {y}; {z}) bleibt weg"));
    }
    text
}

fn german_error(error: &ReadError) -> String {
    match error {
        ReadError::NoNumbers => {
            "keine Zahlen: fügen Sie ein, was die Bibliothek ausgegeben hat (eine Matrix, ein Quaternion oder Euler-Winkel)".into()
        }
        ReadError::NotFinite => "die Ausgabe enthält nan oder inf: die Drehung der Bibliothek war nicht endlich".into(),
        ReadError::Count { found, library } => format!(
            "{found} Zahlen: {} gibt eine Drehung als 4 (Quaternion), 9 (3 × 3), 16 (4 × 4) oder 3 mit Reihenfolge (Euler-Winkel) aus",
            library.map_or("eine Bibliothek", |l| l.title())
        ),
        ReadError::Order(order) => {
            format!("„{order}“ ist keine Euler-Reihenfolge: schreiben Sie XYZ, XZY, YXZ, YZX, ZXY oder ZYX")
        }
        ReadError::NotAffine => {
            "16 Zahlen, aber keine Lesart endet in der Zeile 0 0 0 1 einer affinen 4 × 4-Matrix".into()
        }
        ReadError::FixedFrame(library) => {
            format!("{} hat ein eigenes Koordinatensystem: --frame gilt hier nicht", library.title())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gimbal_math::code::read::{From, read};
    use gimbal_math::code::{CodeFrame, Library};

    #[test]
    fn every_note_and_error_has_german_words() {
        let (_, note) =
            read("0 0 0 1", From::Library(Library::Unity), CodeFrame::ZUp).expect("reads");
        let text = crate::words::speaking(Lang::De, || read_note(&note));
        assert!(
            text.contains("Skalar zuletzt") && text.contains("Unitys"),
            "{text}"
        );
        let error = ReadError::Count {
            found: 5,
            library: None,
        };
        let text = crate::words::speaking(Lang::De, || read_error(&error));
        assert!(text.starts_with("5 Zahlen"), "{text}");
    }
}
