//! Links: a fragment opened, a state set from a script or a message, a
//! scene file.

use crate::text;
use gimbal_app::link::fragment::{state_from_fragment, to_fragment};
use gimbal_app::link::port::Incoming;
use gimbal_app::link::scene_file;
use gimbal_app::link::state::State;

/// Asserts that `link`, which Gimbal wrote, opens without an issue and
/// writes itself again: a shared view always reopens as it was.
pub(crate) fn reopens(link: &str, from: &str) {
    let (state, issues) = state_from_fragment(&State::default(), link);
    assert!(
        issues.is_empty(),
        "{from:?} gave the link {link:?}, which reopens with {issues:?}"
    );
    let again = to_fragment(&state);
    assert_eq!(
        again, link,
        "{from:?} gave the link {link:?}, written again as {again:?}"
    );
}

/// Any fragment opens: good keys apply, bad ones are reported; the view it
/// gives has a link that reopens as written.
pub fn fragment(data: &[u8]) {
    let text = text(data);
    let (state, _issues) = state_from_fragment(&State::default(), &text);
    reopens(&to_fragment(&state), &text);
}

/// A state set whole is applied whole, with no issue, or refused whole.
pub fn embed_set(data: &[u8]) {
    let text = text(data);
    match Incoming::checked(&text) {
        Incoming::Set(state) => {
            let (opened, issues) = state_from_fragment(&State::default(), &state);
            assert!(issues.is_empty(), "{text:?} was set, with {issues:?}");
            reopens(&to_fragment(&opened), &text);
        }
        Incoming::Refused(issues) => {
            assert!(!issues.is_empty(), "{text:?} was refused for no reason");
        }
        Incoming::Open(_) => unreachable!("checked() never opens"),
    }
}

/// A scene file opens as its link would, or is refused with a reason; the
/// scene Gimbal saves of what it opened opens again as it was.
pub fn scene_file(data: &[u8]) {
    let text = text(data);
    if let Ok((state, _issues)) = scene_file::open(&State::default(), &text) {
        let saved = scene_file::to_json(&state);
        let reopened = scene_file::open(&State::default(), &saved);
        let Ok((again, issues)) = reopened else {
            panic!("{text:?} opened, but its saved scene {saved:?} did not");
        };
        assert!(
            issues.is_empty(),
            "the saved scene {saved:?} reopens with {issues:?}"
        );
        assert_eq!(to_fragment(&again), to_fragment(&state), "{text:?}");
    }
}

/// Any keys on the view lesson: the link reopens as written, and whatever
/// camera and projection it names, its views draw only finite numbers (a
/// degenerate camera draws no frustum; a point at w ≤ 0 has no NDC).
pub fn view_lesson(data: &[u8]) {
    let text = format!("lesson=view&{}", text(data));
    let (state, _issues) = state_from_fragment(&State::default(), &text);
    reopens(&to_fragment(&state), &text);
    let lesson = gimbal_app::lessons::by_id("view");
    for view in lesson.views(&state, &gimbal_app::lessons::Live::default(), false) {
        let scene = &view.scene;
        let finite = |p: gimbal_math::DVec3| p.is_finite();
        assert!(scene.world_from_object.is_finite(), "{text:?}: {}", view.id);
        assert!(
            scene.points.iter().all(|p| finite(p.position_world)),
            "{text:?}"
        );
        assert!(
            scene
                .arrows
                .iter()
                .all(|a| finite(a.tail_world) && finite(a.vector_world)),
            "{text:?}"
        );
        assert!(
            scene
                .trails
                .iter()
                .all(|t| t.points_world.iter().all(|p| finite(*p))),
            "{text:?}"
        );
        assert!(
            scene.planes.iter().all(|p| p.world_from_plane.is_finite()),
            "{text:?}"
        );
        assert!(
            view.labels.iter().all(|l| finite(l.position_world)),
            "{text:?}"
        );
        let _ = lesson.view_notes(&state, view.id);
    }
}
