//! The application: the lesson frame around the lessons. It owns the state,
//! lays out the bars, panels and viewports for the screen it is on, handles
//! the keyboard, and keeps the link (the URL fragment) in step.

use crate::frame::probe::FrameProbe;
use crate::frame::representations::PasteBox;
use crate::frame::viewport::{split, viewport};
use crate::frame::viewport_callback::ViewportResources;
use crate::lessons::{LESSONS, Live, by_id};
use crate::link::fragment::{LinkIssue, state_from_fragment, to_fragment};
use crate::link::port::{Incoming, LinkPort};
use crate::link::state::{CameraState, State};
use crate::words::{Lang, lang, set_lang};

mod panels;

/// How much of the app's chrome is around the views.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Controls {
    /// The whole lab: the lesson bar, the panels, the views.
    #[default]
    Full,
    /// For lecture notes: the views fill the box, the lesson's controls fold
    /// into a small window, and "Open in Gimbal" sits in the corner.
    Compact,
    /// The views alone, with "Open in Gimbal": a figure a host page drives.
    None,
}

impl Controls {
    /// `full`, `compact` or `none`, as `mount` and `embed.html?controls=`
    /// spell them; no value for anything else, which the caller reports.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "full" => Some(Self::Full),
            "compact" => Some(Self::Compact),
            "none" => Some(Self::None),
            _ => None,
        }
    }

    /// [`Self::parse`], or what is wrong with `text`, for a message that
    /// names where it came from.
    ///
    /// # Errors
    /// `text` is none of the three.
    pub fn named(text: &str) -> Result<Self, String> {
        Self::parse(text)
            .ok_or_else(|| format!("`{text}` is not one of `full`, `compact` or `none`"))
    }
}

/// How the app starts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AppOptions {
    /// The chrome: the whole lab, or less of it for an embed in notes.
    pub controls: Controls,
    /// The folder (ending in `/`) that holds `index.html`, where "Open in
    /// Gimbal" and the embed snippet point; `None`: the page's own folder.
    pub app_folder: Option<String>,
    /// Save a screenshot of the first settled frame here, then close (native).
    pub screenshot_to: Option<std::path::PathBuf>,
    /// A link to open (`lesson=euler&rotation=…`): the URL fragment on the
    /// web, `gimbal open`'s argument natively.
    pub link: Option<String>,
    /// The language spoken while neither a link nor Settings chose one: the
    /// first of the browser's or the desktop's languages that Gimbal speaks.
    pub lang: Lang,
    /// The language chosen in Settings on an earlier visit (the web keeps
    /// it in the browser; the desktop in its saved state).
    pub chosen_lang: Option<Lang>,
}

/// The key under which the desktop app keeps its state.
#[cfg(not(target_arch = "wasm32"))]
const STORAGE_KEY: &str = "gimbal-state";
/// The key under which the desktop app keeps the exercises' progress.
#[cfg(not(target_arch = "wasm32"))]
const PROGRESS_KEY: &str = "gimbal-progress";

/// The progress kept: the desktop's saved state, the browser's storage.
fn load_progress(cc: &eframe::CreationContext<'_>) -> crate::exercises::Progress {
    #[cfg(not(target_arch = "wasm32"))]
    return cc
        .storage
        .and_then(|s| eframe::get_value(s, PROGRESS_KEY))
        .unwrap_or_default();
    #[cfg(target_arch = "wasm32")]
    {
        let _ = cc;
        crate::web::progress::load()
    }
}

/// The Gimbal app.
pub struct GimbalApp {
    options: AppOptions,
    state: State,
    live: Live,
    paste: PasteBox,
    /// What was wrong with the last link opened, until dismissed.
    link_issues: Vec<LinkIssue>,
    help_open: bool,
    /// The side panel, where the layout lets it fold away.
    panel_open: bool,
    /// An embed's folded controls, open or not as the reader left them;
    /// until then (`None`) open only for an exercise.
    folded_open: Option<bool>,
    /// The Save window: a picture, or (desktop) the scene.
    save: crate::share::export::SaveDialog,
    /// The still of the settled views that an embed's page prints.
    #[cfg(target_arch = "wasm32")]
    stills: crate::web::still::Stills,
    gpu_available: bool,
    probe: FrameProbe,
    /// Whether the issues shown are of a state refused whole (else of a
    /// link opened with its good keys applied).
    issues_refused: bool,
    /// The link last published.
    written_fragment: String,
    /// Where the link goes and new links come from, if anywhere.
    port: Option<Box<dyn LinkPort>>,
    /// The exercise open and what was done with it.
    exercise: crate::exercises::Session,
    /// Exercises tried and solved, kept on the device.
    progress: crate::exercises::Progress,
    /// Class mode: the room led or followed, if any.
    class: crate::class::ClassMode,
    /// The exercise sheet worked on, in a course's LMS or alone.
    sheet: Option<crate::sheet::SheetRun>,
    /// The Share menu's exercise sheet builder.
    sheet_builder: crate::sheet::SheetBuilder,
    #[cfg(not(target_arch = "wasm32"))]
    screenshot: Option<crate::share::screenshot::Screenshot>,
}

impl GimbalApp {
    /// Sets up the GPU resources of the viewport on eframe's wgpu device and
    /// the state: from the link if there is one, else (desktop) as it was
    /// left, else the defaults.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        crate::words::fonts::install(&cc.egui_ctx);
        let backend = match &cc.wgpu_render_state {
            Some(render_state) => {
                ViewportResources::install(render_state);
                Some(render_state.adapter.get_info().backend)
            }
            None => None,
        };
        let mut state = State {
            lang: options.chosen_lang,
            ..State::default()
        };
        #[cfg(not(target_arch = "wasm32"))]
        if options.screenshot_to.is_none()
            && let Some(saved) = cc
                .storage
                .and_then(|s| eframe::get_value::<State>(s, STORAGE_KEY))
        {
            state = saved;
        }
        let mut link_issues = Vec::new();
        if let Some(link) = options
            .link
            .as_deref()
            .filter(|l| !l.trim_start_matches('#').is_empty())
        {
            (state, link_issues) = opened(&state, link, options.lang);
        }
        set_lang(state.lang.unwrap_or(options.lang));
        let written_fragment = to_fragment(&state);
        Self {
            #[cfg(not(target_arch = "wasm32"))]
            screenshot: options
                .screenshot_to
                .clone()
                .map(crate::share::screenshot::Screenshot::new),
            options,
            state,
            live: Live::default(),
            paste: PasteBox::default(),
            link_issues,
            issues_refused: false,
            help_open: false,
            panel_open: true,
            folded_open: None,
            save: crate::share::export::SaveDialog::default(),
            #[cfg(target_arch = "wasm32")]
            stills: crate::web::still::Stills::default(),
            gpu_available: backend.is_some(),
            probe: FrameProbe::new(backend),
            written_fragment,
            port: None,
            exercise: crate::exercises::Session::default(),
            progress: load_progress(cc),
            class: crate::class::ClassMode::default(),
            sheet: None,
            sheet_builder: crate::sheet::SheetBuilder::default(),
        }
    }

    /// Gives class mode its broker: the page's (`class.json`), the
    /// desktop's (`--broker`), or a test's.
    pub fn set_class_network(&mut self, network: Box<dyn crate::class::broker::ClassNetwork>) {
        self.class.set_network(network);
    }

    /// Class mode: the room led or followed, for tests.
    #[must_use]
    pub fn class(&self) -> &crate::class::ClassMode {
        &self.class
    }

    /// Class mode, to drive (tests open a room this way).
    pub fn class_mut(&mut self) -> &mut crate::class::ClassMode {
        &mut self.class
    }

    /// Works through an exercise sheet: the lab keeps to its exercises,
    /// shows the sheet's bar, and reports each judged answer to its course.
    pub fn set_sheet(&mut self, run: crate::sheet::SheetRun) {
        // The sheet's language, unless the page's link names the reader's.
        let link_names_lang = self.options.link.as_deref().is_some_and(|link| {
            link.trim_start_matches('#')
                .split('&')
                .any(|pair| pair.starts_with("lang="))
        });
        if let Some(lang) = run.sheet().lang
            && !link_names_lang
        {
            self.state.lang = Some(lang);
        }
        self.sheet = Some(run);
    }

    /// Packs the builder's `sheet` for `scorm` in the page, which downloads it.
    fn package_sheet(
        &self,
        sheet: crate::sheet::Sheet,
        scorm: crate::sheet::Scorm,
        ctx: &egui::Context,
    ) {
        let outcome = std::rc::Rc::clone(&self.sheet_builder.outcome);
        let ctx = ctx.clone();
        let done = move |result: Result<(), String>| {
            *outcome.borrow_mut() = Some(result);
            ctx.request_repaint();
        };
        #[cfg(target_arch = "wasm32")]
        crate::web::sheet::package_in_page(sheet, scorm, done);
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = (sheet, scorm);
            done(Err(
                "the desktop app packs a sheet with `gimbal sheet`".to_owned()
            ));
        }
    }

    /// The Share menu's sheet builder, for tests.
    pub fn sheet_builder_mut(&mut self) -> &mut crate::sheet::SheetBuilder {
        &mut self.sheet_builder
    }

    /// The sheet worked on, for tests.
    #[must_use]
    pub fn sheet(&self) -> Option<&crate::sheet::SheetRun> {
        self.sheet.as_ref()
    }

    /// Connects the app to the place it runs in: it publishes its link
    /// there and takes the links that arrive.
    pub fn set_port(&mut self, port: Box<dyn LinkPort>) {
        self.port = Some(port);
    }

    /// The state: everything a link carries.
    #[must_use]
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The state, to change (tests set up lessons this way).
    pub fn state_mut(&mut self) -> &mut State {
        &mut self.state
    }

    /// What the app keeps between frames beside the state (clocks, the
    /// interpolation lesson's plot data), for tests.
    #[must_use]
    pub fn live(&self) -> &crate::lessons::Live {
        &self.live
    }

    /// What was wrong with the link the app was opened with.
    #[must_use]
    pub fn link_issues(&self) -> &[LinkIssue] {
        &self.link_issues
    }

    /// The current link (the URL fragment, without `#`).
    #[must_use]
    pub fn link(&self) -> String {
        to_fragment(&self.state)
    }

    /// Whether the keyboard help is shown.
    #[must_use]
    pub fn help_open(&self) -> bool {
        self.help_open
    }

    /// The viewports the current lesson shows, with the open exercise's
    /// ghosts, as drawn last (scene data for tests).
    #[must_use]
    pub fn views(&self, dark_mode: bool) -> Vec<crate::lessons::View> {
        let mut views = by_id(&self.state.lesson).views(&self.state, &self.live, dark_mode);
        crate::exercises::decorate(&mut views, &self.state, &self.exercise);
        crate::frame::compare::decorate(&mut views, &self.state);
        crate::class::decorate(&mut views, &self.class);
        views
    }

    /// The exercise open and what was done with it, for tests.
    #[must_use]
    pub fn exercise(&self) -> &crate::exercises::Session {
        &self.exercise
    }

    /// Exercises tried and solved, for tests.
    #[must_use]
    pub fn progress(&self) -> &crate::exercises::Progress {
        &self.progress
    }

    /// An answer was judged: the progress kept, the host page told.
    fn answered(&mut self, event: &crate::exercises::AnswerEvent) {
        #[cfg(target_arch = "wasm32")]
        crate::web::progress::save(&self.progress);
        if let Some(port) = &mut self.port {
            port.answered(event);
        }
        self.class.answered(event);
        if let Some(run) = &mut self.sheet {
            run.answered(event);
        }
        self.probe.answers += 1;
    }

    /// The viewports' rectangles (points) and the layout's name, as last drawn.
    #[must_use]
    pub fn viewport_rects(&self) -> (&[egui::Rect], &'static str) {
        (&self.probe.viewports, self.probe.layout)
    }

    /// The graphics backend drawing the viewport: `"WebGPU"`, `"WebGL2"`, a
    /// native one (`"vulkan"`, …) or `"none"`.
    #[must_use]
    pub fn backend_name(&self) -> &'static str {
        self.probe.backend_name()
    }

    /// Frames drawn so far (each call of `ui`).
    #[must_use]
    pub fn frames_drawn(&self) -> u64 {
        self.probe.frames
    }

    /// Opens `link` as a fresh page would, reporting what was wrong with it.
    pub fn open_link(&mut self, link: &str) {
        let (state, issues) = opened(&self.state, link, self.options.lang);
        self.state = state;
        self.link_issues = issues;
        self.issues_refused = false;
        self.live = Live::default();
        // The address bar already shows this link.
        self.written_fragment = to_fragment(&self.state);
    }

    /// Takes a link from outside: opened, set whole, or refused with the
    /// view kept and the reasons shown.
    pub fn receive(&mut self, incoming: Incoming) {
        match incoming {
            Incoming::Open(link) | Incoming::Set(link) => self.open_link(&link),
            Incoming::Refused(issues) => {
                self.link_issues = issues;
                self.issues_refused = true;
            }
        }
    }

    /// Opens a scene file dropped on the window; says why not in the Save
    /// window if it is not one.
    #[cfg(not(target_arch = "wasm32"))]
    fn open_dropped_scenes(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for file in dropped {
            match crate::share::export::read_scene(file.path()) {
                Ok(link) => self.open_link(&link),
                Err(why) => {
                    self.save.showing = Some(crate::share::export::Showing::Scene);
                    self.save.outcome.set(Some(Err(why)));
                }
            }
        }
    }

    /// Whether the issues shown are of a state refused whole.
    #[must_use]
    pub fn issues_refused(&self) -> bool {
        self.issues_refused
    }

    /// The folder of `index.html`, with its `/` (empty natively: relative).
    fn app_folder(&self) -> String {
        self.options
            .app_folder
            .clone()
            .unwrap_or_else(crate::share::snippet::page_folder)
    }

    /// The keyboard shortcuts ([`crate::frame::keys`]).
    fn handle_keys(&mut self, ctx: &egui::Context) {
        use crate::frame::keys::KeyAction;
        for action in crate::frame::keys::actions(ctx) {
            match action {
                KeyAction::Lesson(index) => {
                    if let Some(lesson) = LESSONS.get(index) {
                        by_id(&self.state.lesson).stop(&mut self.live);
                        self.state.lesson = lesson.id().to_owned();
                    }
                }
                KeyAction::Reset => self.reset(),
                KeyAction::TogglePresent => self.state.present = !self.state.present,
                KeyAction::ToggleHelp => self.help_open = !self.help_open,
                KeyAction::CloseHelp => self.help_open = false,
            }
        }
    }

    /// `R`: the identity rotation, the home view, the lesson's animations stopped.
    fn reset(&mut self) {
        self.state.rotation = crate::link::current_rotation::CurrentRotation::default();
        self.state.camera = CameraState::HOME;
        by_id(&self.state.lesson).stop(&mut self.live);
    }

    /// Theme, size and contrast follow the state.
    fn apply_look(&self, ctx: &egui::Context) {
        // Presentation mode: text at full strength, for a washed-out projector.
        let contrast = self.state.present;
        if ctx.global_style().visuals.override_text_color.is_some() != contrast {
            ctx.all_styles_mut(|style| {
                style.visuals.override_text_color =
                    contrast.then(|| style.visuals.strong_text_color());
            });
        }
        let preference = self.state.theme.preference();
        if ctx.options(|o| o.theme_preference) != preference {
            ctx.set_theme(preference);
        }
        let scale = self.state.ui_scale.clamp(0.5, 3.0);
        let seen = self
            .port
            .as_ref()
            .map_or(1.0, |port| port.visual_scale())
            .clamp(0.1, 10.0);
        let zoom = seen
            * scale
            * if self.state.present {
                // The screen's size as laid out at zoom 1, whatever the zoom now.
                let screen = ctx.content_rect().size() * ctx.zoom_factor() / seen;
                crate::frame::layout::present_zoom(screen)
            } else {
                1.0
            };
        if (ctx.zoom_factor() - zoom).abs() > 1e-4 {
            ctx.set_zoom_factor(zoom);
        }
    }

    /// The current lesson's viewports in `rect`; camera moves go to the state.
    fn views_ui(&mut self, ui: &mut egui::Ui, rect: egui::Rect) {
        let lesson = by_id(&self.state.lesson);
        let views = self.views(ui.visuals().dark_mode);
        let mut camera = self.state.camera.orbit();
        let before = camera;
        let rects = split(rect, views.len());
        self.probe.viewports = rects.clone();
        self.probe.handles.clear();
        for (view, rect) in views.into_iter().zip(rects) {
            let view_id = view.id;
            let size = glam::DVec2::new(rect.width().into(), rect.height().into());
            if let Some(at) = view
                .handle
                .and_then(|handle| camera.viewport_from_world(handle, size))
            {
                let at = rect.min + egui::vec2(at.x as f32, at.y as f32);
                self.probe.handles.push(egui::Rect::from_min_max(at, at));
            }
            let (_, moved) = viewport(
                ui,
                rect,
                view,
                &mut camera,
                self.gpu_available,
                self.probe.frames,
                |view| {
                    let notes = lesson.view_notes(&self.state, view.id);
                    crate::access::describe::describe(view, &self.state, &notes)
                },
            );
            if let Some(direction) = moved {
                lesson.drag_handle(&mut self.state, view_id, direction);
            }
        }
        if camera != before {
            self.state.camera = CameraState::of(&camera);
        }
    }

    /// Hands the state's link, `fragment`, to the port (the address bar,
    /// the host page) when it changed.
    fn publish_link(&mut self, fragment: String) {
        if fragment != self.written_fragment {
            if let Some(port) = &mut self.port {
                port.publish(&fragment);
            }
            self.written_fragment = fragment;
        }
    }
}

/// The state `link` opens from `current`, and what was wrong with it, in
/// the language the new state speaks (`system` unless it names one).
fn opened(current: &State, link: &str, system: Lang) -> (State, Vec<LinkIssue>) {
    set_lang(current.lang.unwrap_or(system));
    let (state, issues) = state_from_fragment(current, link);
    let speaks = state.lang.unwrap_or(system);
    if speaks == lang() {
        return (state, issues);
    }
    set_lang(speaks);
    state_from_fragment(current, link)
}

impl eframe::App for GimbalApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.probe.begin_frame();
        set_lang(self.state.lang.unwrap_or(self.options.lang));
        let ctx = ui.ctx().clone();
        // Panels drawn before an edit show last frame's numbers: a change
        // earns one more frame, so that everything agrees when drawing stops.
        let state_before = self.state.clone();
        self.live.now = ctx.input(|i| i.time);
        if let Some(incoming) = self.port.as_mut().and_then(|port| port.take_incoming()) {
            self.receive(incoming);
        }
        let news = self.class.begin_frame(&mut self.state, &ctx);
        if let Some(issues) = news.refused {
            self.link_issues = issues;
            self.issues_refused = true;
        }
        let reopened = self
            .sheet
            .as_mut()
            .and_then(|run| run.begin_frame(&mut self.state, self.live.now));
        self.exercise.sync(&mut self.state);
        if let Some(typed) = reopened {
            self.exercise.restore(&typed);
        }
        if news.reveal
            && let Some(exercise) = self.exercise.exercise()
        {
            crate::exercises::solution::apply(&mut self.state, exercise);
            self.exercise.solution = true;
        }
        self.class.mark_view(&self.state);
        self.handle_keys(&ctx);
        self.apply_look(&ctx);
        let lesson = by_id(&self.state.lesson);
        lesson.advance(&mut self.live);
        if self.options.controls == Controls::Full {
            self.layout_ui(ui);
        } else {
            self.embed_ui(ui);
        }
        crate::frame::keys::help_window(&ctx, &mut self.help_open);
        let gpu = frame.wgpu_render_state();
        if let Some(link) =
            crate::share::export::save_window(&ctx, &mut self.save, &self.state, gpu)
        {
            self.open_link(&link);
        }
        if let Some(request) = self
            .port
            .as_mut()
            .and_then(|port| port.take_image_request())
        {
            crate::share::export::save_image(gpu, &self.state, request, &self.save.outcome);
        }
        if let Some(gpu) = gpu
            && self.save.outcome.waiting()
        {
            // A picture is being read back: WebGL2 maps it on a poll, and
            // WebGPU's map lands between frames.
            let _ = gpu.device.poll(wgpu::PollType::Poll);
            ctx.request_repaint();
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.open_dropped_scenes(&ctx);
        let on_screen = self.port.as_ref().is_none_or(|port| port.on_screen());
        if on_screen && lesson.is_animating(&self.state, &self.live) {
            ctx.request_repaint();
        }
        let settled = self.state == state_before;
        if !settled {
            ctx.request_repaint();
        }
        #[cfg(target_arch = "wasm32")]
        if let Some((slot, size)) = self.port.as_ref().and_then(|port| port.stills()) {
            self.stills.frame(gpu, &self.state, settled, size, &slot);
        }
        let link = to_fragment(&self.state);
        self.class.end_frame(&link, &ctx);
        self.publish_link(link);
        self.probe.lesson = self.state.lesson.clone();
        self.probe.slider_rails = self.live.slider_rails.clone();
        self.probe.link_issues = self.link_issues.len();
        self.probe.lang = lang().code();
        self.probe.zoom = ctx.zoom_factor();
        // Only the page publishes the probe: no texts built every frame natively.
        #[cfg(target_arch = "wasm32")]
        {
            self.probe.exercise = crate::frame::probe::ExerciseProbe::of(&self.exercise);
            self.probe.sheet = self.sheet.as_ref().map(crate::frame::probe::SheetProbe::of);
            self.probe.sheet_builder_item = self.sheet_builder.menu_item.take();
            self.probe.class = self.class.probe_word();
            self.probe.class_rejoin = self.class.student().and_then(|s| s.rejoin_button);
            self.probe.class_teacher = self.class.teacher_probe();
            crate::web::panic::if_asked();
        }
        if let Some(port) = &mut self.port {
            port.drawn(&mut self.probe);
        }
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(screenshot) = &mut self.screenshot {
            screenshot.update(&ctx, self.probe.frames);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.options.screenshot_to.is_none() {
            eframe::set_value(storage, STORAGE_KEY, &self.state);
            eframe::set_value(storage, PROGRESS_KEY, &self.progress);
        }
    }
}
