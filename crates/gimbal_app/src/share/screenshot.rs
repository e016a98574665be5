//! `gimbal screenshot FILE.png`: open the window, save its first settled
//! frame as a PNG, close. For figures, and for the desktop smoke test.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// Frames to let pass before the shot, so that layout and the viewport's
/// first render have settled.
const SETTLE_FRAMES: u64 = 3;

/// A pending screenshot.
#[derive(Debug)]
pub struct Screenshot {
    path: PathBuf,
    requested: bool,
    /// Set by the capture callback: whether the PNG was written.
    saved: Arc<Mutex<Option<Result<(), String>>>>,
}

impl Screenshot {
    /// A screenshot to be saved at `path`.
    #[must_use]
    pub fn new(path: PathBuf) -> Self {
        Self {
            path,
            requested: false,
            saved: Arc::default(),
        }
    }

    /// Call once per frame: asks for the shot once settled, and closes the
    /// window once it is saved. A failure to save ends the program with a
    /// message and exit code 1.
    pub fn update(&mut self, ctx: &egui::Context, frames_drawn: u64) {
        let saved = self.saved.lock().map(|mut s| s.take()).unwrap_or(None);
        match saved {
            Some(Ok(())) => {
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                return;
            }
            Some(Err(err)) => {
                eprintln!(
                    "gimbal: could not save the screenshot to {}: {err}",
                    self.path.display()
                );
                std::process::exit(1);
            }
            None => {}
        }
        if !self.requested && frames_drawn >= SETTLE_FRAMES {
            let (path, slot) = (self.path.clone(), Arc::clone(&self.saved));
            ctx.request_screenshot(move |image| {
                let result = save_png(&image, &path);
                if let Ok(mut slot) = slot.lock() {
                    *slot = Some(result);
                }
            });
            self.requested = true;
        }
        // Keep frames coming until the shot is saved: nothing else will.
        ctx.request_repaint();
    }
}

fn save_png(image: &egui::ColorImage, path: &std::path::Path) -> Result<(), String> {
    let [width, height] = image.size.map(|s| u32::try_from(s).unwrap_or(u32::MAX));
    let bytes = image.pixels.iter().flat_map(|c| c.to_array()).collect();
    let png = image::RgbaImage::from_raw(width, height, bytes)
        .ok_or_else(|| "the screenshot has the wrong number of pixels".to_owned())?;
    png.save(path).map_err(|err| err.to_string())
}
