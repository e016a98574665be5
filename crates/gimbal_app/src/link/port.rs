//! Where a running app's link goes, and where new links come from: the
//! page's address bar, the page an embed sits in, or nowhere (the desktop
//! app and the tests, which read [`crate::GimbalApp::link`]).

use crate::frame::probe::FrameProbe;
use crate::link::fragment::{LinkIssue, state_from_fragment};
use crate::link::state::State;

/// A link handed to a running app from outside it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Incoming {
    /// Open it as a fresh page opens a link: the good keys apply, the bad
    /// ones are reported (a link pasted into the address bar).
    Open(String),
    /// Apply it whole: it was checked ([`check_whole`]) and is sound.
    Set(String),
    /// A state that was refused as a whole (from `set` or a message): the
    /// view stays as it is, and the embed shows why.
    Refused(Vec<LinkIssue>),
}

impl Incoming {
    /// `Set(state)` when every key of `state` is sound, else `Refused` with
    /// what is wrong: a state from a script or a message applies entirely
    /// or not at all, so that a typo never leaves half a change.
    #[must_use]
    pub fn checked(state: &str) -> Self {
        match check_whole(state) {
            Ok(()) => Self::Set(state.to_owned()),
            Err(issues) => Self::Refused(issues),
        }
    }
}

/// `Ok` when every key of `state` can be applied; else each problem, as a
/// link's banner names them.
///
/// # Errors
/// The issues of the keys that cannot be applied.
pub fn check_whole(state: &str) -> Result<(), Vec<LinkIssue>> {
    let (_, issues) = state_from_fragment(&State::default(), state);
    if issues.is_empty() {
        Ok(())
    } else {
        Err(issues)
    }
}

/// What the app asks of the place it runs in.
pub trait LinkPort {
    /// A link that arrived since the last frame, once.
    fn take_incoming(&mut self) -> Option<Incoming>;

    /// The view changed: this is its link now.
    fn publish(&mut self, link: &str);

    /// Whether the view can be seen. One that cannot draws no animation
    /// frames (an embed scrolled out of view).
    fn on_screen(&self) -> bool {
        true
    }

    /// How much larger the view is seen than it is laid out: the CSS zoom
    /// and transforms of the page around an embed (a reveal.js slide
    /// scaled to its window). The view draws that much larger in points,
    /// so that it is sharp and the pointer lands where it is seen.
    fn visual_scale(&self) -> f32 {
        1.0
    }

    /// A picture the page asked for (an embed's `saveImage`), once.
    fn take_image_request(&mut self) -> Option<crate::share::export::ImageRequest> {
        None
    }

    /// Where the still of the settled views that the page keeps for print
    /// goes, and its size in pixels, if the page keeps one.
    #[cfg(target_arch = "wasm32")]
    fn stills(&self) -> Option<(crate::web::still::StillSlot, [u32; 2])> {
        None
    }

    /// An exercise's answer was judged (an embed tells its host page).
    fn answered(&mut self, event: &crate::exercises::AnswerEvent) {
        let _ = event;
    }

    /// A frame was drawn (the web page publishes the probe for its tests).
    fn drawn(&mut self, probe: &mut FrameProbe) {
        let _ = probe;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sound_state_is_set_whole() {
        assert_eq!(
            Incoming::checked("lesson=euler&rotation=euler:ZYX:10,20,30"),
            Incoming::Set("lesson=euler&rotation=euler:ZYX:10,20,30".into())
        );
    }

    #[test]
    fn one_bad_key_refuses_the_whole_state() {
        let Incoming::Refused(issues) = Incoming::checked("lesson=euler&decimals=99") else {
            panic!("a bad key must refuse the state");
        };
        assert_eq!(issues.len(), 1);
        assert_eq!(issues[0].key, "decimals");
    }
}
