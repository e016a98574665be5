//! Frame time of the interpolation lesson with 100, 1 000 and 10 000 ghosts:
//! the lesson's own view (slerp, one viewport of 1280 × 800), built and drawn
//! as the app does each frame, on whatever adapter wgpu finds (lavapipe on
//! the CI machine), waiting for the GPU after each frame. Two cases: playing
//! (t moves, the path and so the ghosts stay: nothing to upload) and a key
//! being dragged (the path changes every frame: every ghost uploaded).
//! `cargo xtask bench` runs it; it prints, never asserts.

// The headless GPU is native only; on wasm32 (clippy's second pass) the
// bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    native::run();
}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use gimbal_app::lessons::interp::InterpLesson;
    use gimbal_app::lessons::{Lesson as _, Live};
    use gimbal_app::link::state::State;
    use gimbal_math::interpolate::Method;
    use gimbal_math::spec::RotationSpec;
    use gimbal_render::headless::HeadlessGpu;
    use gimbal_render::{SceneRenderer, SceneTarget};
    use std::time::Instant;

    /// The view's size: 1280 × 800, or `--size WxH` (a smaller view shows
    /// how much of the time is filling pixels).
    fn size() -> [u32; 2] {
        let args: Vec<String> = std::env::args().collect();
        args.windows(2)
            .find(|w| w[0] == "--size")
            .and_then(|w| w[1].split_once('x'))
            .and_then(|(w, h)| Some([w.parse().ok()?, h.parse().ok()?]))
            .unwrap_or([1280, 800])
    }
    /// The key at t = 1: a turn by `deg` about (1, 1, 0.5).
    fn to(deg: f64) -> RotationSpec {
        RotationSpec::AxisAngle {
            axis: glam::DVec3::new(1.0, 1.0, 0.5),
            angle_deg: deg,
        }
    }

    /// The lesson with slerp alone and `ghosts` ghosts.
    fn lesson_state(ghosts: usize) -> State {
        let mut state = State {
            lesson: "interp".into(),
            ..State::default()
        };
        state.lessons.interp.methods = vec![Method::Slerp];
        state.lessons.interp.ghosts = ghosts;
        state.lessons.interp.to = to(120.0);
        state
    }

    /// Milliseconds of CPU per playing frame before the GPU: the lesson's
    /// view and its instances (what the renderer uploads or compares).
    fn cpu_ms(ghosts: usize) -> f64 {
        let mut state = lesson_state(ghosts);
        let runs = 20;
        let start = Instant::now();
        for i in 0..runs {
            state.lessons.interp.t = f64::from(i) / f64::from(runs);
            let view = InterpLesson.views(&state, &Live::default(), true).remove(0);
            std::hint::black_box(view.scene.draw_list());
        }
        start.elapsed().as_secs_f64() * 1e3 / f64::from(runs)
    }

    /// Frames measured: at least 3, at most 40, and no more once 2 s have gone.
    const MAX_FRAMES: u32 = 40;

    /// Mean milliseconds per frame, and the last frame's ghost upload in bytes.
    fn frames(
        gpu: &HeadlessGpu,
        renderer: &mut SceneRenderer,
        ghosts: usize,
        path_changes: bool,
    ) -> (f64, u64) {
        let mut target = SceneTarget::new(&gpu.device, size());
        let mut state = lesson_state(ghosts);
        let camera = state.camera.orbit();
        let mut draw = |state: &State| {
            let view = InterpLesson.views(state, &Live::default(), true).remove(0);
            let stats = gpu.draw(renderer, &mut target, &view.scene, &camera);
            gpu.device
                .poll(wgpu::PollType::wait_indefinitely())
                .expect("the GPU finishes");
            stats
        };
        draw(&state);
        let start = Instant::now();
        let mut uploaded = 0;
        let mut frames = 0;
        while frames < 3 || (frames < MAX_FRAMES && start.elapsed().as_secs_f64() < 2.0) {
            let f = f64::from(frames) / f64::from(MAX_FRAMES);
            frames += 1;
            state.lessons.interp.t = f;
            if path_changes {
                state.lessons.interp.to = to(120.0 + 10.0 * f);
            }
            uploaded = draw(&state).ghost_bytes_written;
        }
        (
            start.elapsed().as_secs_f64() * 1e3 / f64::from(frames),
            uploaded,
        )
    }

    pub fn run() {
        let gpu = match HeadlessGpu::new() {
            Ok(gpu) => gpu,
            Err(err) => {
                eprintln!("ghost_frames: {err}");
                std::process::exit(1);
            }
        };
        let mut renderer = SceneRenderer::new(&gpu.device);
        println!(
            "interpolation lesson, one {}×{} view on {} ({:?}), mean of 3 to {MAX_FRAMES} frames:",
            size()[0],
            size()[1],
            gpu.adapter_info.name,
            gpu.adapter_info.backend
        );
        println!(
            "{:>8} {:>14} {:>10} {:>12} {:>14} {:>12} {:>14}",
            "ghosts",
            "playing (ms)",
            "CPU (ms)",
            "µs / ghost",
            "uploaded (B)",
            "dragged (ms)",
            "uploaded (B)"
        );
        let (base, _) = frames(&gpu, &mut renderer, 0, false);
        println!(
            "{:>8} {base:>14.2} {:>10.2} {:>12} {:>14} {:>12} {:>14}",
            0,
            cpu_ms(0),
            "",
            0,
            "",
            ""
        );
        for ghosts in [100, 1_000, 10_000] {
            let (playing, still) = frames(&gpu, &mut renderer, ghosts, false);
            let (dragged, moved) = frames(&gpu, &mut renderer, ghosts, true);
            let per_ghost = (playing - base) * 1e3 / ghosts as f64;
            let cpu = cpu_ms(ghosts);
            println!(
                "{ghosts:>8} {playing:>14.2} {cpu:>10.2} {per_ghost:>12.3} {still:>14} {dragged:>12.2} {moved:>14}"
            );
        }
        println!(
            "(µs / ghost: the playing frame's time above the 0-ghost frame, per ghost; it should not grow with the count.\n CPU: the lesson's view and its instances, of the playing frame; the rest is the GPU's.)"
        );
    }
}
