//! What an exercise adds to the lesson's views: its picture (an object
//! placed by T · R or R · T, a method's path as ghosts at even steps of t,
//! the ghost to cover) and, after a Check, the right answer in green
//! beside the student's in orange, so that the mistake shows.

use super::Session;
use crate::lessons::View;
use crate::link::state::State;
use gimbal_math::exercise::{AnswerForm, NumbersForm, Picture};
use gimbal_math::interpolate::{Endpoint, matrix};
use gimbal_render::{Ghost, ScenePoint};
use glam::{DMat4, DVec3};

/// The right answer's tint.
const RIGHT: [f32; 4] = [0.20, 0.80, 0.35, 0.40];
/// The student's answer's tint.
const ANSWERED: [f32; 4] = [1.00, 0.55, 0.10, 0.50];
/// A picture's ghosts: a neutral grey-blue, so that they read as given.
const GIVEN: [f32; 4] = [0.55, 0.65, 0.95, 0.35];

/// Steps of t along a drawn path.
const PATH_STEPS: usize = 8;

fn ghost(world_from_object: DMat4, tint: [f32; 4]) -> Ghost {
    Ghost {
        world_from_object,
        tint,
    }
}

fn point(position_world: DVec3, color: [f32; 4]) -> ScenePoint {
    ScenePoint {
        position_world,
        color: [color[0], color[1], color[2], 1.0],
        radius: 0.09,
    }
}

/// Adds the open exercise's picture and, after a Check, the right and the
/// given answer to the first view. A path replaces the lesson's own paths,
/// which would name the method.
pub fn decorate(views: &mut Vec<View>, _state: &State, session: &Session) {
    let Some(exercise) = session.exercise() else {
        return;
    };
    let picture = exercise.picture();
    if let Some(Picture::Path { .. }) = picture {
        views.truncate(1);
    }
    let Some(view) = views.first_mut() else {
        return;
    };
    let scene = &mut view.scene;
    match picture {
        Some(Picture::Placed(m)) => scene.ghosts.push(ghost(m, GIVEN)),
        Some(Picture::Path { method, from, to }) => {
            scene.ghosts.clear();
            scene.moving_ghosts.clear();
            scene.trails.clear();
            view.labels.clear();
            view.caption = None;
            let (a, b): (Endpoint, Endpoint) = (from.into(), to.into());
            scene.world_from_object = DMat4::from_mat3(from.matrix());
            for step in 1..=PATH_STEPS {
                let t = step as f64 / PATH_STEPS as f64;
                scene
                    .ghosts
                    .push(ghost(DMat4::from_mat3(matrix(method, &a, &b, t)), GIVEN));
            }
        }
        Some(Picture::Target(target)) => {
            scene
                .ghosts
                .push(ghost(DMat4::from_mat3(target.matrix()), GIVEN));
        }
        None => {}
    }
    let Some(verdict) = session.verdict() else {
        return;
    };
    if let (Some(target), Some(answer)) = (exercise.target(), verdict.answer_rotation) {
        scene
            .moving_ghosts
            .push(ghost(DMat4::from_mat3(target.matrix()), RIGHT));
        if !verdict.correct {
            scene
                .moving_ghosts
                .push(ghost(DMat4::from_mat3(answer.matrix()), ANSWERED));
        }
    }
    if exercise.form() == AnswerForm::Numbers(NumbersForm::Vector)
        && let Some(super::Feedback::Judged { answer, .. }) = &session.feedback
    {
        let numbers: Vec<f64> = answer.split(',').filter_map(|x| x.parse().ok()).collect();
        let expected = exercise.expected();
        let right = expected.numbers();
        if let ([x, y, z], [rx, ry, rz]) = (&numbers[..], right) {
            scene.points.push(point(DVec3::new(*rx, *ry, *rz), RIGHT));
            if !verdict.correct {
                scene.points.push(point(DVec3::new(*x, *y, *z), ANSWERED));
            }
        }
    }
}
