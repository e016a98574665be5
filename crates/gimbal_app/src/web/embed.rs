//! Gimbal inside lecture notes, through `web/gimbal-embed.js`. Each
//! `mount` is one [`Embed`]: an eframe runner on a canvas of its own, all
//! of a page's embeds in one wasm instance. On WebGPU they also share one
//! device, the first embed's (`egui_wgpu::WgpuSetup::Existing`), so that
//! ten figures cost little more than one. (A WebGL2 context belongs to its
//! canvas, so on WebGL2 each embed has its own.)
//!
//! The host page talks to an embed through links only: `set` checks a
//! state whole before it applies ([`Incoming::checked`]), `get` and the
//! change callback give the link of what is shown.

use super::{init_logger, publish_probe};
use crate::frame::probe::FrameProbe;
use crate::link::fragment::{state_from_fragment, to_fragment};
use crate::link::port::{Incoming, LinkPort};
use crate::link::state::State;
use crate::{AppOptions, Controls, GimbalApp};
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use wasm_bindgen::prelude::*;

thread_local! {
    /// The WebGPU device of the page's first embed, for the others.
    static SHARED_GPU: RefCell<Option<egui_wgpu::WgpuSetupExisting>> = const { RefCell::new(None) };
}

/// What an embed and the page around it share.
struct Host {
    /// A state from the page, for the next frame.
    incoming: RefCell<Option<Incoming>>,
    /// The link of the view shown (or about to be, after `set`).
    link: RefCell<String>,
    /// Called with the new link when the view changes in the embed.
    on_change: js_sys::Function,
    /// Called with each judged answer of an exercise.
    on_answer: js_sys::Function,
    on_screen: Cell<bool>,
    ctx: RefCell<Option<egui::Context>>,
    frames: Cell<u64>,
    backend: Cell<&'static str>,
    link_issues: Cell<usize>,
    /// How much larger the page shows the canvas than its layout size.
    visual_scale: Cell<f32>,
    /// A picture the page asked for, for the next frame.
    image_request: RefCell<Option<crate::share::export::ImageRequest>>,
    /// The size in pixels of the still the page keeps for print, once it asks.
    still_size: Cell<Option<[u32; 2]>>,
    /// Where the still of the settled views lands (`web/still.rs`).
    still: crate::web::still::StillSlot,
    /// The embed is the page (`embed.html`): it publishes the probe the
    /// page's tests read, `window.__gimbal`.
    is_page: bool,
}

impl Host {
    fn wake(&self) {
        if let Some(ctx) = &*self.ctx.borrow() {
            ctx.request_repaint();
        }
    }
}

struct HostPort(Rc<Host>);

impl LinkPort for HostPort {
    fn take_incoming(&mut self) -> Option<Incoming> {
        self.0.incoming.borrow_mut().take()
    }

    fn publish(&mut self, link: &str) {
        link.clone_into(&mut self.0.link.borrow_mut());
        // The page's handler runs after this frame (the module defers it),
        // so it may call `get` or `set` at once.
        let _ = self
            .0
            .on_change
            .call1(&JsValue::NULL, &JsValue::from_str(link));
    }

    fn on_screen(&self) -> bool {
        self.0.on_screen.get()
    }

    fn take_image_request(&mut self) -> Option<crate::share::export::ImageRequest> {
        self.0.image_request.borrow_mut().take()
    }

    fn stills(&self) -> Option<(crate::web::still::StillSlot, [u32; 2])> {
        Some((self.0.still.clone(), self.0.still_size.get()?))
    }

    fn visual_scale(&self) -> f32 {
        self.0.visual_scale.get()
    }

    fn answered(&mut self, event: &crate::exercises::AnswerEvent) {
        let _ = self
            .0
            .on_answer
            .call1(&JsValue::NULL, &answer_object(event));
    }

    fn drawn(&mut self, probe: &mut FrameProbe) {
        self.0.frames.set(probe.frames);
        self.0.backend.set(probe.backend_name());
        self.0.link_issues.set(probe.link_issues);
        if self.0.is_page {
            publish_probe(probe);
        }
    }
}

/// A judged answer as the host page's `answer` event has it: `{ exercise,
/// seed, answer, correct, diagnosis, attempts, link }` (`diagnosis` null
/// when right; `link` the exercise's, `exercise=ID&seed=N`).
fn answer_object(event: &crate::exercises::AnswerEvent) -> JsValue {
    let object = js_sys::Object::new();
    let set = |key: &str, value: JsValue| {
        let _ = js_sys::Reflect::set(&object, &key.into(), &value);
    };
    set("exercise", event.exercise.name().into());
    set("seed", JsValue::from_f64(f64::from(event.seed)));
    set("answer", event.answer.as_str().into());
    set("correct", JsValue::from_bool(event.correct));
    set(
        "diagnosis",
        event.diagnosis.map_or(JsValue::NULL, JsValue::from_str),
    );
    set("attempts", JsValue::from_f64(f64::from(event.attempts)));
    set(
        "link",
        format!("exercise={}&seed={}", event.exercise.name(), event.seed).into(),
    );
    object.into()
}

/// The link a state gives once opened: its good keys applied to the
/// defaults, every key written.
fn opened_link(state: &str) -> String {
    to_fragment(&state_from_fragment(&State::default(), state).0)
}

/// `state` with every key written, if each of its keys is sound: what an
/// embed not started yet keeps for its start.
///
/// # Errors
/// What is wrong with each bad key of `state`.
#[wasm_bindgen]
pub fn check_state(state: &str) -> Result<String, JsError> {
    match Incoming::checked(state) {
        Incoming::Refused(issues) => Err(refusal(&issues)),
        _ => Ok(opened_link(state)),
    }
}

/// The issues of a refused state as one message.
fn refusal(issues: &[crate::link::fragment::LinkIssue]) -> JsError {
    let reasons: Vec<String> = issues.iter().map(ToString::to_string).collect();
    JsError::new(&format!(
        "Gimbal refused this state: {}",
        reasons.join("; ")
    ))
}

/// One Gimbal view inside a page.
#[wasm_bindgen]
pub struct Embed {
    runner: eframe::WebRunner,
    host: Rc<Host>,
}

#[wasm_bindgen]
impl Embed {
    /// Starts an embed on `canvas` showing `state` (a link; its bad keys
    /// are reported in the embed, the others apply), with `controls`
    /// (`full`, `compact` or `none`). "Open in Gimbal" goes to
    /// `app_folder`'s `index.html`. `on_change(link)` is called when the
    /// view changes in the embed, `on_answer(answer)` when an exercise's
    /// answer was judged. `is_page`: the embed fills `embed.html`.
    ///
    /// # Errors
    /// When `controls` is none of the three, or neither WebGPU nor WebGL2
    /// can draw on the canvas.
    pub async fn mount(
        canvas: web_sys::HtmlCanvasElement,
        state: String,
        controls: String,
        app_folder: String,
        is_page: bool,
        on_change: js_sys::Function,
        on_answer: js_sys::Function,
    ) -> Result<Embed, JsValue> {
        init_logger();
        super::panic::install();
        let controls =
            Controls::named(&controls).map_err(|why| JsError::new(&format!("controls: {why}")))?;
        let host = Rc::new(Host {
            incoming: RefCell::new(None),
            link: RefCell::new(opened_link(&state)),
            on_change,
            on_answer,
            on_screen: Cell::new(true),
            ctx: RefCell::new(None),
            frames: Cell::new(0),
            backend: Cell::new("none"),
            link_issues: Cell::new(0),
            visual_scale: Cell::new(1.0),
            image_request: RefCell::new(None),
            still_size: Cell::new(None),
            still: crate::web::still::StillSlot::default(),
            is_page,
        });
        let mut options = eframe::WebOptions::default();
        if let Some(shared) = SHARED_GPU.with_borrow(Clone::clone) {
            options.wgpu_options.wgpu_setup = egui_wgpu::WgpuSetup::Existing(shared);
        }
        let runner = eframe::WebRunner::new();
        let port = Rc::clone(&host);
        let canvas_id = super::access::canvas_id(&canvas);
        runner
            .start(
                canvas,
                options,
                Box::new(move |cc| {
                    if let Some(gpu) = &cc.wgpu_render_state
                        && gpu.adapter.get_info().backend == wgpu::Backend::BrowserWebGpu
                    {
                        SHARED_GPU.with_borrow_mut(|shared| {
                            if shared.is_none() {
                                // A lost device is none to share: the next
                                // embed to start asks for a new one.
                                gpu.device.set_device_lost_callback(|_, _| {
                                    SHARED_GPU.with_borrow_mut(Option::take);
                                });
                                *shared = Some(egui_wgpu::WgpuSetupExisting {
                                    instance: gpu.instance.clone(),
                                    adapter: gpu.adapter.clone(),
                                    device: gpu.device.clone(),
                                    queue: gpu.queue.clone(),
                                });
                            }
                        });
                    }
                    super::gpu_loss::watch(cc, canvas_id.clone());
                    *port.ctx.borrow_mut() = Some(cc.egui_ctx.clone());
                    cc.egui_ctx
                        .add_plugin(super::access::AccessPlugin::new(canvas_id));
                    let mut app = GimbalApp::new(
                        cc,
                        AppOptions {
                            controls,
                            app_folder: Some(app_folder),
                            link: Some(state),
                            lang: crate::web::languages::browser_lang(),
                            chosen_lang: crate::web::languages::chosen_lang(),
                            ..AppOptions::default()
                        },
                    );
                    app.set_port(Box::new(HostPort(port)));
                    Ok(Box::new(app))
                }),
            )
            .await?;
        Ok(Embed { runner, host })
    }

    /// Shows `state` (a link), if every key of it is sound; else keeps the
    /// view, shows why in the embed, and fails with the same words.
    ///
    /// # Errors
    /// What is wrong with each bad key of `state`.
    pub fn set(&self, state: &str) -> Result<(), JsError> {
        let incoming = Incoming::checked(state);
        let result = match &incoming {
            Incoming::Refused(issues) => Err(refusal(issues)),
            _ => {
                *self.host.link.borrow_mut() = opened_link(state);
                Ok(())
            }
        };
        *self.host.incoming.borrow_mut() = Some(incoming);
        self.host.wake();
        result
    }

    /// Downloads the views as PNG `name`, `width` × `height` pixels (16 to
    /// 2048 each), on their background or `transparent`.
    ///
    /// # Errors
    /// A size out of range.
    pub fn save_image(
        &self,
        width: u32,
        height: u32,
        transparent: bool,
        name: String,
    ) -> Result<(), JsError> {
        crate::share::figure::check_size([width, height]).map_err(|why| JsError::new(&why))?;
        *self.host.image_request.borrow_mut() = Some(crate::share::export::ImageRequest {
            size: [width, height],
            look: crate::share::figure::Look { transparent },
            file: name,
        });
        self.host.wake();
        Ok(())
    }

    /// Keeps a still of the views, `width` × `height` pixels (scaled down
    /// to fit 16 to 2048 a side), drawn each time they settle, for print: a
    /// canvas prints blank, and print gives no time for a GPU read-back.
    pub fn keep_stills(&self, width: u32, height: u32) {
        // No frame asked for: the next one draws it once the view is settled.
        self.host.still_size.set(Some([width, height]));
        // The page calls this as it fits the canvas, twice a second while
        // the view is in sight: a WebGL2 read-back lands here.
        self.host.still.poll();
    }

    /// The last still of the settled views (a PNG `data:` URL), if one has
    /// been drawn since [`Self::keep_stills`].
    #[must_use]
    pub fn still(&self) -> Option<String> {
        self.host.still.latest()
    }

    /// How many stills have been kept (each a settled view), for tests.
    #[must_use]
    pub fn stills(&self) -> u32 {
        self.host.still.kept()
    }

    /// How much larger than its layout size the page shows the canvas
    /// (CSS zoom and transforms of its ancestors, as reveal.js scales a
    /// slide): the view's type and lines grow with it, and the pointer
    /// lands where it is seen. The page sizes the canvas's pixels to match.
    pub fn set_visual_scale(&self, scale: f32) {
        if scale.is_finite() && scale > 0.0 && (scale - self.host.visual_scale.get()).abs() > 1e-4 {
            self.host.visual_scale.set(scale);
            self.host.wake();
        }
    }

    /// The link of the view shown.
    #[must_use]
    pub fn get(&self) -> String {
        self.host.link.borrow().clone()
    }

    /// Whether the embed can be seen: one that cannot draws nothing until
    /// it can again.
    pub fn set_visible(&self, visible: bool) {
        self.host.on_screen.set(visible);
        if visible {
            self.host.wake();
        }
    }

    /// The title of the lesson shown, in the embed's language: what its
    /// accessibility mirror is named by.
    #[must_use]
    pub fn lesson_title(&self) -> String {
        let link = self.host.link.borrow();
        let lesson = link
            .split('&')
            .find_map(|pair| pair.strip_prefix("lesson="))
            .unwrap_or(crate::lessons::DEFAULT_LESSON);
        crate::lessons::by_id(lesson).title().to_owned()
    }

    /// Frames drawn so far.
    #[must_use]
    pub fn frames(&self) -> f64 {
        self.host.frames.get() as f64
    }

    /// `"WebGPU"` or `"WebGL2"` (`"none"` before the first frame).
    #[must_use]
    pub fn backend(&self) -> String {
        self.host.backend.get().to_owned()
    }

    /// How many problems the embed reports (of its link or a refused state).
    #[must_use]
    pub fn issues(&self) -> usize {
        self.host.link_issues.get()
    }

    /// Stops the embed and frees what it holds on the GPU: its surface,
    /// textures and pipelines. The page's shared device stays for the others.
    pub fn destroy(self) {
        self.runner.destroy();
        self.host.ctx.borrow_mut().take();
    }
}
