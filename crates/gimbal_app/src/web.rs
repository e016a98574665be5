//! The browser entry point, called by `web/loader.js`, and the page's side
//! of the link: the URL fragment is read at start and on `hashchange`, and
//! written back with `history.replaceState` (no history entry per change).

use crate::frame_probe::FrameProbe;
use crate::{AppOptions, GimbalApp};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// The last fragment the page's `hashchange` delivered, not yet opened.
#[derive(Clone, Default)]
pub struct LinkInbox(Rc<RefCell<Option<String>>>);

impl LinkInbox {
    /// The fragment that arrived, once.
    #[must_use]
    pub fn take(&self) -> Option<String> {
        self.0.borrow_mut().take()
    }
}

/// Starts Gimbal on `canvas`; `embed` gives the minimal chrome for iframes.
///
/// # Errors
/// When neither WebGPU nor WebGL2 can be used, or the app fails to start:
/// the page shows the message.
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement, embed: bool) -> Result<(), JsValue> {
    // A second call (a page re-running its loader) keeps the first logger.
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let options = eframe::WebOptions::default();
    eframe::WebRunner::new()
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                // eframe has its adapter and device by now.
                mark("device-ready");
                let mut app = GimbalApp::new(
                    cc,
                    AppOptions {
                        embed,
                        screenshot_to: None,
                        link: current_fragment(),
                    },
                );
                app.link_inbox = Some(listen_for_links(cc.egui_ctx.clone()));
                // Pipelines, fonts and state are set up.
                mark("app-ready");
                Ok(Box::new(app))
            }),
        )
        .await
}

/// A `gimbal:NAME` mark on the page's performance timeline.
fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(&format!("gimbal:{name}"));
    }
}

/// `location.hash` without its `#`.
fn current_fragment() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    Some(hash.trim_start_matches('#').to_owned())
}

/// Delivers each `hashchange` (a link pasted into the address bar, a link
/// clicked in the notes) to the app, and wakes it.
fn listen_for_links(ctx: egui::Context) -> LinkInbox {
    let inbox = LinkInbox::default();
    let sink = inbox.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || {
        *sink.0.borrow_mut() = Some(current_fragment().unwrap_or_default());
        ctx.request_repaint();
    });
    if let Some(window) = web_sys::window() {
        let _ = window
            .add_event_listener_with_callback("hashchange", on_change.as_ref().unchecked_ref());
    }
    // The listener lives as long as the page.
    on_change.forget();
    inbox
}

/// Puts `fragment` into the address bar without a history entry.
pub(crate) fn replace_fragment(fragment: &str) {
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&format!("#{fragment}")));
    }
}

/// The page's address with `fragment`.
pub(crate) fn page_url(fragment: &str) -> String {
    let href = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let base = href.split('#').next().unwrap_or_default();
    format!("{base}#{fragment}")
}

/// The folder the page is in, with its `/`: `embed.html` is beside it.
pub(crate) fn page_folder() -> String {
    let href = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let page = href.split(['#', '?']).next().unwrap_or_default();
    match page.rfind('/') {
        Some(slash) => page[..=slash].to_owned(),
        None => page.to_owned(),
    }
}

/// `[x, y, width, height]` in CSS pixels of a rectangle in points.
fn rect_array(rect: &egui::Rect, zoom: f32) -> js_sys::Array {
    [rect.min.x, rect.min.y, rect.width(), rect.height()]
        .iter()
        .map(|&v| JsValue::from_f64((v * zoom).into()))
        .collect()
}

/// Publishes `window.__gimbal = { frames, backend, firstFrameMs, sliders,
/// viewports, handles, layout, lesson, linkIssues }` (rectangles as `[x, y, width,
/// height]` in CSS pixels) and removes the loading indicator after the
/// first frame.
pub(crate) fn publish_probe(probe: &mut FrameProbe) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let state = js_sys::Object::new();
    let set = |key: &str, value: JsValue| {
        let _ = js_sys::Reflect::set(&state, &key.into(), &value);
    };
    set("frames", JsValue::from_f64(probe.frames as f64));
    set("backend", probe.backend_name().into());
    let rects = |rects: &[egui::Rect]| -> JsValue {
        rects
            .iter()
            .map(|r| rect_array(r, probe.zoom))
            .collect::<js_sys::Array>()
            .into()
    };
    set("sliders", rects(&probe.slider_rails));
    set("viewports", rects(&probe.viewports));
    set("handles", rects(&probe.handles));
    set("layout", probe.layout.into());
    set("lesson", probe.lesson.as_str().into());
    set("linkIssues", JsValue::from_f64(probe.link_issues as f64));
    if probe.first_frame_ms.is_none() {
        if let Some(loading) = window
            .document()
            .and_then(|d| d.get_element_by_id("gimbal-loading"))
        {
            loading.remove();
        }
        probe.first_frame_ms = window.performance().map(|p| p.now());
        mark("first-frame");
    }
    let first_frame_ms = probe
        .first_frame_ms
        .map_or(JsValue::NULL, JsValue::from_f64);
    set("firstFrameMs", first_frame_ms);
    let _ = js_sys::Reflect::set(&window, &"__gimbal".into(), &state);
}
