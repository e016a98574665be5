//! A panic on the web. The bundle aborts on a panic (`panic = "abort"`), so
//! the wasm instance, and every view in it, stops for good; before it does,
//! the hook tells the page (`gimbal:panic` on `window`, the message in its
//! `detail`), which shows what happened, the view's link and a way to
//! reload in place of the frozen canvas (`web/loader.js`, and each embed's
//! box in `web/gimbal-embed.js`).

use std::cell::Cell;
use std::sync::Once;
use wasm_bindgen::prelude::*;

thread_local! {
    /// A test asked for a panic in the next frame.
    static ASKED: Cell<bool> = const { Cell::new(false) };
}

/// Installs the hook once, before eframe's own (which logs the panic to
/// the console and then calls this one).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            tell_page(&message(info));
            previous(info);
        }));
    });
}

/// What the panic says (its payload; the web bundle has no locations).
fn message(info: &std::panic::PanicHookInfo<'_>) -> String {
    let payload = info.payload();
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_owned())
}

fn tell_page(message: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let init = web_sys::CustomEventInit::new();
    init.set_detail(&JsValue::from_str(message));
    if let Ok(event) = web_sys::CustomEvent::new_with_event_init_dict("gimbal:panic", &init) {
        let _ = window.dispatch_event(&event);
    }
}

/// For the browser tests: the next frame panics, inside eframe's frame as a
/// real bug would. Script on the page can call it (as it can break the page
/// in other ways); no link, message or input reaches it.
#[wasm_bindgen]
pub fn panic_in_next_frame_for_tests() {
    ASKED.with(|asked| asked.set(true));
}

/// Panics if a test asked for it; called once a frame.
pub fn if_asked() {
    if ASKED.with(Cell::take) {
        panic!("a panic asked for by a test");
    }
}
