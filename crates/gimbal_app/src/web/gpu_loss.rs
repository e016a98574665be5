//! A lost GPU device. WebGPU loses its device when the driver resets, the
//! GPU process restarts, or a script calls `GPUDevice.destroy()`; nothing
//! drawn with it shows again. The page is told (`gimbal:gpu-lost` on
//! `window`, `detail` `{ canvas, reason, message }`), and it starts the view
//! again on a fresh canvas and device, or on WebGL2, from the view's link
//! (`web/loader.js`, `web/gimbal-embed.js`). A lost WebGL2 context the page
//! sees for itself (`webglcontextlost`).

use wasm_bindgen::JsValue;

/// Asks to hear of the loss of the device `cc` draws with, for the view on
/// the canvas `canvas_id`. Every view on a shared device hears of it.
pub fn watch(cc: &eframe::CreationContext<'_>, canvas_id: String) {
    let Some(gpu) = &cc.wgpu_render_state else {
        return;
    };
    if gpu.adapter.get_info().backend != wgpu::Backend::BrowserWebGpu {
        return;
    }
    gpu.device.set_device_lost_callback(move |reason, message| {
        let reason = match reason {
            wgpu::DeviceLostReason::Destroyed => "destroyed",
            wgpu::DeviceLostReason::Unknown => "unknown",
        };
        tell_page(&canvas_id, reason, &message);
    });
}

fn tell_page(canvas_id: &str, reason: &str, message: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let detail = js_sys::Object::new();
    for (key, value) in [
        ("canvas", canvas_id),
        ("reason", reason),
        ("message", message),
    ] {
        let _ = js_sys::Reflect::set(&detail, &key.into(), &JsValue::from_str(value));
    }
    let init = web_sys::CustomEventInit::new();
    init.set_detail(&detail);
    if let Ok(event) = web_sys::CustomEvent::new_with_event_init_dict("gimbal:gpu-lost", &init) {
        let _ = window.dispatch_event(&event);
    }
}
