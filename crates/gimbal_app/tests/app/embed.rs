//! The app inside another page: what its link port hands in and out, the
//! chrome of `controls: none`, a state refused whole, and an embed out of
//! view that stops animating. (The browser tests drive the same through
//! `gimbal-embed.js`.)

use crate::common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::link::port::{Incoming, LinkPort};
use gimbal_app::{AppOptions, Controls, GimbalApp};
use std::cell::RefCell;
use std::rc::Rc;

/// What a host page sees of an embed.
#[derive(Default)]
struct Host {
    incoming: Option<Incoming>,
    published: Vec<String>,
    on_screen: bool,
    /// How much larger than laid out the page shows the embed (a scaled slide).
    visual_scale: f32,
}

struct TestPort(Rc<RefCell<Host>>);

impl LinkPort for TestPort {
    fn take_incoming(&mut self) -> Option<Incoming> {
        self.0.borrow_mut().incoming.take()
    }

    fn publish(&mut self, link: &str) {
        self.0.borrow_mut().published.push(link.to_owned());
    }

    fn on_screen(&self) -> bool {
        self.0.borrow().on_screen
    }

    fn visual_scale(&self) -> f32 {
        self.0.borrow().visual_scale
    }
}

const FOLDER: &str = "https://course.example/gimbal/";

/// An embed of `controls` on `link`, in a 480 × 320 box (the whole lab:
/// 1280 × 800), and what its host sees.
fn embed(controls: Controls, link: &str) -> (Harness<'static, GimbalApp>, Rc<RefCell<Host>>) {
    let size = if controls == Controls::Full {
        egui::vec2(1280.0, 800.0)
    } else {
        egui::vec2(480.0, 320.0)
    };
    let host = Rc::new(RefCell::new(Host {
        on_screen: true,
        visual_scale: 1.0,
        ..Host::default()
    }));
    let port = Rc::clone(&host);
    let link = link.to_owned();
    let h = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GimbalApp::new(
                cc,
                AppOptions {
                    controls,
                    app_folder: Some(FOLDER.into()),
                    link: Some(link),
                    ..AppOptions::default()
                },
            );
            app.set_port(Box::new(TestPort(port)));
            app
        });
    (h, host)
}

#[test]
fn controls_none_is_the_view_and_open_in_gimbal_beside_the_app() {
    let (mut h, _) = embed(Controls::None, "lesson=euler&rotation=euler:ZYX:10,20,30");
    h.run();
    assert!(
        h.query_by_label("Euler angles").is_none(),
        "no lesson window"
    );
    let view = h.state().viewport_rects().0[0];
    assert!(view.width() >= 479.0 && view.height() >= 319.0);
    h.get_by_label("Open in Gimbal ↗").click();
    h.step();
    let opened = common::opened_url(&h).url;
    assert_eq!(opened, format!("{FOLDER}index.html#{}", h.state().link()));
}

#[test]
fn an_embed_on_a_scaled_slide_draws_at_the_scale_it_is_seen() {
    // The page shows the canvas 1.37 times its layout size (reveal.js at
    // 1600 × 1000) and sizes its pixels so: the view zooms by as much, so
    // that its points stay the box's and its type is sharp.
    let (mut h, host) = embed(Controls::Compact, "lesson=matrix");
    h.run();
    assert!((h.ctx.zoom_factor() - 1.0).abs() < 1e-4);
    host.borrow_mut().visual_scale = 1.37;
    h.run();
    assert!(
        (h.ctx.zoom_factor() - 1.37).abs() < 1e-4,
        "{}",
        h.ctx.zoom_factor()
    );
    // With the lesson's own scale too, the two multiply.
    h.state_mut().state_mut().ui_scale = 1.5;
    h.run();
    assert!(
        (h.ctx.zoom_factor() - 1.37 * 1.5).abs() < 1e-3,
        "{}",
        h.ctx.zoom_factor()
    );
    host.borrow_mut().visual_scale = 0.8;
    h.state_mut().state_mut().ui_scale = 1.0;
    h.run();
    assert!(
        (h.ctx.zoom_factor() - 0.8).abs() < 1e-4,
        "{}",
        h.ctx.zoom_factor()
    );
}

#[test]
fn the_smallest_box_keeps_its_corners_apart() {
    let host = Rc::new(RefCell::new(Host {
        on_screen: true,
        visual_scale: 1.0,
        ..Host::default()
    }));
    let port = Rc::clone(&host);
    let mut h = Harness::builder()
        .with_size(egui::vec2(320.0, 240.0))
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GimbalApp::new(
                cc,
                AppOptions {
                    controls: Controls::Compact,
                    link: Some("lesson=rodrigues".into()),
                    ..AppOptions::default()
                },
            );
            app.set_port(Box::new(TestPort(port)));
            app
        });
    h.run();
    let open = h.get_by_label("Gimbal ↗").rect();
    let lesson = h.get_by_label("Axis and angle").rect();
    assert!(
        lesson.max.x < open.min.x,
        "the corners overlap: {lesson:?} and {open:?}"
    );
    h.snapshot_options("embed_320x240", &common::snapshot_options());
}

#[test]
fn a_bad_state_is_refused_whole_and_shown_and_a_good_one_applies() {
    let (mut h, host) = embed(Controls::Compact, "lesson=euler");
    h.run();
    let before = h.state().link();
    host.borrow_mut().incoming = Some(Incoming::checked(
        "lesson=quat&rotation=euler:ZYX:10,20,30&decimals=99",
    ));
    h.run();
    assert_eq!(
        h.state().link(),
        before,
        "nothing of a refused state applies"
    );
    assert!(h.state().issues_refused());
    h.get_by_label_contains("This state was not applied");
    h.get_by_label_contains("`decimals`");

    host.borrow_mut().incoming = Some(Incoming::checked("lesson=quat&rotation=euler:ZYX:10,20,30"));
    h.run();
    assert_eq!(h.state().state().lesson, "quat");
    assert!(h.query_by_label_contains("`decimals`").is_none());
    // The host set it: that is no change to tell the host of.
    assert!(
        host.borrow().published.is_empty(),
        "{:?}",
        host.borrow().published
    );

    // A change made in the embed is published, once.
    h.state_mut().state_mut().decimals = 2;
    h.run();
    let published = host.borrow().published.clone();
    assert_eq!(published, vec![h.state().link()]);
}

#[test]
fn an_embed_out_of_view_draws_no_animation_frames() {
    let (mut h, host) = embed(Controls::Full, "lesson=interp");
    h.run();
    host.borrow_mut().on_screen = false;
    h.get_by_label("Play").click();
    for _ in 0..3 {
        h.step();
    }
    // Playing, yet it settles: nothing asks for the next frame.
    assert!(h.state().live().lessons.interp.play.is_some());
    let steps = h.try_run().expect("an embed out of view stops drawing");
    assert!(steps <= 3, "{steps} frames");
    // Back in view, it animates again.
    host.borrow_mut().on_screen = true;
    h.state_mut().state_mut().decimals = 3;
    assert!(
        h.try_run().is_err(),
        "a playing embed in view keeps drawing"
    );
}
