//! Each exercise's title, prompt and hint, in both languages: one array
//! per language in the order of [`ExerciseId::ALL`], so the compiler
//! refuses a language with an exercise missing. The prompts name the given
//! data by the names the panel and the JSON show (`p`, `q₁`, `t`, …), and
//! use the glossary of [`super::de`].

use super::{Lang, lang};
use gimbal_math::exercise::ExerciseId;

/// What an exercise says.
#[derive(Debug)]
pub struct ExerciseText {
    /// A short title, for the list.
    pub title: &'static str,
    /// What to do.
    pub prompt: &'static str,
    /// The one hint.
    pub hint: &'static str,
}

/// `id`'s words in the thread's language.
#[must_use]
pub fn text(id: ExerciseId) -> &'static ExerciseText {
    let index = ExerciseId::ALL.iter().position(|i| *i == id).unwrap_or(0);
    match lang() {
        Lang::En => &EN[index],
        Lang::De => &DE[index],
    }
}

const fn t(title: &'static str, prompt: &'static str, hint: &'static str) -> ExerciseText {
    ExerciseText {
        title,
        prompt,
        hint,
    }
}

/// English.
static EN: [ExerciseText; 20] = [
    t(
        "The matrix of a stack",
        "Multiply out the stack: write its homogeneous 4 × 4 matrix, 16 numbers row by row, the bottom row too.",
        "Write each factor's 4 × 4 matrix and multiply them in the order written: M = A · B · C. With column vectors the rightmost factor acts first on a point, but the product is still taken as written.",
    ),
    t(
        "Where a point goes",
        "Apply the stack to the given point p (w = 1) or direction d (w = 0): write its image x, y, z.",
        "Apply the rightmost factor first. A point has w = 1 and is moved by the translation; a direction has w = 0 and only turns and stretches.",
    ),
    t(
        "T · R or R · T?",
        "The object was placed by one of the two products of the translation T and the rotation R, and its origin now sits at the point given. Which product is it: TR or RT?",
        "T · R turns the object in place, then moves it: its origin lands at t. R · T moves it first, then turns the moved object about the world's origin: its origin lands at R t.",
    ),
    t(
        "The matrix of a turn",
        "Write the rotation matrix R of the given axis and angle, 9 numbers row by row.",
        "Normalise the axis first. The Rodrigues formula R = I + sin ω K + (1 − cos ω) K², with K the cross-product matrix of the unit axis, gives all nine entries; R's columns are the images of x, y and z.",
    ),
    t(
        "The inverse of a rotation",
        "Write the inverse R⁻¹ of the given rotation matrix, 9 numbers row by row.",
        "A rotation's inverse is its transpose: its rows become its columns.",
    ),
    t(
        "Is it a rotation?",
        "Test the given matrix in the lecture's order: are its columns of length 1, are they perpendicular, is its determinant +1? Answer rotation if all three hold, else the first test that fails: lengths, perpendicular or determinant.",
        "Compute each column's length, each pair's dot product, then the determinant. A mirror keeps lengths and right angles: only its determinant, −1, gives it away.",
    ),
    t(
        "Euler angles of a matrix",
        "Find angles θ₁, θ₂, θ₃ in degrees of the given rotation in the given convention.",
        "Uppercase letters turn about the body's own, moving axes (intrinsic), lowercase ones about the fixed world axes (extrinsic). The Euler lesson shows this convention's formulas: θ₂ from one entry, θ₁ and θ₃ by atan2 from two pairs.",
    ),
    t(
        "Two triples at gimbal lock",
        "This orientation is at gimbal lock in the given convention. Give two different triples θ₁, θ₂, θ₃ of it, 6 numbers in degrees.",
        "At gimbal lock the first and third axes line up, so only θ₁ + θ₃ (or θ₁ − θ₃) is fixed: change the two together.",
    ),
    t(
        "Axis and angle of a matrix",
        "Find the axis n and the angle ω in degrees of the given rotation matrix: nx, ny, nz, ω.",
        "cos ω = (trace R − 1)/2, and the axis points along (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂). Any positive multiple of the axis is as good.",
    ),
    t(
        "The Rodrigues formula",
        "Turn the point p about the given axis by the given angle: write p′ as x, y, z.",
        "Normalise the axis to n. Then p′ = p cos ω + (n × p) sin ω + n (n · p)(1 − cos ω).",
    ),
    t(
        "The rotation vector",
        "Write the rotation vector of the given rotation: the unit axis times the angle in radians, 3 numbers.",
        "Normalise the axis and multiply it by ω in radians, ω · π/180.",
    ),
    t(
        "The quaternion of a rotation",
        "Write the unit quaternion of the given rotation, the scalar first: w, x, y, z.",
        "q = (cos(ω/2), sin(ω/2) n) with n the unit axis: half the angle. From a matrix, find its axis and angle first.",
    ),
    t(
        "A quaternion product",
        "Multiply the two quaternions: write q₁q₂ as w, x, y, z.",
        "(w₁, v₁)(w₂, v₂) = (w₁w₂ − v₁ · v₂, w₁v₂ + w₂v₁ + v₁ × v₂). The cross product is why the order matters.",
    ),
    t(
        "Turning a vector with a quaternion",
        "Turn v with the given quaternion: write q v q⁻¹ as x, y, z.",
        "Write v as the pure quaternion (0, v), multiply q (0, v) q*, and keep the vector part. The rotation's angle is twice the angle whose cosine is w.",
    ),
    t(
        "Slerp",
        "Interpolate from the first rotation to the second at t with slerp, the short way: write the quaternion w, x, y, z.",
        "Write both as unit quaternions; if their dot product is negative, negate one. With Ω the angle between them, slerp = (sin((1 − t)Ω) q₀ + sin(tΩ) q₁) / sin Ω.",
    ),
    t(
        "Which method drew this path?",
        "The ghosts show one method's path from the first rotation to the second at even steps of t (the given path holds its matrices at t = ¼, ½, ¾). Which method made it: mlerp, euler, nlerp or slerp?",
        "Matrix lerp shrinks and skews the object; Euler lerp takes a detour off the shortest arc; nlerp and slerp follow the same arc, but only slerp's steps are even.",
    ),
    t(
        "Match the ghost",
        "Turn the object with this lesson's controls until it covers the ghost, then check.",
        "Line up one of the object's axes with the ghost's first, then turn about it to bring a second one into place.",
    ),
    t(
        "The view matrix of a camera",
        "A camera sits at the eye and looks at the target, with up as given. Write its view matrix V, 16 numbers row by row.",
        "f = (target − eye) made unit, s = f × up made unit, u = s × f. V's rows are sᵀ, uᵀ and −fᵀ, each with its translation −s · eye, −u · eye and f · eye, and 0, 0, 0, 1 last. It is the inverse of the camera's world matrix.",
    ),
    t(
        "A point through the projection",
        "The point p is given in the camera's space (the camera looks down −z). Project it with the perspective of field of view θ, aspect a, near n and far f in the given depth range: write its clip coordinates x, y, z, w, then its NDC x, y, z.",
        "With t = tan(θ/2): clip x = x/(a·t), clip y = y/t, clip w = −z, and clip z from the matrix's third row (OpenGL's −(f+n)/(f−n) · z − 2fn/(f−n), or [0, 1]'s f/(n−f) · z − fn/(f−n)). NDC are clip x, y, z divided by w.",
    ),
    t(
        "Depth in NDC",
        "A point lies at depth z in the camera's space (z < 0 in front of the eye). Write its NDC depth for near n and far f, in the given depth range.",
        "Clip z is the third row of the projection applied to (0, 0, z, 1), and clip w = −z; divide. The near plane lands at −1 or 0, the far plane at 1.",
    ),
];

/// German.
static DE: [ExerciseText; 20] = [
    t(
        "Die Matrix eines Stapels",
        "Multiplizieren Sie den Stapel aus: Geben Sie seine homogene 4 × 4-Matrix an, 16 Zahlen zeilenweise, auch die unterste Zeile.",
        "Schreiben Sie die 4 × 4-Matrix jedes Faktors auf und multiplizieren Sie in der geschriebenen Reihenfolge: M = A · B · C. Mit Spaltenvektoren wirkt der rechte Faktor zuerst auf einen Punkt, das Produkt wird aber wie geschrieben gebildet.",
    ),
    t(
        "Wohin ein Punkt geht",
        "Wenden Sie den Stapel auf den gegebenen Punkt p (w = 1) oder die Richtung d (w = 0) an: Geben Sie das Bild als x, y, z an.",
        "Wenden Sie den rechten Faktor zuerst an. Ein Punkt hat w = 1 und wird verschoben; eine Richtung hat w = 0 und wird nur gedreht und gestreckt.",
    ),
    t(
        "T · R oder R · T?",
        "Das Objekt wurde mit einem der beiden Produkte aus der Verschiebung T und der Drehung R platziert; sein Ursprung liegt jetzt im gegebenen Punkt. Welches Produkt ist es: TR oder RT?",
        "T · R dreht das Objekt an Ort und Stelle und verschiebt es dann: Sein Ursprung landet bei t. R · T verschiebt es zuerst und dreht das verschobene Objekt dann um den Ursprung der Welt: Sein Ursprung landet bei R t.",
    ),
    t(
        "Die Matrix einer Drehung",
        "Geben Sie die Drehmatrix R zur gegebenen Achse und zum gegebenen Winkel an, 9 Zahlen zeilenweise.",
        "Normieren Sie zuerst die Achse. Die Rodrigues-Formel R = I + sin ω K + (1 − cos ω) K², mit K der Kreuzproduktmatrix der Einheitsachse, liefert alle neun Einträge; die Spalten von R sind die Bilder von x, y und z.",
    ),
    t(
        "Die Inverse einer Drehung",
        "Geben Sie die Inverse R⁻¹ der gegebenen Drehmatrix an, 9 Zahlen zeilenweise.",
        "Die Inverse einer Drehung ist ihre Transponierte: Aus den Zeilen werden die Spalten.",
    ),
    t(
        "Ist das eine Drehung?",
        "Prüfen Sie die gegebene Matrix in der Reihenfolge der Vorlesung: Haben ihre Spalten die Länge 1, stehen sie senkrecht aufeinander, ist ihre Determinante +1? Antworten Sie rotation, wenn alle drei gelten, sonst mit dem ersten Test, der scheitert: lengths, perpendicular oder determinant.",
        "Berechnen Sie die Länge jeder Spalte, das Skalarprodukt jedes Paares, dann die Determinante. Eine Spiegelung erhält Längen und rechte Winkel: Nur ihre Determinante, −1, verrät sie.",
    ),
    t(
        "Euler-Winkel einer Matrix",
        "Bestimmen Sie Winkel θ₁, θ₂, θ₃ in Grad der gegebenen Drehung in der gegebenen Konvention.",
        "Großbuchstaben drehen um die mitbewegten Achsen des Körpers (intrinsisch), Kleinbuchstaben um die festen Achsen der Welt (extrinsisch). Die Euler-Lektion zeigt die Formeln dieser Konvention: θ₂ aus einem Eintrag, θ₁ und θ₃ mit atan2 aus zwei Paaren.",
    ),
    t(
        "Zwei Tripel bei kardanischer Blockade",
        "Diese Orientierung steht in der gegebenen Konvention in kardanischer Blockade. Geben Sie zwei verschiedene Tripel θ₁, θ₂, θ₃ davon an, 6 Zahlen in Grad.",
        "Bei kardanischer Blockade fallen die erste und die dritte Achse zusammen, also ist nur θ₁ + θ₃ (oder θ₁ − θ₃) festgelegt: Ändern Sie beide gemeinsam.",
    ),
    t(
        "Achse und Winkel einer Matrix",
        "Bestimmen Sie die Achse n und den Winkel ω in Grad der gegebenen Drehmatrix: nx, ny, nz, ω.",
        "cos ω = (Spur R − 1)/2, und die Achse zeigt in Richtung (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂). Jedes positive Vielfache der Achse ist genauso gut.",
    ),
    t(
        "Die Rodrigues-Formel",
        "Drehen Sie den Punkt p um die gegebene Achse um den gegebenen Winkel: Geben Sie p′ als x, y, z an.",
        "Normieren Sie die Achse zu n. Dann ist p′ = p cos ω + (n × p) sin ω + n (n · p)(1 − cos ω).",
    ),
    t(
        "Der Drehvektor",
        "Geben Sie den Drehvektor der gegebenen Drehung an: die Einheitsachse mal den Winkel im Bogenmaß, 3 Zahlen.",
        "Normieren Sie die Achse und multiplizieren Sie sie mit ω im Bogenmaß, ω · π/180.",
    ),
    t(
        "Das Quaternion einer Drehung",
        "Geben Sie das Einheitsquaternion der gegebenen Drehung an, den Skalar zuerst: w, x, y, z.",
        "q = (cos(ω/2), sin(ω/2) n) mit n der Einheitsachse: der halbe Winkel. Bei einer Matrix bestimmen Sie zuerst Achse und Winkel.",
    ),
    t(
        "Ein Quaternionenprodukt",
        "Multiplizieren Sie die beiden Quaternionen: Geben Sie q₁q₂ als w, x, y, z an.",
        "(w₁, v₁)(w₂, v₂) = (w₁w₂ − v₁ · v₂, w₁v₂ + w₂v₁ + v₁ × v₂). Das Kreuzprodukt ist der Grund, warum die Reihenfolge zählt.",
    ),
    t(
        "Einen Vektor mit einem Quaternion drehen",
        "Drehen Sie v mit dem gegebenen Quaternion: Geben Sie q v q⁻¹ als x, y, z an.",
        "Schreiben Sie v als reines Quaternion (0, v), multiplizieren Sie q (0, v) q* und behalten Sie den Vektorteil. Der Drehwinkel ist das Doppelte des Winkels, dessen Kosinus w ist.",
    ),
    t(
        "Slerp",
        "Interpolieren Sie mit slerp auf dem kurzen Weg von der ersten zur zweiten Drehung bei t: Geben Sie das Quaternion als w, x, y, z an.",
        "Schreiben Sie beide als Einheitsquaternionen; ist ihr Skalarprodukt negativ, negieren Sie eines. Mit Ω dem Winkel zwischen ihnen ist slerp = (sin((1 − t)Ω) q₀ + sin(tΩ) q₁) / sin Ω.",
    ),
    t(
        "Welche Methode zeichnete diesen Weg?",
        "Die Geisterbilder zeigen den Weg einer Methode von der ersten zur zweiten Drehung in gleichen Schritten von t (der gegebene Weg enthält ihre Matrizen bei t = ¼, ½, ¾). Welche Methode war es: mlerp, euler, nlerp oder slerp?",
        "Matrix-lerp staucht und schert das Objekt; Euler-lerp macht einen Umweg neben dem kürzesten Bogen; nlerp und slerp folgen demselben Bogen, aber nur bei slerp sind die Schritte gleich.",
    ),
    t(
        "Das Geisterbild treffen",
        "Drehen Sie das Objekt mit der Steuerung dieser Lektion, bis es das Geisterbild deckt, und prüfen Sie dann.",
        "Bringen Sie zuerst eine Achse des Objekts auf die des Geisterbilds, dann drehen Sie um sie, bis eine zweite passt.",
    ),
    t(
        "Die Sichtmatrix einer Kamera",
        "Eine Kamera steht im Auge und blickt auf das Ziel, „oben“ wie angegeben. Geben Sie ihre Sichtmatrix V an, 16 Zahlen zeilenweise.",
        "f = (Ziel − Auge) normiert, s = f × oben normiert, u = s × f. Die Zeilen von V sind sᵀ, uᵀ und −fᵀ, jeweils mit der Verschiebung −s · Auge, −u · Auge und f · Auge, zuletzt 0, 0, 0, 1. Sie ist die Inverse der Weltmatrix der Kamera.",
    ),
    t(
        "Ein Punkt durch die Projektion",
        "Der Punkt p ist im Raum der Kamera gegeben (die Kamera blickt entlang −z). Projizieren Sie ihn mit der Perspektive mit Öffnungswinkel θ, Seitenverhältnis a, near n und far f im angegebenen Tiefenbereich: Geben Sie seine Clip-Koordinaten x, y, z, w an, dann seine NDC x, y, z.",
        "Mit t = tan(θ/2): Clip-x = x/(a·t), Clip-y = y/t, Clip-w = −z, und Clip-z aus der dritten Zeile der Matrix (bei OpenGL −(f+n)/(f−n) · z − 2fn/(f−n), bei [0, 1] f/(n−f) · z − fn/(f−n)). NDC sind Clip-x, -y, -z geteilt durch w.",
    ),
    t(
        "Tiefe in NDC",
        "Ein Punkt liegt im Raum der Kamera in der Tiefe z (z < 0 vor dem Auge). Geben Sie seine NDC-Tiefe für near n und far f im angegebenen Tiefenbereich an.",
        "Clip-z ist die dritte Zeile der Projektion angewandt auf (0, 0, z, 1), und Clip-w = −z; teilen Sie. Die nahe Ebene landet bei −1 oder 0, die ferne bei 1.",
    ),
];
