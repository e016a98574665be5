//! Counts the frames the app draws and where its widgets are, for the
//! browser tests: on the web it publishes them as `window.__gimbal`.

/// What the browser tests read.
#[derive(Clone, Debug)]
pub struct FrameProbe {
    /// Frames drawn since start.
    pub frames: u64,
    /// The wgpu backend in use, if any.
    pub backend: Option<wgpu::Backend>,
    /// The rails of the angle sliders, in points.
    pub slider_rails: Vec<egui::Rect>,
    /// The viewports, in points.
    pub viewports: Vec<egui::Rect>,
    /// Where the views' handles are on screen (empty rectangles), in points.
    pub handles: Vec<egui::Rect>,
    /// The layout's name (`stacked`, `narrow`, `wide`).
    pub layout: &'static str,
    /// The current lesson's id.
    pub lesson: String,
    /// How many link issues the banner shows.
    pub link_issues: usize,
    /// The language spoken (`en`, `de`).
    pub lang: &'static str,
    /// CSS pixels per point: the UI's zoom (2 in presentation mode).
    pub zoom: f32,
    /// When the first frame was drawn (`performance.now()`, ms).
    #[cfg(target_arch = "wasm32")]
    pub first_frame_ms: Option<f64>,
}

impl FrameProbe {
    /// Nothing drawn yet.
    #[must_use]
    pub fn new(backend: Option<wgpu::Backend>) -> Self {
        Self {
            frames: 0,
            backend,
            slider_rails: Vec::new(),
            viewports: Vec::new(),
            handles: Vec::new(),
            layout: "",
            lesson: String::new(),
            link_issues: 0,
            lang: "en",
            zoom: 1.0,
            #[cfg(target_arch = "wasm32")]
            first_frame_ms: None,
        }
    }

    /// Call at the start of every frame.
    pub fn begin_frame(&mut self) {
        self.frames += 1;
    }

    /// `"WebGPU"`, `"WebGL2"`, a native backend's name, or `"none"`.
    #[must_use]
    pub fn backend_name(&self) -> &'static str {
        match self.backend {
            Some(wgpu::Backend::BrowserWebGpu) => "WebGPU",
            Some(wgpu::Backend::Gl) if cfg!(target_arch = "wasm32") => "WebGL2",
            Some(backend) => backend.to_str(),
            None => "none",
        }
    }
}
