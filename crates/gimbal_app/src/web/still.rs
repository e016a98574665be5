//! The still an embed (or the lab's page) keeps of its views for print. A
//! canvas prints blank (WebGPU's gives nothing back to `toDataURL`,
//! WebGL2's is cleared once shown), and a `beforeprint` handler runs
//! synchronously, too late for a GPU read-back. So in the first frame after
//! the views settle (their state as it was the frame before; a changed
//! state always asks for that next frame), they are drawn again as a
//! figure, as `gimbal render` draws them (light, on white, as paper wants
//! them), read back, and kept as a PNG data URL in a [`StillSlot`], which
//! the page takes at print time (`Embed::still`, `web/poster.js`). No frame
//! is asked for by it: a view left alone draws nothing (WebGPU's read-back
//! lands by itself; WebGL2's on the next poll, a frame's or the page's).

use crate::link::state::State;
use crate::share::figure::{Look, SIDES, draw_figure};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

/// Where a page's still lands, shared by the app (which draws it) and the
/// page (which prints it).
#[derive(Clone, Default)]
pub struct StillSlot(Arc<Mutex<Slot>>);

#[derive(Default)]
struct Slot {
    /// The last still, a PNG `data:` URL.
    url: Option<String>,
    /// How many have landed.
    kept: u32,
    /// The device of the read-back on its way, polled when the page asks.
    device: Option<wgpu::Device>,
}

impl StillSlot {
    fn lock(&self) -> std::sync::MutexGuard<'_, Slot> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The last still, once the device is polled (WebGL2 maps a buffer only
    /// on a poll, and calls back within it).
    #[must_use]
    pub fn latest(&self) -> Option<String> {
        let device = self.lock().device.clone();
        if let Some(device) = device {
            let _ = device.poll(wgpu::PollType::Poll);
        }
        self.lock().url.clone()
    }

    /// How many stills have landed.
    #[must_use]
    pub fn kept(&self) -> u32 {
        self.lock().kept
    }

    fn land(&self, url: String) {
        let mut slot = self.lock();
        slot.url = Some(url);
        slot.kept += 1;
        slot.device = None;
    }
}

/// The stills of one app: the state drawn last, the state of the frame
/// before, and whether a read-back is on its way.
#[derive(Default)]
pub struct Stills {
    /// The state and size of the last still drawn (or on its way).
    drawn: Option<(State, [u32; 2])>,
    /// The state of the last frame.
    last: Option<State>,
    /// A read-back is on its way.
    waiting: Arc<AtomicBool>,
}

impl Stills {
    /// One frame's part: once `state` is as it was the frame before, draws
    /// a still of it at `size` pixels (clamped to [`SIDES`]) into `slot`,
    /// unless the last one shows it already.
    pub fn frame(
        &mut self,
        gpu: Option<&egui_wgpu::RenderState>,
        state: &State,
        size: [u32; 2],
        slot: &StillSlot,
    ) {
        let settled = self.last.as_ref() == Some(state);
        if !settled {
            self.last = Some(state.clone());
        }
        let Some(gpu) = gpu else { return };
        if self.waiting.load(Ordering::Relaxed) {
            let _ = gpu.device.poll(wgpu::PollType::Poll);
            return;
        }
        let clamp = |side: u32| side.clamp(*SIDES.start(), *SIDES.end());
        let size = size.map(clamp);
        let shown = self
            .drawn
            .as_ref()
            .is_some_and(|(drawn, drawn_size)| drawn == state && *drawn_size == size);
        if settled && !shown {
            self.draw(gpu, state, size, slot);
        }
    }

    /// Draws `state`'s views at `size` and starts their read-back into `slot`.
    fn draw(
        &mut self,
        gpu: &egui_wgpu::RenderState,
        state: &State,
        size: [u32; 2],
        slot: &StillSlot,
    ) {
        let texture = draw_figure(&gpu.device, &gpu.queue, state, size, Look::default());
        let readback =
            gimbal_render::readback::copy_to_buffer(&gpu.device, &gpu.queue, &texture, 4);
        self.drawn = Some((state.clone(), size));
        self.waiting.store(true, Ordering::Relaxed);
        slot.lock().device = Some(gpu.device.clone());
        let waiting = Arc::clone(&self.waiting);
        let slot = slot.clone();
        let buffer = readback.buffer.clone();
        buffer.map_async(wgpu::MapMode::Read, .., move |result| {
            let url = result.map_err(|err| err.to_string()).and_then(|()| {
                let range = readback
                    .buffer
                    .get_mapped_range(..)
                    .map_err(|err| err.to_string())?;
                let pixels = readback.packed(&range);
                drop(range);
                readback.buffer.unmap();
                crate::web::download::png_data_url(&pixels, size)
            });
            match url {
                Ok(url) => slot.land(url),
                Err(why) => log::warn!("Gimbal kept no still for print: {why}"),
            }
            waiting.store(false, Ordering::Relaxed);
        });
    }
}
