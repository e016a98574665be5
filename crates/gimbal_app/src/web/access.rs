//! The wasm's side of the page's accessibility mirror (`web/mirror.js`):
//! each runner gets an [`AccessPlugin`], which does nothing until the page
//! attaches an [`Access`] for its canvas. Then egui builds its AccessKit
//! tree, the plugin hands each frame's changes ([`Mirror::changes`]) to the
//! page, and the page's actions (a click, a focus, a value set, a key on
//! the 3D view) come back as egui events before the next frame.
//!
//! egui's plugins must be `Send + Sync`, and the page's functions are not:
//! the plugin keeps only its canvas's id, and the rest lives here in a
//! thread-local registry (the page has one thread).

use crate::access::mirror::Mirror;
use egui::accesskit::{self, Action, ActionData, ActionRequest, NodeId};
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::prelude::*;

/// What the registry keeps for one canvas.
struct Entry {
    ctx: egui::Context,
    /// The page's `changes(json)`, once it attached.
    sink: Option<js_sys::Function>,
    mirror: Mirror,
    /// Events from the page, for the next frame.
    events: Vec<egui::Event>,
    /// The page's focus is in this canvas's mirror: egui must act as if the
    /// canvas had it (its widgets take keys and show focus only then).
    focus_inside: bool,
}

thread_local! {
    static REGISTRY: RefCell<HashMap<String, Entry>> = RefCell::new(HashMap::new());
}

/// The egui plugin of the runner on the canvas `canvas_id`.
pub struct AccessPlugin {
    canvas_id: String,
}

impl AccessPlugin {
    /// For the runner on the canvas whose id is `canvas_id`.
    #[must_use]
    pub fn new(canvas_id: String) -> Self {
        Self { canvas_id }
    }
}

impl egui::Plugin for AccessPlugin {
    fn debug_name(&self) -> &'static str {
        "gimbal access"
    }

    fn setup(&mut self, ctx: &egui::Context) {
        REGISTRY.with_borrow_mut(|registry| {
            registry.insert(
                self.canvas_id.clone(),
                Entry {
                    ctx: ctx.clone(),
                    sink: None,
                    mirror: Mirror::default(),
                    events: Vec::new(),
                    focus_inside: false,
                },
            );
        });
    }

    fn on_exit(&mut self, _ctx: &egui::Context) {
        REGISTRY.with_borrow_mut(|registry| registry.remove(&self.canvas_id));
    }

    fn input_hook(&mut self, _ctx: &egui::Context, input: &mut egui::RawInput) {
        REGISTRY.with_borrow_mut(|registry| {
            if let Some(entry) = registry.get_mut(&self.canvas_id) {
                input.events.append(&mut entry.events);
                if entry.focus_inside {
                    input.focused = true;
                }
            }
        });
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        let Some(update) = output.platform_output.accesskit_update.take() else {
            return;
        };
        let ppp = ctx.pixels_per_point();
        // The page is called after the registry is let go: it may call back.
        let delivery = REGISTRY.with_borrow_mut(|registry| {
            let entry = registry.get_mut(&self.canvas_id)?;
            let sink = entry.sink.clone()?;
            Some((sink, entry.mirror.changes(&update, ppp)?))
        });
        if let Some((sink, json)) = delivery
            && let Err(err) = sink.call1(&JsValue::NULL, &JsValue::from_str(&json))
        {
            log::warn!("the accessibility mirror failed: {err:?}");
        }
    }
}

/// The page's hold on one canvas's mirror.
#[wasm_bindgen]
pub struct Access {
    canvas_id: String,
}

#[wasm_bindgen]
impl Access {
    /// Starts the mirror of the app on the canvas `canvas_id`: from the next
    /// frame on, `changes(json)` is called with what changed in its
    /// accessibility tree (the JSON of `access::mirror`), the whole tree
    /// first.
    ///
    /// # Errors
    /// When no app runs on that canvas.
    pub fn attach(canvas_id: &str, changes: js_sys::Function) -> Result<Access, JsError> {
        with_entry(canvas_id, |entry| {
            entry.sink = Some(changes);
            entry.mirror.forget();
            entry.ctx.enable_accesskit();
            entry.ctx.request_repaint();
        })
        .ok_or_else(|| JsError::new(&format!("no Gimbal runs on the canvas `{canvas_id}`")))?;
        Ok(Access {
            canvas_id: canvas_id.to_owned(),
        })
    }

    /// An action from assistive technology or the keyboard on the node `node`
    /// (its id as the mirror wrote it): `click`, `focus`, `scroll` (into
    /// view, in the scroll areas that hold it), `set` (to `text` for a text
    /// field, else to `number`), `increment`, `decrement`, or
    /// `key` (the key `text`, as the DOM names it, e.g. `ArrowLeft`, with
    /// Shift when `number` is 1), which the focused 3D view takes.
    pub fn action(&self, node: &str, action: &str, text: Option<String>, number: Option<f64>) {
        let Ok(id) = node.parse::<u64>() else {
            return;
        };
        let target = NodeId(id);
        let request = |action, data| {
            egui::Event::AccessKitActionRequest(ActionRequest {
                action,
                target_tree: accesskit::TreeId::ROOT,
                target_node: target,
                data,
            })
        };
        let events = match action {
            "click" => vec![request(Action::Click, None)],
            "focus" => vec![request(Action::Focus, None)],
            "scroll" => vec![request(Action::ScrollIntoView, None)],
            "increment" => vec![request(Action::Increment, None)],
            "decrement" => vec![request(Action::Decrement, None)],
            "set" => match (text, number) {
                (Some(text), _) => vec![request(
                    Action::SetValue,
                    Some(ActionData::Value(text.into())),
                )],
                (None, Some(n)) if n.is_finite() => {
                    vec![request(Action::SetValue, Some(ActionData::NumericValue(n)))]
                }
                _ => return,
            },
            "key" => {
                let Some(key) = text.as_deref().and_then(egui::Key::from_name) else {
                    return;
                };
                let modifiers = if number == Some(1.0) {
                    egui::Modifiers::SHIFT
                } else {
                    egui::Modifiers::NONE
                };
                [true, false]
                    .map(|pressed| egui::Event::Key {
                        key,
                        physical_key: None,
                        pressed,
                        repeat: false,
                        modifiers,
                    })
                    .to_vec()
            }
            _ => return,
        };
        with_entry(&self.canvas_id, |entry| {
            entry.events.extend(events);
            entry.ctx.request_repaint();
        });
    }

    /// Whether the page's focus is inside this canvas's mirror.
    pub fn focus_inside(&self, inside: bool) {
        with_entry(&self.canvas_id, |entry| {
            if entry.focus_inside != inside {
                entry.focus_inside = inside;
                entry.ctx.request_repaint();
            }
        });
    }

    /// Stops the mirror: egui builds no tree from the next frame on.
    pub fn detach(&self) {
        with_entry(&self.canvas_id, |entry| {
            entry.sink = None;
            entry.focus_inside = false;
            entry.ctx.disable_accesskit();
        });
    }
}

/// `canvas`'s id, which names its mirror; one is given to a canvas that
/// has none (the embed's module makes its canvases without).
#[must_use]
pub fn canvas_id(canvas: &web_sys::HtmlCanvasElement) -> String {
    thread_local! {
        static MADE: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
    }
    if canvas.id().is_empty() {
        let n = MADE.get() + 1;
        MADE.set(n);
        canvas.set_id(&format!("gimbal-figure-{n}"));
    }
    canvas.id()
}

fn with_entry<R>(canvas_id: &str, f: impl FnOnce(&mut Entry) -> R) -> Option<R> {
    REGISTRY.with_borrow_mut(|registry| registry.get_mut(canvas_id).map(f))
}
