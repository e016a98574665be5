//! The view lesson's exercises: a camera's view matrix, a point's clip and
//! NDC coordinates, and a point's depth in one depth range. The camera
//! and the projection are `crate::view`'s (glm's `lookAtRH` and
//! `perspectiveRH_NO`/`_ZO`); the mistakes are worked here from their
//! definitions.

use super::super::{
    Answer, AnswerForm, Diagnosis, Given, GivenValue, NumbersForm, SplitMix64, Tolerance,
};
use super::{Task, first, small_vector};
use crate::view::{Camera, DepthRange, Projection};
use glam::{DMat4, DVec3, DVec4};

/// Directions to look in, unnormalised: along the ground axes, the ground's
/// diagonals, and 45° down. None is vertical, so up = z always works.
const DIRECTIONS: [[f64; 3]; 12] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, -1.0, 0.0],
    [1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, -1.0, -1.0],
];

/// Right when `answer`'s numbers are the expected ones; else the first
/// mistake, in [`Diagnosis`]'s order, whose numbers they are.
fn judged(task: &dyn Task, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
    let a = answer.numbers();
    if tolerance.numbers(a, task.expected().numbers()) {
        return Ok(());
    }
    Err(first(task.mistakes().into_iter().map(|(diagnosis, m)| {
        (tolerance.numbers(a, m.numbers()), diagnosis)
    })))
}

/// 16 numbers row by row.
fn rows4(m: &DMat4) -> Vec<f64> {
    (0..4).flat_map(|r| m.row(r).to_array()).collect()
}

/// A camera looking down +z, as glm's `lookAtLH`: `s = up × f`, `u = f × s`,
/// rows s, u, f, and the translation `−(s, u, f) · eye`.
fn look_at_left_handed(eye: DVec3, target: DVec3, up: DVec3) -> DMat4 {
    let f = (target - eye).normalize_or_zero();
    let s = up.cross(f).normalize_or_zero();
    let u = f.cross(s);
    let row = |v: DVec3| DVec4::new(v.x, v.y, v.z, -v.dot(eye));
    DMat4::from_cols(row(s), row(u), row(f), DVec4::W).transpose()
}

/// `view-matrix-of`: the view matrix of a camera given by eye, target and
/// an up that need not be orthogonal to the view.
pub(crate) struct ViewMatrixOf {
    eye: DVec3,
    target: DVec3,
    up: DVec3,
}

impl ViewMatrixOf {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let eye = small_vector(rng, -3, 3);
        let direction = DVec3::from_array(rng.pick(&DIRECTIONS));
        let target = eye + direction * f64::from(rng.int(1, 3));
        // Up along z, or tilted toward the view: only its part across the
        // view counts.
        let up = match rng.below(3) {
            0 => DVec3::Z,
            1 => DVec3::Z * 2.0,
            _ => DVec3::Z + direction,
        };
        Self { eye, target, up }
    }

    fn camera(&self) -> Option<Camera> {
        Camera::new(self.eye, self.target, self.up).ok()
    }
}

impl Task for ViewMatrixOf {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("eye", GivenValue::Vector(self.eye)),
            Given::new("target", GivenValue::Vector(self.target)),
            Given::new("up", GivenValue::Vector(self.up)),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Matrix4)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(rows4(
            &self
                .camera()
                .map_or(DMat4::IDENTITY, |c| c.view_from_world()),
        ))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        judged(self, answer, tolerance)
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let world_from_view = self
            .camera()
            .map_or(DMat4::IDENTITY, |c| c.world_from_view());
        vec![
            (
                Diagnosis::CameraMatrix,
                Answer::Numbers(rows4(&world_from_view)),
            ),
            (
                Diagnosis::Forward,
                Answer::Numbers(rows4(&look_at_left_handed(self.eye, self.target, self.up))),
            ),
        ]
    }

    fn well_posed(&self) -> bool {
        self.camera().is_some()
    }
}

/// A perspective's numbers as drawn: fields of view whose half has an
/// exact tangent to work with by hand (tan 30°, 45°, 60°).
#[derive(Clone, Copy)]
struct Perspective {
    fovy_deg: f64,
    aspect: f64,
    near: f64,
    far: f64,
    depth: DepthRange,
}

impl Perspective {
    fn draw(rng: &mut SplitMix64) -> Self {
        let near = rng.pick(&[0.5, 1.0, 2.0]);
        Self {
            fovy_deg: rng.pick(&[60.0, 90.0, 90.0, 120.0]),
            // The view lesson's own, 800 × 600 pixels: its solution shows there.
            aspect: 4.0 / 3.0,
            near,
            far: near + rng.pick(&[2.0, 3.0, 4.0, 8.0]),
            depth: if rng.coin() {
                DepthRange::NegativeOneToOne
            } else {
                DepthRange::ZeroToOne
            },
        }
    }

    fn projection(&self) -> Projection {
        Projection::Perspective {
            fovy_rad: self.fovy_deg.to_radians(),
            aspect: self.aspect,
            near: self.near,
            far: self.far,
        }
    }

    /// The matrix in `depth`; right-handed (the camera looks down −z) or,
    /// for the `forward` mistake, left-handed as glm's `perspectiveLH`,
    /// whose third column is the right-handed one's negated.
    fn matrix(&self, depth: DepthRange, right_handed: bool) -> DMat4 {
        let m = self
            .projection()
            .clip_from_view(depth)
            .unwrap_or(DMat4::IDENTITY);
        if right_handed {
            m
        } else {
            m * DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 1.0))
        }
    }

    /// `p`'s clip coordinates through `m`.
    fn clip(m: &DMat4, p: DVec3) -> DVec4 {
        *m * p.extend(1.0)
    }

    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("fovy", GivenValue::Number(self.fovy_deg)),
            Given::new("aspect", GivenValue::Number(self.aspect)),
            Given::new("near", GivenValue::Number(self.near)),
            Given::new("far", GivenValue::Number(self.far)),
            Given::new("depth", GivenValue::Depth(self.depth)),
        ]
    }
}

/// Clip x, y, z, w and NDC x, y, z of `clip`, or the clip coordinates
/// twice over where `divide` is off (the `no_divide` mistake).
fn clip_and_ndc(clip: DVec4, divide: bool) -> Vec<f64> {
    let ndc = if divide {
        clip.truncate() / clip.w
    } else {
        clip.truncate()
    };
    vec![clip.x, clip.y, clip.z, clip.w, ndc.x, ndc.y, ndc.z]
}

/// `project-point`: a point's clip and NDC coordinates, given in the
/// camera's own space.
pub(crate) struct ProjectPoint {
    perspective: Perspective,
    /// The point in eye coordinates: in front of the eye, z < 0.
    point: DVec3,
}

impl ProjectPoint {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let perspective = Perspective::draw(rng);
        // A whole distance between the planes, and a point off the axis.
        let low = perspective.near.ceil() as i32;
        let high = perspective.far.floor() as i32;
        let distance = f64::from(rng.int(low.max(1), high.max(1)));
        let point = DVec3::new(
            f64::from(rng.int(-2, 2)),
            f64::from(rng.int(-2, 2)),
            -distance,
        );
        Self { perspective, point }
    }

    fn answer(&self, depth: DepthRange, right_handed: bool, divide: bool) -> Answer {
        let m = self.perspective.matrix(depth, right_handed);
        Answer::Numbers(clip_and_ndc(Perspective::clip(&m, self.point), divide))
    }
}

impl Task for ProjectPoint {
    fn given(&self) -> Vec<Given> {
        let mut given = self.perspective.given();
        given.push(Given::new("p", GivenValue::Vector(self.point)));
        given
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::ClipNdc)
    }

    fn expected(&self) -> Answer {
        self.answer(self.perspective.depth, true, true)
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        judged(self, answer, tolerance)
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let depth = self.perspective.depth;
        vec![
            (Diagnosis::NoDivide, self.answer(depth, true, false)),
            (
                Diagnosis::DepthRange { asked: depth },
                self.answer(depth.other(), true, true),
            ),
            (Diagnosis::Forward, self.answer(depth, false, true)),
        ]
    }

    fn well_posed(&self) -> bool {
        // In front of the eye and between the planes.
        let d = -self.point.z;
        d >= self.perspective.near && d <= self.perspective.far
    }
}

/// `ndc-depth`: the NDC depth of a point at eye depth z, in one range.
pub(crate) struct NdcDepth {
    perspective: Perspective,
    /// The point's eye-space z: in front of the eye, z < 0.
    z: f64,
}

impl NdcDepth {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let near = rng.pick(&[0.1, 0.5, 1.0, 2.0]);
        let far = rng.pick(&[10.0, 20.0, 50.0, 100.0]);
        let distance = rng.pick(&[1.0, 2.0, 3.0, 4.0, 5.0, 8.0]);
        Self {
            perspective: Perspective {
                // The field of view and aspect do not touch depth.
                fovy_deg: 90.0,
                aspect: 1.0,
                near,
                far,
                depth: if rng.coin() {
                    DepthRange::NegativeOneToOne
                } else {
                    DepthRange::ZeroToOne
                },
            },
            z: -distance,
        }
    }

    fn depth(&self, depth: DepthRange, right_handed: bool, divide: bool) -> Answer {
        let m = self.perspective.matrix(depth, right_handed);
        let clip = Perspective::clip(&m, DVec3::new(0.0, 0.0, self.z));
        Answer::Numbers(vec![if divide { clip.z / clip.w } else { clip.z }])
    }
}

impl Task for NdcDepth {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("near", GivenValue::Number(self.perspective.near)),
            Given::new("far", GivenValue::Number(self.perspective.far)),
            Given::new("depth", GivenValue::Depth(self.perspective.depth)),
            Given::new("z", GivenValue::Number(self.z)),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Scalar)
    }

    fn expected(&self) -> Answer {
        self.depth(self.perspective.depth, true, true)
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        judged(self, answer, tolerance)
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let depth = self.perspective.depth;
        vec![
            (Diagnosis::NoDivide, self.depth(depth, true, false)),
            (
                Diagnosis::DepthRange { asked: depth },
                self.depth(depth.other(), true, true),
            ),
            (Diagnosis::Forward, self.depth(depth, false, true)),
        ]
    }

    fn well_posed(&self) -> bool {
        let d = -self.z;
        d > self.perspective.near && d < self.perspective.far
    }
}
