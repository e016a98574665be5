//! The still an embed (or the lab's page) keeps of its views for print. A
//! canvas prints blank (WebGPU's gives nothing back to `toDataURL`,
//! WebGL2's is cleared once shown), and a `beforeprint` handler runs
//! synchronously, too late for a GPU read-back. So in the first frame after
//! the views settle (a frame that changed nothing; a frame that changes the
//! state always asks for the next one), they are drawn again as a
//! figure, as `gimbal render` draws them (light, on white, as paper wants
//! them), read back, and kept as a PNG data URL in a [`StillSlot`], which
//! the page takes at print time (`Embed::still`, `web/poster.js`). No frame
//! is asked for by it: a view left alone draws nothing (WebGPU's read-back
//! lands by itself; WebGL2's on the next poll: a frame's, or the page's,
//! which polls as it fits the canvas and as it prints).

use crate::link::state::State;
use crate::share::figure::{Look, within_sides};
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
    /// The device of the read-back on its way, polled when the page asks;
    /// none when no read-back is on its way.
    device: Option<wgpu::Device>,
}

impl StillSlot {
    fn lock(&self) -> std::sync::MutexGuard<'_, Slot> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Lets a read-back on its way land: WebGL2 maps a buffer only on a
    /// device poll (and calls back within it), and a settled view draws no
    /// frame that would poll.
    pub fn poll(&self) {
        let device = self.lock().device.clone();
        if let Some(device) = device {
            let _ = device.poll(wgpu::PollType::Poll);
        }
    }

    /// The last still, once the device is polled.
    #[must_use]
    pub fn latest(&self) -> Option<String> {
        self.poll();
        self.lock().url.clone()
    }

    /// How many stills have landed, once the device is polled.
    #[must_use]
    pub fn kept(&self) -> u32 {
        self.poll();
        self.lock().kept
    }

    /// Whether a read-back is on its way.
    fn waiting(&self) -> bool {
        self.lock().device.is_some()
    }

    /// A read-back is on its way on `device`.
    fn wait_on(&self, device: &wgpu::Device) {
        self.lock().device = Some(device.clone());
    }

    /// The read-back landed: with a still, or (`None`) without one.
    fn land(&self, url: Option<String>) {
        let mut slot = self.lock();
        if let Some(url) = url {
            slot.url = Some(url);
            slot.kept += 1;
        }
        slot.device = None;
    }
}

/// The stills of one app: the state and size of the last still drawn (or
/// on its way).
#[derive(Default)]
pub struct Stills {
    drawn: Option<(State, [u32; 2])>,
}

impl Stills {
    /// One frame's part: in a frame that left the state as it was
    /// (`settled`), draws a still of `state` at `size` pixels (made to fit a
    /// figure's sides, [`within_sides`]) into `slot`, unless the last one
    /// shows it already.
    pub fn frame(
        &mut self,
        gpu: Option<&egui_wgpu::RenderState>,
        state: &State,
        settled: bool,
        size: [u32; 2],
        slot: &StillSlot,
    ) {
        let Some(gpu) = gpu else { return };
        if slot.waiting() {
            let _ = gpu.device.poll(wgpu::PollType::Poll);
            return;
        }
        let size = within_sides(size);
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
        self.drawn = Some((state.clone(), size));
        slot.wait_on(&gpu.device);
        let slot = slot.clone();
        crate::web::download::read_figure(gpu, state, size, Look::default(), move |pixels| {
            let url = pixels.and_then(|pixels| crate::web::download::png_data_url(&pixels, size));
            if let Err(why) = &url {
                log::warn!("Gimbal kept no still for print: {why}");
            }
            slot.land(url.ok());
        });
    }
}
