//! "Show solution": the answer put into the lesson's own controls, so that
//! its panel works it out step by step (the Euler lesson's formulas with
//! the angles, the affine lesson's stack factor by factor, the quaternion
//! lesson's product of q₁ and q₂).

use crate::lessons::affine::stack::Entry;
use crate::link::current_rotation::CurrentRotation;
use crate::link::state::State;
use gimbal_math::exercise::{Exercise, ExerciseId, GivenValue, Picture};
use gimbal_math::interpolate::Method;
use gimbal_math::spec::{RotationSpec, TransformFactor};

/// The given value named `name`.
fn given(exercise: &Exercise, name: &str) -> Option<GivenValue> {
    exercise
        .given()
        .into_iter()
        .find(|g| g.name == name)
        .map(|g| g.value)
}

fn rotation_spec(exercise: &Exercise, name: &str) -> Option<RotationSpec> {
    match given(exercise, name)? {
        GivenValue::Rotation(spec) => Some(spec),
        GivenValue::Matrix(m) => {
            let mut rows = [0.0; 9];
            rows.copy_from_slice(&gimbal_math::format::rows3(&m).concat());
            Some(RotationSpec::Matrix(rows))
        }
        _ => None,
    }
}

fn vector(exercise: &Exercise, name: &str) -> Option<[f64; 3]> {
    match given(exercise, name)? {
        GivenValue::Vector(v) => Some(v.to_array()),
        _ => None,
    }
}

/// Shows `spec` as the lesson's rotation, if it names one (a matrix that is
/// no rotation is shown with its diagnostics).
fn show(state: &mut State, spec: Option<RotationSpec>) {
    if let Some(rotation) = spec.and_then(|s| CurrentRotation::from_spec(s).ok()) {
        state.rotation = rotation;
    }
}

/// The rotation the exercise is about, as an `axis:` spec in degrees.
fn target_spec(exercise: &Exercise) -> Option<RotationSpec> {
    let axis_angle = exercise.target()?.axis_angle();
    Some(RotationSpec::AxisAngle {
        axis: axis_angle.axis,
        angle_deg: gimbal_math::exercise::tidy(axis_angle.angle_rad.to_degrees()),
    })
}

/// Puts the solution of `exercise` into the lesson's controls.
pub fn apply(state: &mut State, exercise: &Exercise) {
    let expected = exercise.expected();
    let numbers = expected.numbers();
    match exercise.id() {
        ExerciseId::AffineMatrix | ExerciseId::AffinePoint => {
            if let Some(GivenValue::Stack(stack)) = given(exercise, "stack") {
                let affine = &mut state.lessons.affine;
                affine.stack = stack.0.into_iter().map(Entry::on).collect();
                affine.shown_steps = None;
                if let Some(p) = vector(exercise, "p") {
                    affine.point = p;
                }
                if let Some(d) = vector(exercise, "d") {
                    affine.direction = d;
                }
            }
        }
        ExerciseId::AffineOrder => {
            if let (Some(GivenValue::Factor(t)), Some(GivenValue::Factor(r))) =
                (given(exercise, "T"), given(exercise, "R"))
            {
                let drawn = match exercise.picture() {
                    Some(Picture::Placed(m)) => m,
                    _ => glam::DMat4::IDENTITY,
                };
                let tr = [t, r];
                let product = |factors: &[TransformFactor]| {
                    gimbal_math::spec::TransformSpec(factors.to_vec())
                        .matrix()
                        .unwrap_or_default()
                };
                let order = if product(&tr).abs_diff_eq(drawn, 1e-9) {
                    tr
                } else {
                    [r, t]
                };
                let affine = &mut state.lessons.affine;
                affine.stack = order.into_iter().map(Entry::on).collect();
                affine.shown_steps = None;
                affine.compare = true;
            }
        }
        ExerciseId::MatrixOf | ExerciseId::RodriguesPoint | ExerciseId::RotvecOf => {
            show(state, rotation_spec(exercise, "rotation"));
            if let Some(p) = vector(exercise, "p") {
                state.lessons.rodrigues.point = p;
            }
        }
        ExerciseId::MatrixInverse
        | ExerciseId::AxisAngleOf
        | ExerciseId::QuatOf
        | ExerciseId::MatchGhost => {
            show(state, target_spec(exercise));
        }
        ExerciseId::MatrixIsRotation => show(state, rotation_spec(exercise, "matrix")),
        ExerciseId::EulerAngles | ExerciseId::EulerLock => {
            if let Some(GivenValue::Convention(sequence)) = given(exercise, "convention") {
                state.convention = sequence;
                let angles_deg = [numbers[0], numbers[1], numbers[2]];
                show(
                    state,
                    Some(RotationSpec::Euler {
                        sequence,
                        angles_deg,
                    }),
                );
            }
        }
        ExerciseId::QuatProduct => {
            show(state, rotation_spec(exercise, "q1"));
            if let Some(q2) = rotation_spec(exercise, "q2") {
                state.lessons.quat.second = q2;
                state.lessons.quat.both_orders = true;
            }
        }
        ExerciseId::QuatRotate => {
            show(state, rotation_spec(exercise, "rotation"));
            if let Some(v) = vector(exercise, "v") {
                state.lessons.quat.vector = v;
            }
        }
        ExerciseId::InterpSlerp | ExerciseId::InterpMethod => {
            let interp = &mut state.lessons.interp;
            if let (Some(from), Some(to)) = (
                rotation_spec(exercise, "from"),
                rotation_spec(exercise, "to"),
            ) {
                interp.from = from;
                interp.to = to;
            }
            if let Some(GivenValue::Number(t)) = given(exercise, "t") {
                interp.t = t;
            }
            interp.methods = match exercise.picture() {
                Some(Picture::Path { method, .. }) => vec![method],
                _ => vec![Method::Slerp],
            };
        }
        ExerciseId::ViewMatrixOf => {
            if let (Some(eye), Some(target), Some(up)) = (
                vector(exercise, "eye"),
                vector(exercise, "target"),
                vector(exercise, "up"),
            ) {
                let view = &mut state.lessons.view;
                (view.eye, view.target, view.up) = (eye, target, up);
            }
        }
        ExerciseId::ProjectPoint | ExerciseId::NdcDepth => view_projection(state, exercise),
    }
}

fn number(exercise: &Exercise, name: &str) -> Option<f64> {
    match given(exercise, name)? {
        GivenValue::Number(x) => Some(x),
        _ => None,
    }
}

/// The projection of `project-point` or `ndc-depth` in the view lesson,
/// and its point, given in the camera's space, traced: placed in the world
/// where the lesson's camera sees it at those eye coordinates.
fn view_projection(state: &mut State, exercise: &Exercise) {
    use crate::lessons::view::{Depth, Kind, Settings, Setup, world_from_object};
    let view = &mut state.lessons.view;
    view.kind = Kind::Perspective;
    if let Some(fovy) = number(exercise, "fovy") {
        view.fovy_deg = fovy;
    }
    if let (Some(near), Some(far)) = (number(exercise, "near"), number(exercise, "far")) {
        (view.near, view.far) = (near, far);
    }
    if let Some(GivenValue::Depth(depth)) = given(exercise, "depth") {
        view.depth = Depth::of(depth);
    }
    let eye_point = vector(exercise, "p")
        .map(glam::DVec3::from_array)
        .or_else(|| number(exercise, "z").map(|z| glam::DVec3::new(0.0, 0.0, z)));
    let camera = match Setup::of(view) {
        Ok(setup) => setup.camera,
        Err(_) => {
            let d = Settings::default();
            (view.eye, view.target, view.up) = (d.eye, d.target, d.up);
            match Setup::of(view) {
                Ok(setup) => setup.camera,
                Err(_) => return,
            }
        }
    };
    if let Some(p) = eye_point {
        let world = camera.world_from_view().transform_point3(p);
        let object = world_from_object(state).inverse().transform_point3(world);
        state.lessons.view.point = object.to_array();
    }
}
