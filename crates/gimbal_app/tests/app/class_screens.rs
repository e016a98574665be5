//! Class mode as it looks: the teacher's window with a class cloud on a
//! laptop and on a projector, the student's badge on a phone, following and
//! exploring, in English and German; nothing cut off or on top of another.
use crate::common;

use egui_kittest::Harness;
use gimbal_app::GimbalApp;
use gimbal_app::class::Role;
use gimbal_app::class::broker::MemoryNetwork;
use gimbal_app::class::room::RoomCode;
use gimbal_app::words::Lang;
use gimbal_math::exercise::{Exercise, ExerciseId};

fn network() -> MemoryNetwork {
    let network = MemoryNetwork::default();
    network.0.borrow_mut().teacher_password = Some("pw".into());
    network
}

fn on(
    network: &MemoryNetwork,
    size: egui::Vec2,
    lang: Lang,
    link: &str,
) -> Harness<'static, GimbalApp> {
    let mut h = common::app(size, lang, link);
    h.state_mut().set_class_network(Box::new(network.clone()));
    h.run();
    h
}

fn teacher_role<'h>(
    h: &'h mut Harness<'static, GimbalApp>,
) -> &'h mut gimbal_app::class::teacher::Teacher {
    match &mut h.state_mut().class_mut().role {
        Some(Role::Teacher(teacher)) => teacher,
        _ => panic!("not teaching"),
    }
}

/// A teacher on the Euler lesson who asked `euler-angles` of five students:
/// three right, two with the angles in the reverse order or wrong.
fn class_with_answers(
    size: egui::Vec2,
    lang: Lang,
    link: &str,
) -> (Harness<'static, GimbalApp>, RoomCode) {
    let network = network();
    let mut t = on(&network, size, lang, link);
    let ctx = t.ctx.clone();
    let room = RoomCode::parse("K7Q2XZ").expect("a room");
    t.state_mut().class_mut().teach_room(room, "pw", &ctx);
    t.state_mut().class_mut().window.open = true;
    t.run();
    let room = teacher_role(&mut t).room;
    let id = ExerciseId::parse("euler-angles").expect("an id");
    teacher_role(&mut t).ask_seeded(id, false, 4711);
    let seed = teacher_role(&mut t).ask.expect("asked").seed;
    t.state_mut().state_mut().exercise = Some(gimbal_app::link::state::ExerciseChoice {
        id,
        seed: Some(seed),
    });
    t.run();
    let exercise = Exercise::new(id, seed);
    let right = exercise.expected_text();
    let numbers: Vec<f64> = right
        .split(',')
        .filter_map(|x| x.trim().parse().ok())
        .collect();
    let reversed = format!("{}, {}, {}", numbers[2], numbers[1], numbers[0]);
    let answers = [
        right.clone(),
        right.clone(),
        right,
        reversed,
        "10, 80, -35".to_owned(),
    ];
    let mut students: Vec<_> = answers
        .iter()
        .map(|_| {
            let mut s = on(
                &network,
                egui::vec2(390.0, 844.0),
                Lang::En,
                &format!("room={room}"),
            );
            s.run();
            s
        })
        .collect();
    t.run();
    for (s, answer) in students.iter_mut().zip(&answers) {
        s.run();
        let verdict = exercise.check_text(answer).expect("an answer");
        s.state_mut()
            .class_mut()
            .answered(&gimbal_app::exercises::AnswerEvent {
                exercise: id,
                seed,
                answer: answer.clone(),
                correct: verdict.correct,
                diagnosis: verdict.diagnosis.map(|d| d.code()),
                attempts: 1,
            });
    }
    t.run();
    t.run();
    let tally = teacher_role(&mut t).tally();
    assert_eq!((tally.answered, tally.correct), (5, 3));
    (t, room)
}

fn assert_tidy(h: &Harness<'static, GimbalApp>) {
    assert_eq!(common::cut_off(h), Vec::<String>::new());
}

#[test]
fn teacher_window_with_a_class_cloud_on_a_laptop() {
    let (mut t, _) = class_with_answers(
        egui::vec2(1280.0, 800.0),
        Lang::En,
        "lesson=euler&theme=light",
    );
    t.run();
    t.snapshot_options("class_teacher_laptop", &common::snapshot_options());
}

#[test]
fn teacher_window_on_a_projector_in_german() {
    let (mut t, _) = class_with_answers(
        egui::vec2(1920.0, 1080.0),
        Lang::De,
        "lesson=euler&theme=light&present=1&lang=de",
    );
    t.run();
    t.snapshot_options("class_teacher_projector_de", &common::snapshot_options());
}

/// A student's phone in `lang`, in the room of a teacher who showed the
/// Euler lesson; `explore` turns the view first.
fn student_phone(lang: Lang, explore: bool) -> Harness<'static, GimbalApp> {
    let network = network();
    let mut t = on(
        &network,
        egui::vec2(1280.0, 800.0),
        Lang::En,
        "lesson=euler&rotation=euler:ZYX:30,20,10",
    );
    let ctx = t.ctx.clone();
    let room = RoomCode::parse("K7Q2XZ").expect("a room");
    t.state_mut().class_mut().teach_room(room, "pw", &ctx);
    t.run();
    t.run();
    let room = teacher_role(&mut t).room;
    let mut s = on(
        &network,
        egui::vec2(390.0, 844.0),
        lang,
        &format!("room={room}&theme=light"),
    );
    s.run();
    s.run();
    assert_eq!(s.state().state().lesson, "euler");
    if explore {
        s.key_press(egui::Key::R);
        s.run();
        assert!(s.state().class().student().is_some_and(|s| s.exploring));
    }
    s.run();
    assert_tidy(&s);
    s
}

#[test]
fn student_phone_following() {
    let mut s = student_phone(Lang::En, false);
    s.snapshot_options("class_student_phone_following", &common::snapshot_options());
}

#[test]
fn student_phone_exploring_in_german() {
    let mut s = student_phone(Lang::De, true);
    s.snapshot_options(
        "class_student_phone_exploring_de",
        &common::snapshot_options(),
    );
}
