//! Shared set-up of the UI tests: the whole app on lavapipe.

#![allow(dead_code)]

use egui_kittest::{Harness, SnapshotOptions};
use gimbal_app::words::Lang;
use gimbal_app::{AppOptions, GimbalApp};

/// The app on a 1280 × 800 laptop screen.
pub fn harness(theme: egui::Theme) -> Harness<'static, GimbalApp> {
    harness_sized(egui::vec2(1280.0, 800.0), theme)
}

/// The app on a screen of `size` points.
pub fn harness_sized(size: egui::Vec2, theme: egui::Theme) -> Harness<'static, GimbalApp> {
    Harness::builder()
        .with_size(size)
        .with_theme(theme)
        .wgpu()
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()))
}

/// The app on a 1920 × 1080 desktop screen: the lesson and the
/// representations side by side (a 1280-point laptop folds the
/// representations under the lesson, where they scroll out of sight).
pub fn desktop(theme: egui::Theme) -> Harness<'static, GimbalApp> {
    harness_sized(egui::vec2(1920.0, 1080.0), theme)
}

/// 60 frames a second, so that two clicks fall in egui's double-click window.
pub fn harness_60fps() -> Harness<'static, GimbalApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(1.0 / 60.0)
        .with_max_steps(400)
        .wgpu()
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()))
}

/// The rectangle (points) around all the views the app drew last, and
/// the layout's name.
pub fn views_union(h: &Harness<'_, GimbalApp>) -> (egui::Rect, &'static str) {
    let (rects, layout) = h.state().viewport_rects();
    let union = rects
        .iter()
        .copied()
        .reduce(|a, b| a.union(b))
        .expect("a view");
    (union, layout)
}

/// UI snapshots: text antialiasing may differ by a little on other rasterizers.
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(0.6).max_failed_pixels(200)
}

/// The numeric value of the widget labelled `label`.
pub fn value_of(h: &Harness<'_, GimbalApp>, label: &str) -> f64 {
    use egui_kittest::kittest::{NodeT as _, Queryable as _};
    h.get_by_label(label)
        .accesskit_node()
        .numeric_value()
        .unwrap_or_else(|| panic!("`{label}` has no numeric value"))
}

/// Snapshots `lesson` in `theme` (the app's own theme choice too) as `name`,
/// after `prepare` has set up its state.
pub fn snapshot_lesson(
    lesson: &str,
    theme: egui::Theme,
    name: &str,
    prepare: impl FnOnce(&mut gimbal_app::link::state::State),
) {
    let mut h = harness(theme);
    h.state_mut().state_mut().lesson = lesson.to_owned();
    h.run();
    let state = h.state_mut().state_mut();
    state.theme = match theme {
        egui::Theme::Light => gimbal_app::link::state::ThemeChoice::Light,
        egui::Theme::Dark => gimbal_app::link::state::ThemeChoice::Dark,
    };
    prepare(state);
    h.run();
    h.snapshot_options(name, &snapshot_options());
}

/// The app on `lesson` with the shared rotation set to `rotation` (a spec).
pub fn open_with_rotation(
    lesson: &str,
    theme: egui::Theme,
    rotation: &str,
) -> Harness<'static, GimbalApp> {
    let mut h = harness(theme);
    let state = h.state_mut().state_mut();
    state.lesson = lesson.to_owned();
    state
        .rotation
        .set(rotation.parse().expect("a spec"))
        .expect("a rotation");
    h.run();
    h
}

/// The first of the last frame's output commands that `pick` takes.
fn output_command<T>(
    h: &Harness<'_, GimbalApp>,
    pick: impl FnMut(&egui::OutputCommand) -> Option<T>,
) -> Option<T> {
    h.output().platform_output.commands.iter().find_map(pick)
}

/// What the last frame put on the clipboard.
pub fn copied_text(h: &Harness<'_, GimbalApp>) -> String {
    output_command(h, |c| match c {
        egui::OutputCommand::CopyText(text) => Some(text.clone()),
        _ => None,
    })
    .expect("something was copied")
}

/// The URL the last frame opened (a link clicked), and whether in a new tab.
pub fn opened_url(h: &Harness<'_, GimbalApp>) -> egui::OpenUrl {
    output_command(h, |c| match c {
        egui::OutputCommand::OpenUrl(open) => Some(open.clone()),
        _ => None,
    })
    .expect("a URL was opened")
}

/// The app on a screen of `size` points, on a reader whose browser or
/// desktop speaks `lang`, opened with `link` (if not empty).
pub fn app(size: egui::Vec2, lang: Lang, link: &str) -> Harness<'static, GimbalApp> {
    let options = AppOptions {
        lang,
        link: (!link.is_empty()).then(|| link.to_owned()),
        ..AppOptions::default()
    };
    let mut h = Harness::builder()
        .with_size(size)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(move |cc| GimbalApp::new(cc, options));
    h.run();
    h
}

/// The labels and controls in sight (vertically: a panel scrolls), each
/// with its text and rectangle: the leaves of the accessibility tree, less
/// the panels' resize handles, which sit on an edge by design, and the 3D
/// views (an image named by its description: the views themselves, which
/// [`cut_off`] checks the others against).
pub fn shown_widgets(h: &Harness<'_, GimbalApp>) -> Vec<(String, egui::Rect)> {
    use egui_kittest::kittest::NodeT as _;
    let screen = h.ctx.content_rect();
    let mut shown = Vec::new();
    for node in h.root().children_recursive() {
        let access = node.accesskit_node();
        let Some(text) = access.label().or_else(|| access.value()) else {
            continue;
        };
        let splitter = access.role() == egui::accesskit::Role::Splitter;
        // Of the images, only a 3D view takes the focus (for its keys).
        let view = access.role() == egui::accesskit::Role::Image
            && access
                .data()
                .supports_action(egui::accesskit::Action::Focus);
        if splitter || view || node.children().next().is_some() || access.bounding_box().is_none() {
            continue;
        }
        let rect = node.rect();
        let in_sight = rect.max.y > screen.min.y && rect.min.y < screen.max.y;
        if rect.width() > 0.0 && rect.height() > 0.0 && in_sight {
            shown.push((text, rect));
        }
    }
    shown
}

/// The labels and controls that are cut off: a widget that straddles the
/// edge of the views (so part of it lies under them) or of the screen.
/// Widgets in the top bar are checked against the screen.
pub fn cut_off(h: &Harness<'_, GimbalApp>) -> Vec<String> {
    let (views, layout) = views_union(h);
    let screen = h.ctx.content_rect();
    let mut edges = vec![screen.min.x, screen.max.x];
    if layout != "stacked" {
        edges.extend([views.min.x, views.max.x]);
    }
    let mut cut = Vec::new();
    for (text, rect) in shown_widgets(h) {
        let below_the_bar = rect.min.y >= views.min.y - 1.0;
        let straddles = |edge: f32| rect.min.x < edge - 1.0 && rect.max.x > edge + 1.0;
        let at_screen = rect.min.x < screen.min.x - 1.0 || rect.max.x > screen.max.x + 1.0;
        if at_screen || (below_the_bar && edges.iter().any(|&edge| straddles(edge))) {
            cut.push(format!("`{text}` at {rect:?}"));
        }
    }
    cut
}

/// Pairs of labels and controls in sight that lie over one another.
pub fn overlapping(h: &Harness<'_, GimbalApp>) -> Vec<String> {
    let shown = shown_widgets(h);
    let mut pairs = Vec::new();
    for (i, (a, ra)) in shown.iter().enumerate() {
        for (b, rb) in &shown[i + 1..] {
            // A combo box and its labelled row are one widget, told twice.
            let one_widget = a == b && (ra.contains_rect(*rb) || rb.contains_rect(*ra));
            // More than a rounding's worth of shared area.
            let shared = ra.intersect(*rb);
            if !one_widget && shared.area() > 4.0 && shared.width() > 1.0 {
                pairs.push(format!("`{a}` {ra:?} and `{b}` {rb:?}"));
            }
        }
    }
    pairs
}

/// Keeps each frame's accessibility tree before the harness consumes it:
/// what the web page's mirror is made from.
#[derive(Clone)]
pub struct TreeTap(std::sync::Arc<std::sync::Mutex<Option<egui::accesskit::TreeUpdate>>>);

impl TreeTap {
    /// Taps `h`'s frames from its next one on.
    pub fn add(h: &Harness<'_, GimbalApp>) -> Self {
        let tap = Self(std::sync::Arc::default());
        h.ctx.add_plugin(tap.clone());
        tap
    }

    /// The tree of the last frame.
    pub fn last(&self) -> egui::accesskit::TreeUpdate {
        self.0
            .lock()
            .ok()
            .and_then(|tree| tree.clone())
            .expect("a frame's tree was tapped")
    }
}

impl egui::Plugin for TreeTap {
    fn debug_name(&self) -> &'static str {
        "tree tap"
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let (Ok(mut last), Some(update)) =
            (self.0.lock(), &output.platform_output.accesskit_update)
        {
            *last = Some(update.clone());
        }
    }
}

/// The controls of `tree` that the web page's mirror would show without a
/// name (axe-core's `label` and `button-name`), each as its JSON.
pub fn unnamed_controls(tree: &egui::accesskit::TreeUpdate) -> Vec<String> {
    let mut mirror = gimbal_app::access::mirror::Mirror::default();
    let changes = mirror
        .changes(tree, 1.0)
        .expect("a first frame writes the whole tree");
    let json: serde_json::Value = serde_json::from_str(&changes).expect("the mirror writes JSON");
    json["nodes"]
        .as_array()
        .expect("nodes")
        .iter()
        .filter(|n| {
            ["button", "check", "radio", "range", "spin", "text", "view"]
                .contains(&n["k"].as_str().unwrap_or(""))
        })
        .filter(|n| n["n"].as_str().unwrap_or("").trim().is_empty())
        .map(ToString::to_string)
        .collect()
}
