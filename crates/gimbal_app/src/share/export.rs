//! "Share" → save: the views as a PNG at a chosen size, on their
//! background or transparent ([`crate::share::figure`]); and on the desktop the
//! scene, as a file to open again ([`crate::link::scene_file`]). The web saves
//! the PNG as a download; the desktop writes files where the dialog says.

use crate::link::state::State;
use crate::share::figure::{Look, SIDES};
#[cfg(not(target_arch = "wasm32"))]
use crate::words::fill;
use crate::words::tr;

/// What the Save window holds between frames.
pub struct SaveDialog {
    /// Which window is open, if any.
    pub showing: Option<Showing>,
    /// The PNG's size in pixels.
    pub size: [u32; 2],
    /// No background in the PNG.
    pub transparent: bool,
    /// Where the desktop writes the PNG.
    #[cfg(not(target_arch = "wasm32"))]
    pub image_path: String,
    /// Where the desktop writes the scene, and reads one.
    #[cfg(not(target_arch = "wasm32"))]
    pub scene_path: String,
    /// What happened last: `Ok` news or `Err` why not.
    pub outcome: Outcome,
}

/// The window shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Showing {
    /// "Save image": size, background, file.
    Image,
    /// "Scene": save the state to a file, or open one.
    #[cfg(not(target_arch = "wasm32"))]
    Scene,
}

/// The last save's news, `Ok` news or `Err` why not, shared with a readback
/// that ends after the frame that started it (on the web, where wgpu wants
/// its callbacks `Send`).
#[derive(Clone, Default)]
pub struct Outcome {
    news: std::sync::Arc<std::sync::Mutex<Option<Result<String, String>>>>,
    /// A readback is on its way: the app polls the device each frame until
    /// it lands (WebGL2 maps buffers only on a poll).
    waiting: std::sync::Arc<std::sync::atomic::AtomicBool>,
}

impl Outcome {
    /// Replaces the news (and ends any wait).
    pub fn set(&self, news: Option<Result<String, String>>) {
        *self
            .news
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = news;
        self.waiting
            .store(false, std::sync::atomic::Ordering::Relaxed);
    }

    /// The news, if any.
    #[must_use]
    pub fn get(&self) -> Option<Result<String, String>> {
        self.news
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone()
    }

    /// Marks a readback as on its way, until [`Self::set`].
    pub fn wait(&self) {
        self.waiting
            .store(true, std::sync::atomic::Ordering::Relaxed);
    }

    /// Whether a readback is on its way.
    #[must_use]
    pub fn waiting(&self) -> bool {
        self.waiting.load(std::sync::atomic::Ordering::Relaxed)
    }
}

impl Default for SaveDialog {
    fn default() -> Self {
        Self {
            showing: None,
            size: [1600, 1000],
            transparent: false,
            #[cfg(not(target_arch = "wasm32"))]
            image_path: String::new(),
            #[cfg(not(target_arch = "wasm32"))]
            scene_path: String::new(),
            outcome: Outcome::default(),
        }
    }
}

/// The file name a lesson's picture or scene gets by default.
#[must_use]
pub fn default_name(state: &State, extension: &str) -> String {
    format!("gimbal-{}.{extension}", state.lesson)
}

/// The save entries of the "Share" menu.
pub fn save_menu(ui: &mut egui::Ui, dialog: &mut SaveDialog) {
    let t = tr();
    if ui.button(t.save_image).clicked() {
        dialog.showing = Some(Showing::Image);
        dialog.outcome.set(None);
    }
    #[cfg(not(target_arch = "wasm32"))]
    if ui.button(t.save_scene).clicked() {
        dialog.showing = Some(Showing::Scene);
        dialog.outcome.set(None);
    }
}

/// The open window, if any. Returns a link to open (a scene file read).
pub fn save_window(
    ctx: &egui::Context,
    dialog: &mut SaveDialog,
    state: &State,
    gpu: Option<&egui_wgpu::RenderState>,
) -> Option<String> {
    let t = tr();
    let showing = dialog.showing?;
    let mut open = true;
    #[cfg_attr(
        target_arch = "wasm32",
        expect(unused_mut, reason = "no scene on the web")
    )]
    let mut link = None;
    let title = match showing {
        Showing::Image => t.save_image,
        #[cfg(not(target_arch = "wasm32"))]
        Showing::Scene => t.save_scene,
    };
    egui::Window::new(title)
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .show(ctx, |ui| {
            match showing {
                Showing::Image => image_form(ui, dialog, state, gpu),
                #[cfg(not(target_arch = "wasm32"))]
                Showing::Scene => link = scene_form(ui, dialog, state),
            }
            if let Some(outcome) = dialog.outcome.get() {
                match outcome {
                    Ok(news) => ui.label(news),
                    Err(why) => ui.colored_label(ui.visuals().error_fg_color, why),
                };
            }
        });
    if !open {
        dialog.showing = None;
    }
    link
}

/// Size, background, where, and "Save".
fn image_form(
    ui: &mut egui::Ui,
    dialog: &mut SaveDialog,
    state: &State,
    gpu: Option<&egui_wgpu::RenderState>,
) {
    let t = tr();
    ui.horizontal(|ui| {
        ui.label(t.save_size);
        for side in &mut dialog.size {
            ui.add(
                egui::DragValue::new(side)
                    .range(SIDES)
                    .suffix(" px")
                    .speed(4.0),
            );
        }
    });
    ui.horizontal(|ui| {
        for (label, size) in [
            ("1600 × 1000", [1600, 1000]),
            ("1920 × 1080", [1920, 1080]),
            ("800 × 800", [800, 800]),
        ] {
            if ui.selectable_label(dialog.size == size, label).clicked() {
                dialog.size = size;
            }
        }
    });
    ui.checkbox(&mut dialog.transparent, t.save_transparent);
    #[cfg(not(target_arch = "wasm32"))]
    let path = path_field(ui, &mut dialog.image_path, &default_name(state, "png"));
    if ui.button(t.save_png).clicked() {
        let request = ImageRequest {
            size: dialog.size,
            look: Look {
                transparent: dialog.transparent,
            },
            #[cfg(not(target_arch = "wasm32"))]
            file: path,
            #[cfg(target_arch = "wasm32")]
            file: default_name(state, "png"),
        };
        save_image(gpu, state, request, &dialog.outcome);
        ui.ctx().request_repaint();
    }
}

/// A picture to save: from the Save window, or asked for by an embed's
/// page (`view.saveImage()`).
#[derive(Clone, Debug, PartialEq)]
pub struct ImageRequest {
    /// Pixels, each side within [`SIDES`].
    pub size: [u32; 2],
    /// On its background or transparent.
    pub look: Look,
    /// Where the desktop writes it.
    #[cfg(not(target_arch = "wasm32"))]
    pub file: std::path::PathBuf,
    /// The name the web downloads it as.
    #[cfg(target_arch = "wasm32")]
    pub file: String,
}

/// Draws and saves `request`'s picture of `state`; the news, or why not,
/// comes to `outcome` (on the web a frame or two later, once the GPU is
/// done).
pub fn save_image(
    gpu: Option<&egui_wgpu::RenderState>,
    state: &State,
    request: ImageRequest,
    outcome: &Outcome,
) {
    if let Err(why) = crate::share::figure::check_size(request.size) {
        outcome.set(Some(Err(why)));
        return;
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        // The desktop draws on a device of its own, read back at once.
        let _ = gpu;
        outcome.set(Some(save_png(
            state,
            request.size,
            request.look,
            &request.file,
        )));
    }
    #[cfg(target_arch = "wasm32")]
    match gpu {
        Some(gpu) => crate::web::download::save_figure(
            gpu,
            state,
            request.size,
            request.look,
            request.file,
            outcome,
        ),
        None => outcome.set(Some(Err(tr().save_no_gpu.to_owned()))),
    }
}

/// "File" and where to write or read: what is typed, else `default` in the
/// current folder.
#[cfg(not(target_arch = "wasm32"))]
fn path_field(ui: &mut egui::Ui, typed: &mut String, default: &str) -> std::path::PathBuf {
    ui.horizontal(|ui| {
        let label = ui.label(tr().save_file);
        ui.add(egui::TextEdit::singleline(typed).hint_text(default))
            .labelled_by(label.id);
    });
    let typed = typed.trim();
    std::path::PathBuf::from(if typed.is_empty() { default } else { typed })
}

/// Renders and writes the PNG; the news names the file.
#[cfg(not(target_arch = "wasm32"))]
fn save_png(
    state: &State,
    size: [u32; 2],
    look: Look,
    path: &std::path::Path,
) -> Result<String, String> {
    crate::cli::png_path(&path.to_string_lossy())?;
    let image = crate::share::figure::render(state, size, look)?;
    crate::cli::render::write_png(&image, path)?;
    Ok(fill(tr().save_done, &[&shown_path(path)]))
}

/// Save the scene to a file, or open one; returns the link of one opened.
#[cfg(not(target_arch = "wasm32"))]
fn scene_form(ui: &mut egui::Ui, dialog: &mut SaveDialog, state: &State) -> Option<String> {
    let t = tr();
    ui.label(t.save_scene_hint);
    let path = path_field(ui, &mut dialog.scene_path, &default_name(state, "json"));
    let mut link = None;
    ui.horizontal(|ui| {
        if ui.button(t.save_scene_button).clicked() {
            let result = std::fs::write(&path, crate::link::scene_file::to_json(state))
                .map(|()| fill(t.save_done, &[&shown_path(&path)]))
                .map_err(|err| format!("{}: {err}", path.display()));
            dialog.outcome.set(Some(result));
        }
        if ui.button(t.open_scene).clicked() {
            match read_scene(&path) {
                Ok(opened) => {
                    link = Some(opened);
                    dialog.showing = None;
                }
                Err(why) => dialog.outcome.set(Some(Err(why))),
            }
        }
    });
    link
}

/// The link a scene file holds, or why it cannot be read.
///
/// # Errors
/// The file cannot be read, or is not a scene file.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_scene(path: &std::path::Path) -> Result<String, String> {
    let metadata = std::fs::metadata(path).map_err(|err| format!("{}: {err}", path.display()))?;
    if metadata.len() > crate::link::scene_file::MAX_BYTES as u64 {
        return Err(
            crate::link::scene_file::SceneError::TooLarge(metadata.len() as usize).to_string(),
        );
    }
    let json = std::fs::read_to_string(path).map_err(|err| format!("{}: {err}", path.display()))?;
    crate::link::scene_file::to_link(&json).map_err(|err| format!("{}: {err}", path.display()))
}

/// `path` made absolute, as a student would look for it.
#[cfg(not(target_arch = "wasm32"))]
fn shown_path(path: &std::path::Path) -> String {
    std::path::absolute(path)
        .unwrap_or_else(|_| path.to_owned())
        .display()
        .to_string()
}
