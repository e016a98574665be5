//! Which arrangement of panels and viewport fits the screen: a phone in
//! portrait, a phone in landscape or a tablet, a laptop, a projector.

/// How much presentation mode enlarges everything but the 3D picture: egui's
/// 12.5-point body text becomes 25 pixels on a 1920 × 1080 projector.
pub const PRESENT_ZOOM: f32 = 2.0;

/// Presentation mode's zoom on a screen of `size` points at zoom 1:
/// [`PRESENT_ZOOM`] on a full-HD projector and larger, less on a smaller
/// one (a laptop, a tablet), so that it keeps at least 960 × 540 points
/// and the frame's layouts still fit; never below 1.
#[must_use]
pub fn present_zoom(size: egui::Vec2) -> f32 {
    (size.x / 960.0)
        .min(size.y / 540.0)
        .clamp(1.0, PRESENT_ZOOM)
}

/// The smallest touch target, in points (Apple's and Google's guidance).
pub const TOUCH_TARGET: f32 = 44.0;

/// An arrangement of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Portrait (phones, tablets upright): the viewport on top, half the
    /// screen, the controls scrolling below it.
    Stacked,
    /// Landscape but not wide (phones on their side, tablets, small
    /// windows, presenting):
    /// one side panel that folds away, the viewport beside it.
    Narrow,
    /// Laptops and up: the lesson on the left, the representations on the
    /// right, the viewport in the middle.
    Wide,
}

/// The narrowest screen (points) with two side panels: the widest lesson
/// rows (about 460 points: a point's parts beside their formulas) then fit
/// the lesson panel's 28 %, and the representations (about 350) their 22 %.
/// Narrower landscape screens, a 1280-point laptop among them, fold the
/// representations into the one panel, under the lesson.
pub const WIDE_FROM: f32 = 1680.0;

impl Layout {
    /// The layout for a screen of `size` points.
    #[must_use]
    pub fn of(size: egui::Vec2, presenting: bool) -> Self {
        if size.y > size.x && size.x < 900.0 {
            Self::Stacked
        } else if size.x < WIDE_FROM || presenting {
            Self::Narrow
        } else {
            Self::Wide
        }
    }

    /// For the browser tests.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Stacked => "stacked",
            Self::Narrow => "narrow",
            Self::Wide => "wide",
        }
    }

    /// Whether a screen of `size` points is used with fingers: phones and
    /// tablets in either orientation (a stacked layout, or no side longer
    /// than a tablet's), or any screen that has been touched. A projector
    /// in presentation mode is not, though it is as few points wide.
    #[must_use]
    pub fn is_touch(self, size: egui::Vec2, presenting: bool, touched: bool) -> bool {
        touched || self == Self::Stacked || (!presenting && size.x.max(size.y) < 1100.0)
    }

    /// Spacing for fingers (44-point targets) or for a mouse.
    pub fn apply_style(ctx: &egui::Context, touch: bool) {
        let target = if touch { TOUCH_TARGET } else { 18.0 };
        if ctx.global_style().spacing.interact_size.y != target {
            ctx.all_styles_mut(|style| {
                style.spacing.interact_size.y = target;
                style.spacing.button_padding = if touch {
                    egui::vec2(12.0, 10.0)
                } else {
                    egui::vec2(4.0, 1.0)
                };
            });
        }
    }

    /// A side panel's starting width for a screen `width` points wide:
    /// never more than [`Self::lesson_panel_max`].
    #[must_use]
    pub fn side_panel_width(self, width: f32, presenting: bool) -> f32 {
        let start = match self {
            Self::Wide => (width * 0.25).clamp(300.0, 380.0),
            // The widest lesson's rows (a stack factor, the symbolic matrix,
            // an elementary rotation beside its numbers) need about 430.
            _ => (width * 0.40).clamp(240.0, 440.0),
        };
        start.min(self.lesson_panel_max(width, presenting))
    }

    /// The most the lesson's panel may take of a screen `width` points
    /// wide, so that the views keep at least half of it whatever the panel
    /// holds (German's longer words, touch-sized rows): 28 % beside the
    /// representations, 45 % alone, and half when presenting, where the
    /// widest rows (a point's parts beside their formulas, about 450
    /// points) would not fit 45 % of the projector's 960.
    #[must_use]
    pub fn lesson_panel_max(self, width: f32, presenting: bool) -> f32 {
        match self {
            Self::Wide => width * 0.28,
            _ if presenting => width * 0.5,
            _ => width * 0.45,
        }
    }

    /// The most the representations' panel may take beside the lesson's
    /// (wide layout): the rest of half the screen.
    #[must_use]
    pub fn representations_panel_max(width: f32) -> f32 {
        width * 0.22
    }

    /// The controls' height below the viewport in the stacked layout, so
    /// that the viewport keeps half of a screen `height` tall whose bars
    /// end at `top`.
    #[must_use]
    pub fn stacked_controls_height(self, height: f32, top: f32) -> f32 {
        (height * 0.5 - top).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phones_tablets_laptops_and_projectors() {
        let of = |w, h| Layout::of(egui::vec2(w, h), false);
        assert_eq!(of(390.0, 844.0), Layout::Stacked, "phone, portrait");
        assert_eq!(of(844.0, 390.0), Layout::Narrow, "phone, landscape");
        assert_eq!(of(768.0, 1024.0), Layout::Stacked, "tablet, portrait");
        assert_eq!(of(1024.0, 768.0), Layout::Narrow, "tablet, landscape");
        assert_eq!(of(1280.0, 800.0), Layout::Narrow, "laptop");
        assert_eq!(of(1180.0, 820.0), Layout::Narrow, "tablet, landscape");
        assert_eq!(of(1920.0, 1080.0), Layout::Wide, "desktop");
        assert_eq!(
            Layout::of(egui::vec2(960.0, 540.0), true),
            Layout::Narrow,
            "projector at 2×"
        );
    }

    #[test]
    fn phones_and_tablets_get_touch_targets_laptops_and_projectors_do_not() {
        let touch = |w: f32, h: f32, presenting| {
            let size = egui::vec2(w, h);
            Layout::of(size, presenting).is_touch(size, presenting, false)
        };
        assert!(touch(390.0, 844.0, false) && touch(844.0, 390.0, false));
        assert!(touch(768.0, 1024.0, false) && touch(1024.0, 768.0, false));
        assert!(!touch(1280.0, 800.0, false) && !touch(960.0, 540.0, true));
    }

    #[test]
    fn presenting_zooms_to_two_on_a_projector_and_less_on_smaller_screens() {
        assert_eq!(present_zoom(egui::vec2(1920.0, 1080.0)), 2.0);
        assert_eq!(present_zoom(egui::vec2(3840.0, 2160.0)), 2.0);
        assert!((present_zoom(egui::vec2(1280.0, 800.0)) - 1280.0 / 960.0).abs() < 1e-6);
        assert_eq!(present_zoom(egui::vec2(800.0, 600.0)), 1.0);
    }

    #[test]
    fn the_stacked_viewport_keeps_half_the_screen() {
        let controls = Layout::Stacked.stacked_controls_height(844.0, 48.0);
        assert!(844.0 - 48.0 - controls >= 422.0);
    }
}
