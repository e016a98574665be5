//! How a library's printing was read, and why it could not be, in the
//! reader's language: English is gimbal_math's own words
//! ([`ReadNote`]'s and [`ReadError`]'s `Display`), German is here.

use super::numbers::localized;
use super::{Lang, lang};
use gimbal_math::code::compare::Mistake;
use gimbal_math::code::read::{Converted, ReadError, ReadNote, Reading};
use gimbal_math::code::{Fact, Library};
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

/// A snippet's comment, for `gimbal_math::code`'s `…_in` writers.
#[must_use]
pub fn fact(fact: &Fact) -> String {
    match lang() {
        Lang::En => fact.to_string(),
        Lang::De => german_fact(fact),
    }
}

/// A library's conventions in German: matrices, quaternions, angles, frame.
fn german_conventions(library: Library) -> [&'static str; 4] {
    match library {
        Library::Glm => [
            "spaltenweise: mat3(...) nimmt die Spalten, m[c][r] ist Zeile r von Spalte c",
            "glm::dquat(w, x, y, z) nimmt w zuerst, speichert aber x, y, z, w (q[0] ist x)",
            "Bogenmaß (glm::radians rechnet um); dquat und dmat3 sind double, quat und mat3 float",
            "",
        ],
        Library::Eigen => [
            "spaltenweise gespeichert, aber m << ... füllt sie Zeile für Zeile",
            "Quaterniond(w, x, y, z) nimmt w zuerst; q.coeffs() ist x, y, z, w",
            "Bogenmaß",
            "",
        ],
        Library::Three => [
            "m.elements ist spaltenweise, aber set(...) nimmt die Zeilen",
            "Quaternion(x, y, z, w) und toArray() haben den Skalar zuletzt",
            "Bogenmaß (THREE.MathUtils.degToRad rechnet um); die Euler-Reihenfolge 'XYZ' ist intrinsisch: R = Rx Ry Rz",
            "rechtshändig, y nach oben (wie glTF)",
        ],
        Library::GlMatrix => [
            "spaltenweise: mat3.fromValues(...) nimmt die Spalten; Float32Array (7 Stellen), außer mit setMatrixArrayType(Array)",
            "[x, y, z, w]: Skalar zuletzt",
            "Bogenmaß, aber quat.fromEuler nimmt Grad",
            "",
        ],
        Library::Unity => [
            "spaltenweise: Matrix4x4(c0, c1, c2, c3) nimmt die Spalten; float (7 Stellen)",
            "Quaternion(x, y, z, w): Skalar zuletzt; float",
            "Grad (Quaternion.Euler, Quaternion.AngleAxis)",
            "linkshändig, y nach oben: ein positiver Winkel dreht, von der Achsenspitze gesehen, im Uhrzeigersinn",
        ],
        Library::Blender => [
            "Matrix(...) nimmt die Zeilen, und m[i] ist Zeile i; float (7 Stellen)",
            "Quaternion((w, x, y, z)) nimmt w zuerst",
            "Bogenmaß (math.radians rechnet um); die Euler-Reihenfolgen sind extrinsisch: 'XYZ' dreht zuerst um x",
            "rechtshändig, z nach oben, wie Gimbal",
        ],
        Library::Glsl => [
            "spaltenweise: mat3(...) nimmt die Spalten, R[c] ist Spalte c; float (7 Stellen)",
            "kein Quaterniontyp (ein vec4, in einer eigenen Reihenfolge)",
            "Bogenmaß",
            "",
        ],
        Library::Wgsl => [
            "spaltenweise: mat3x3<f32>(...) nimmt die Spalten, R[c] ist Spalte c; f32 (7 Stellen)",
            "kein Quaterniontyp (ein vec4<f32>, in einer eigenen Reihenfolge)",
            "Bogenmaß",
            "",
        ],
        Library::Numpy => [
            "np.array([[...], ...]) ist Zeile für Zeile (C-Ordnung): r[i, j] ist Zeile i, Spalte j",
            "keine Drehtypen: die Drehung als ihre Matrix",
            "Bogenmaß (np.deg2rad rechnet um)",
            "",
        ],
        Library::Scipy => [
            "from_matrix und as_matrix sind Zeile für Zeile",
            "from_quat und as_quat sind x, y, z, w: Skalar zuletzt",
            "Bogenmaß, oder degrees=True; from_euler('XYZ') ist intrinsisch, 'xyz' extrinsisch",
            "",
        ],
        Library::Glam => [
            "spaltenweise: from_cols_array nimmt die Spalten",
            "DQuat::from_xyzw(x, y, z, w): Skalar zuletzt",
            "Bogenmaß (f64::to_radians rechnet um); EulerRot::XYZ ist intrinsisch, XYZEx extrinsisch",
            "",
        ],
        Library::Nalgebra => [
            "spaltenweise gespeichert, aber Matrix3::new(...) nimmt die Zeilen",
            "Quaternion::new(w, x, y, z) nimmt w zuerst; q.coords ist x, y, z, w",
            "Bogenmaß",
            "",
        ],
    }
}

fn german_fact(fact: &Fact) -> String {
    use gimbal_math::code::fact_axes;
    match fact {
        Fact::Matrices(l) => format!("Matrizen: {}.", german_conventions(*l)[0]),
        Fact::Quaternions(l) => format!("Quaternionen: {}.", german_conventions(*l)[1]),
        Fact::Angles(l) => format!("Winkel: {}.", german_conventions(*l)[2]),
        Fact::Frame(l) => format!("Koordinatensystem: {}.", german_conventions(*l)[3]),
        Fact::RotationVector { vector, angle_rad } => format!(
            "Der Drehvektor ({}, {}, {}) rad ist der Winkel {angle_rad:?} rad um seine Einheitsachse.",
            vector[0], vector[1], vector[2]
        ),
        Fact::Turns { order } => format!("Ein Produkt von Drehungen um die Achsen des Körpers, von links nach rechts: intrinsisch {order}."),
        Fact::Reversed { extrinsic, intrinsic } => {
            format!("Extrinsisch {extrinsic} (um die festen Achsen) ist intrinsisch {intrinsic} mit umgekehrten Winkeln.")
        }
        Fact::NoProperOrders { library, sequence } => format!(
            "{} hat keine eigentlichen Euler-Reihenfolgen wie {sequence}: dieselbe Drehung als Quaternion.",
            library.title()
        ),
        Fact::GlmEuler { order } => {
            let [a, b, c] = fact_axes(order);
            format!("glm::eulerAngle{order}(a, b, c) ist das Produkt R{a}(a) R{b}(b) R{c}(c): intrinsisch {order}.")
        }
        Fact::ThreeByAxis => "THREE.Euler nimmt die Winkel um x, y und z, in jeder Reihenfolge.".into(),
        Fact::GlMatrixEuler { order } => format!(
            "quat.fromEuler nimmt die Grad um x, y und z; seine Reihenfolge '{}' ist intrinsisch {order}.",
            order.to_ascii_lowercase()
        ),
        Fact::BlenderEuler { order, intrinsic } => format!(
            "Euler(Winkel um x, y, z, '{order}') dreht um die festen Achsen in der Reihenfolge {order}:
             Gimbals extrinsisch {}, also intrinsisch {intrinsic}.",
            order.to_ascii_lowercase()
        ),
        Fact::UnityEuler { sequence } => format!(
            "Quaternion.Euler(x, y, z) dreht erst um z, dann um x, dann um y (Grad, um die Achsen der Welt);
             das sind die Winkel dieser Reihenfolge für die Drehung, die Gimbal in {sequence} zeigt."
        ),
        Fact::NoFourByFour => "scipy hat keine 4 x 4-Matrizen: ihr Drehteil.".into(),
        Fact::ConvertedToYUp => "Aus Gimbals System mit z nach oben umgerechnet in eines mit y nach oben (wie three.js und glTF):
             ein Punkt (x, y, z) in Gimbal ist hier (x, z, -y), und die Zahlen unten
             sind die dieser Drehung im System mit y nach oben."
            .into(),
        Fact::ConvertedToUnity => "Aus Gimbal (rechtshändig, z nach oben) umgerechnet nach Unity (linkshändig, y nach oben):
             ein Punkt (x, y, z) in Gimbal ist (x, z, y) in Unity. Die Spiegelung dreht jeden
             Winkel andersherum, also ist das Quaternion (w, x, y, z) hier (w, -x, -z, -y)."
            .into(),
        Fact::ZUpForYUp => "Diese Zahlen sind in Gimbals System mit z nach oben: wählen Sie „y nach oben“, um umzurechnen.".into(),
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
    fn every_snippet_speaks_german_in_german() {
        let rotation =
            gimbal_math::rotation::Rotation::from_axis_angle(glam::DVec3::new(1.0, 2.0, 3.0), 1.0)
                .expect("valid");
        for library in Library::ALL {
            for representation in gimbal_math::export::Representation::all() {
                let code = crate::words::speaking(Lang::De, || {
                    gimbal_math::code::snippet_in(
                        library,
                        &rotation,
                        representation,
                        gimbal_math::code::CodeFrame::ZUp,
                        fact,
                    )
                })
                .expect("code");
                assert!(
                    !code.contains("Matrices:") && code.contains("Matrizen:"),
                    "{library:?}:\n{code}"
                );
            }
        }
    }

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
