//! The browser entry point, called by `web/gimbal.js`.

use crate::frame_probe::FrameProbe;
use crate::{AppOptions, GimbalApp};
use wasm_bindgen::prelude::*;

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
                Ok(Box::new(GimbalApp::new(
                    cc,
                    AppOptions {
                        embed,
                        screenshot_to: None,
                    },
                )))
            }),
        )
        .await
}

/// Publishes `window.__gimbal = { frames, backend, firstFrameMs, sliders }`
/// (slider rails as `[x, y, width, height]` in CSS pixels) and removes
/// the loading indicator after the first frame.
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
    let sliders = js_sys::Array::new();
    for rect in probe.slider_rects {
        let values = [rect.min.x, rect.min.y, rect.width(), rect.height()];
        sliders.push(
            &values
                .iter()
                .map(|&v| JsValue::from_f64(v.into()))
                .collect::<js_sys::Array>(),
        );
    }
    set("sliders", sliders.into());
    if probe.first_frame_ms.is_none() {
        if let Some(loading) = window
            .document()
            .and_then(|d| d.get_element_by_id("gimbal-loading"))
        {
            loading.remove();
        }
        probe.first_frame_ms = window.performance().map(|p| p.now());
    }
    let first_frame_ms = probe
        .first_frame_ms
        .map_or(JsValue::NULL, JsValue::from_f64);
    set("firstFrameMs", first_frame_ms);
    let _ = js_sys::Reflect::set(&window, &"__gimbal".into(), &state);
}
