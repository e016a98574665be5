//! The lesson's two views: the world with the camera, its frustum and the
//! traced point's ray; and the scene as the projection sees it, NDC, where
//! the frustum is a box and the object is squashed toward the far plane.

use super::{Setup, world_from_object};
use crate::lessons::{Label, View, axis_color, base_scene, label};
use crate::link::state::State;
use crate::words::{fill, tr};
use gimbal_math::view::frustum_corners;
use gimbal_render::{SceneArrow, ScenePlane, ScenePoint, Trail};
use glam::{DMat4, DVec3, DVec4};

/// The world view's id (its handle is the eye).
pub const WORLD_VIEW: &str = "view-world";
/// The NDC view's id.
pub const NDC_VIEW: &str = "view-ndc";

/// The frustum's edges and the NDC box's.
const FRUSTUM_COLOR: [f32; 4] = [0.25, 0.70, 0.90, 1.0];
/// The near plane's fill, and the far plane's.
const NEAR_FILL: [f32; 4] = [0.25, 0.70, 0.90, 0.22];
const FAR_FILL: [f32; 4] = [0.55, 0.40, 0.90, 0.16];
/// The traced point inside the view volume, and outside it.
const POINT_INSIDE: [f32; 4] = [0.95, 0.55, 0.10, 1.0];
const POINT_OUTSIDE: [f32; 4] = [0.55, 0.55, 0.58, 1.0];
/// The eye, which is the world view's handle.
const EYE_COLOR: [f32; 4] = [0.92, 0.92, 0.95, 1.0];
/// The eye's and the target's names on a light background.
const NAME_ON_LIGHT: [f32; 4] = [0.25, 0.25, 0.30, 1.0];
/// Edges' radius, world units.
const EDGE_RADIUS: f64 = 0.012;
/// How long the camera's own axes are drawn.
const CAMERA_AXIS_LENGTH: f64 = 0.6;
/// A projected segment further out than this (NDC units) is not drawn: it
/// runs toward the eye's plane, where the divide by w blows up.
const NDC_DRAW_LIMIT: f64 = 6.0;

/// The twelve edges of a box given by its corners, near face first, each
/// face counter-clockwise (as [`frustum_corners`] gives them).
fn edges(corners: &[DVec3; 8]) -> Vec<[DVec3; 2]> {
    let mut edges = Vec::with_capacity(12);
    for i in 0..4 {
        let j = (i + 1) % 4;
        edges.push([corners[i], corners[j]]);
        edges.push([corners[i + 4], corners[j + 4]]);
        edges.push([corners[i], corners[i + 4]]);
    }
    edges
}

/// A quad through four corners as a translucent plane: the unit square
/// `[−1, 1]²` mapped onto the parallelogram of the first three.
fn face(corners: [DVec3; 4], color: [f32; 4]) -> ScenePlane {
    let centre = (corners[0] + corners[2]) * 0.5;
    let half_x = (corners[1] - corners[0]) * 0.5;
    let half_y = (corners[3] - corners[0]) * 0.5;
    let normal = half_x.cross(half_y).try_normalize().unwrap_or(DVec3::Z) * 0.01;
    ScenePlane {
        world_from_plane: DMat4::from_cols(
            half_x.extend(0.0),
            half_y.extend(0.0),
            normal.extend(0.0),
            centre.extend(1.0),
        ),
        color,
    }
}

fn edge_trails(corners: &[DVec3; 8]) -> Vec<Trail> {
    edges(corners)
        .into_iter()
        .map(|[a, b]| Trail {
            points_world: vec![a, b],
            color: FRUSTUM_COLOR,
            radius: EDGE_RADIUS,
        })
        .collect()
}

fn near_and_far(corners: &[DVec3; 8]) -> [ScenePlane; 2] {
    [
        face([corners[0], corners[1], corners[2], corners[3]], NEAR_FILL),
        face([corners[4], corners[5], corners[6], corners[7]], FAR_FILL),
    ]
}

/// The traced point in the world.
fn traced_world(state: &State) -> DVec3 {
    world_from_object(state).transform_point3(DVec3::from_array(state.lessons.view.point))
}

/// The world: grid, axes, the object, the camera with its axes s, u, −f,
/// the frustum with its near and far planes, and the traced point with the
/// ray from the eye through it.
#[must_use]
pub fn world_view(state: &State, dark_mode: bool) -> View {
    let t = tr();
    let s = &state.lessons.view;
    let mut scene = base_scene(state, world_from_object(state), dark_mode);
    scene.show_object_basis = false;
    let mut labels = Vec::new();
    let eye = DVec3::from_array(s.eye);
    let target = DVec3::from_array(s.target);
    let point = traced_world(state);
    scene.points.push(ScenePoint {
        position_world: eye,
        color: EYE_COLOR,
        radius: 0.08,
    });
    // Labels of the eye and the target in the theme's text colour: the
    // eye's own near-white would vanish on a light background.
    let name_color = if dark_mode { EYE_COLOR } else { NAME_ON_LIGHT };
    labels.push(label(eye - DVec3::Z * 0.3, t.viewing_eye_label, name_color));
    scene.points.push(ScenePoint {
        position_world: target,
        color: EYE_COLOR,
        radius: 0.04,
    });
    // Below the target, clear of an object centred on it.
    labels.push(label(
        target - DVec3::Z * 0.85,
        t.viewing_target_label,
        name_color,
    ));
    let setup = Setup::of(s).ok();
    let inside = setup.is_some_and(|setup| setup.trace(point).inside);
    if let Some(setup) = setup {
        let [right, up, forward] = setup.camera.basis();
        for (i, (axis, name)) in [(right, "s"), (up, "u"), (-forward, "−f")]
            .into_iter()
            .enumerate()
        {
            let color = gimbal_render::gizmo::AXIS_COLORS[i];
            scene.arrows.push(SceneArrow {
                tail_world: eye,
                vector_world: axis * CAMERA_AXIS_LENGTH,
                color,
                thin: true,
            });
            labels.push(label(eye + axis * (CAMERA_AXIS_LENGTH + 0.15), name, color));
        }
        if let Some(corners) = frustum_corners(&setup.view, &setup.clip_from_view, setup.depth) {
            scene.trails.extend(edge_trails(&corners));
            scene.planes.extend(near_and_far(&corners));
        }
        // The ray from the eye through the point (for an orthographic
        // projection, along the view direction).
        let from = match setup.projection {
            gimbal_math::view::Projection::Perspective { .. } => eye,
            gimbal_math::view::Projection::Orthographic { .. } => {
                point - forward * (point - eye).dot(forward)
            }
        };
        scene.trails.push(Trail {
            points_world: vec![from, point],
            color: point_color(inside),
            radius: EDGE_RADIUS * 0.7,
        });
    }
    scene.points.push(ScenePoint {
        position_world: point,
        color: point_color(inside),
        radius: 0.06,
    });
    labels.push(label(
        point + DVec3::Z * 0.2,
        t.viewing_point_label,
        point_color(inside),
    ));
    View {
        id: WORLD_VIEW,
        caption: Some(t.viewing_world_caption.to_owned()),
        scene,
        labels,
        handle: Some(eye),
    }
}

fn point_color(inside: bool) -> [f32; 4] {
    if inside { POINT_INSIDE } else { POINT_OUTSIDE }
}

/// NDC as the lab draws it: NDC's x to the lab's x, its y (up) to the
/// lab's z (up), its z (depth, into the screen) to the lab's y. NDC is
/// left-handed, so this is a mirror; with the projection's own mirror
/// (its −z) the object keeps its handedness.
#[must_use]
pub fn lab_from_ndc() -> DMat4 {
    DMat4::from_cols(DVec4::X, DVec4::Z, DVec4::Y, DVec4::W)
}

/// `(P · V)` applied to a world point, divided by w; none at or behind the
/// eye's plane (w ≤ 0) or beyond the draw limit.
fn to_ndc(clip_from_world: &DMat4, p: DVec3) -> Option<DVec3> {
    let clip = *clip_from_world * p.extend(1.0);
    let ndc = (clip.w > 0.0).then(|| clip.truncate() / clip.w)?;
    (ndc.abs().max_element() <= NDC_DRAW_LIMIT).then_some(ndc)
}

/// Whether every corner of the object's box lands in front of the eye and
/// within the draw limit: then the whole object can be drawn in NDC.
fn object_fits(clip_from_world: &DMat4, world_from_object: &DMat4) -> bool {
    let [hx, hy, hz] = gimbal_render::figure::HALF_EXTENTS;
    (0..8).all(|i| {
        let corner = DVec3::new(
            if i & 1 == 0 { -hx } else { hx },
            if i & 2 == 0 { -hy } else { hy },
            if i & 4 == 0 { -hz } else { hz },
        );
        to_ndc(clip_from_world, world_from_object.transform_point3(corner)).is_some()
    })
}

/// NDC: the view volume as the box x, y ∈ [−1, 1], z from the near value
/// of the range to 1; the object and the world's axes as the projection
/// maps them (divided by w), and the traced point.
#[must_use]
pub fn ndc_view(state: &State, dark_mode: bool) -> View {
    let t = tr();
    let s = &state.lessons.view;
    let lab = lab_from_ndc();
    let mut scene = base_scene(state, DMat4::IDENTITY, dark_mode);
    scene.show_grid = false;
    scene.show_world_axes = false;
    scene.show_object_basis = false;
    scene.show_object = false;
    let mut labels = Vec::new();
    let low = s.depth.range().near_ndc();
    let corners: [DVec3; 8] = std::array::from_fn(|i| {
        let z = if i < 4 { low } else { 1.0 };
        let (x, y) = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)][i % 4];
        lab.transform_point3(DVec3::new(x, y, z))
    });
    scene.trails.extend(edge_trails(&corners));
    scene.planes.extend(near_and_far(&corners));
    // NDC's own axes from its origin.
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        let axis = lab.col(i).truncate();
        let color = gimbal_render::gizmo::AXIS_COLORS[i];
        scene.arrows.push(SceneArrow {
            tail_world: DVec3::ZERO,
            vector_world: axis * 1.35,
            color,
            thin: true,
        });
        labels.push(Label {
            position_world: axis * 1.5,
            text: format!("{name}{}", t.viewing_ndc_suffix),
            color: axis_color(i),
            topmost_of: Vec::new(),
        });
    }
    // The corners are whole numbers: written without decimals.
    let corner_text = |p: DVec3| {
        let parts: Vec<String> = p
            .to_array()
            .iter()
            .map(|&x| crate::words::numbers::fixed(x, 0))
            .collect();
        format!("({})", parts.join(crate::words::numbers::separator()))
    };
    let gray = egui::Color32::GRAY;
    for (corner, ndc) in [
        (corners[0], DVec3::new(-1.0, -1.0, low)),
        (corners[6], DVec3::ONE),
    ] {
        labels.push(Label {
            position_world: corner,
            text: corner_text(ndc),
            color: gray,
            topmost_of: Vec::new(),
        });
    }
    if let Ok(setup) = Setup::of(s) {
        let clip_from_world = setup.clip_from_world();
        let object = world_from_object(state);
        if object_fits(&clip_from_world, &object) {
            // The projective matrix itself: the vertex shader divides by w.
            scene.world_from_object = lab * clip_from_world * object;
            scene.show_object = true;
        }
        // The world's axes, as the projection maps them: straight lines
        // stay straight, so an arrow between two mapped points is exact.
        for i in 0..3 {
            let tip = [DVec3::X, DVec3::Y, DVec3::Z][i] * 1.5;
            if let (Some(a), Some(b)) = (
                to_ndc(&clip_from_world, DVec3::ZERO),
                to_ndc(&clip_from_world, tip),
            ) {
                let mut color = gimbal_render::gizmo::AXIS_COLORS[i];
                color[3] = 0.8;
                scene.arrows.push(SceneArrow {
                    tail_world: lab.transform_point3(a),
                    vector_world: lab.transform_vector3(b - a),
                    color,
                    thin: true,
                });
            }
        }
        let traced = setup.trace(traced_world(state));
        if let Some(ndc) = traced
            .ndc
            .filter(|n| n.abs().max_element() <= NDC_DRAW_LIMIT)
        {
            let at = lab.transform_point3(ndc);
            let color = point_color(traced.inside);
            scene.points.push(ScenePoint {
                position_world: at,
                color,
                radius: 0.06,
            });
            labels.push(label(at + DVec3::Z * 0.2, t.viewing_point_label, color));
        }
    }
    View {
        id: NDC_VIEW,
        caption: Some(fill(t.viewing_ndc_caption, &[s.depth.range().interval()])),
        scene,
        labels,
        handle: None,
    }
}

/// What a view shows that its scene does not say, for screen readers.
#[must_use]
pub fn notes(state: &State, view_id: &str) -> Vec<String> {
    let t = tr();
    let s = &state.lessons.view;
    let Ok(setup) = Setup::of(s) else {
        return vec![t.viewing_no_camera.to_owned()];
    };
    let traced = setup.trace(traced_world(state));
    let mut notes = Vec::new();
    match view_id {
        WORLD_VIEW => {
            notes.push(fill(
                t.viewing_note_camera,
                &[&state.tuple(&s.eye), &state.tuple(&s.target)],
            ));
        }
        _ => {
            if !object_fits(&setup.clip_from_world(), &world_from_object(state)) {
                notes.push(t.viewing_object_behind.to_owned());
            }
            if let Some(ndc) = traced.ndc {
                notes.push(fill(t.viewing_note_ndc, &[&state.tuple(&ndc.to_array())]));
            }
        }
    }
    notes.push(super::panel::verdict(state, &traced));
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ndc_box_and_the_frustum_have_twelve_edges_each() {
        let state = State::default();
        let world = world_view(&state, true);
        let ndc = ndc_view(&state, true);
        // Twelve edges and the ray; two faces each.
        assert_eq!(world.scene.trails.len(), 13);
        assert_eq!(ndc.scene.trails.len(), 12);
        assert_eq!(world.scene.planes.len(), 2);
        assert_eq!(ndc.scene.planes.len(), 2);
        assert_eq!(
            world.handle,
            Some(DVec3::from_array(state.lessons.view.eye))
        );
    }

    #[test]
    fn the_object_in_ndc_is_the_projection_of_the_object_in_the_world() {
        let state = State::default();
        let view = ndc_view(&state, true);
        assert!(view.scene.show_object, "the default object lies in front");
        let setup = Setup::of(&state.lessons.view).expect("valid");
        // A vertex of the F through the drawn matrix (with the divide by
        // w, as the shader does) lands where the trace puts it.
        let corner = DVec3::new(0.4, -0.1, 0.6);
        let drawn = view.scene.world_from_object * corner.extend(1.0);
        let drawn = drawn.truncate() / drawn.w;
        let traced = setup
            .trace(world_from_object(&state).transform_point3(corner))
            .ndc
            .expect("in front");
        assert!((drawn - lab_from_ndc().transform_point3(traced)).length() < 1e-12);
    }

    #[test]
    fn an_object_reaching_behind_the_eye_is_not_drawn_in_ndc() {
        let mut state = State::default();
        // The eye inside the F.
        state.lessons.view.eye = [0.0, 0.0, 0.3];
        state.lessons.view.target = [0.0, 3.0, 0.3];
        let view = ndc_view(&state, true);
        assert!(!view.scene.show_object);
        assert!(
            notes(&state, NDC_VIEW)
                .iter()
                .any(|n| n == tr().viewing_object_behind)
        );
    }
}
