//! Every limit on outside input, at the limit (accepted) and one past it
//! (refused, with a message that names the limit): links and what carries
//! them (`set()`, messages, a teacher's view), the affine stack, ghosts and
//! methods, decimals, scene files, broker packets and nicknames, and the
//! grading file.
use gimbal_app::class::protocol::{
    AnswerMessage, MAX_NICKNAME_CHARS, MAX_PACKET_BYTES, Payload, tidy_nickname,
};
use gimbal_app::class::view::follow;
use gimbal_app::cli::grade::{GradeArgs, MAX_FILE_BYTES, MAX_ROWS, grade, run};
use gimbal_app::lessons::affine::stack::MAX_FACTORS;
use gimbal_app::lessons::interp::{MAX_GHOSTS, MAX_METHODS};
use gimbal_app::link::fragment::{LinkIssue, MAX_FRAGMENT_BYTES, state_from_fragment};
use gimbal_app::link::port::Incoming;
use gimbal_app::link::scene_file::{self, MAX_BYTES as MAX_SCENE_BYTES, SceneError};
use gimbal_app::link::state::{MAX_DECIMALS, State};

/// The issues of `fragment` opened on the defaults.
fn issues(fragment: &str) -> Vec<LinkIssue> {
    state_from_fragment(&State::default(), fragment).1
}

/// A sound link of exactly `bytes` bytes: a quaternion whose last number
/// has as many zeros as it takes.
fn link_of(bytes: usize) -> String {
    let head = "lesson=quat&rotation=quat:1,0,0,0.";
    format!("{head}{}", "0".repeat(bytes - head.len()))
}

#[test]
fn a_link_is_opened_up_to_4_kib_and_refused_past() {
    let at = link_of(MAX_FRAGMENT_BYTES);
    assert_eq!(at.len(), MAX_FRAGMENT_BYTES);
    assert_eq!(issues(&at), []);
    let past = link_of(MAX_FRAGMENT_BYTES + 1);
    let refused = issues(&past);
    assert_eq!(refused.len(), 1, "{refused:?}");
    assert!(
        refused[0].message.contains("4097") && refused[0].message.contains("4096"),
        "{}",
        refused[0].message
    );
}

#[test]
fn a_state_set_or_sent_has_the_links_limit() {
    let at = link_of(MAX_FRAGMENT_BYTES);
    assert_eq!(Incoming::checked(&at), Incoming::Set(at.clone()));
    assert!(follow(&State::default(), at.as_bytes()).is_ok());
    let past = link_of(MAX_FRAGMENT_BYTES + 1);
    let Incoming::Refused(why) = Incoming::checked(&past) else {
        panic!("a state past the limit was set");
    };
    assert!(why[0].message.contains("4096"), "{why:?}");
    let why = follow(&State::default(), past.as_bytes()).expect_err("refused");
    assert!(why[0].message.contains("4096"), "{why:?}");
}

/// The message of `key`'s issue in `fragment`, or `None` without one.
fn issue_of(fragment: &str, key: &str) -> Option<String> {
    issues(fragment)
        .into_iter()
        .find(|i| i.key == key)
        .map(|i| i.message)
}

#[test]
fn a_stack_holds_16_factors() {
    let stack = |n: usize| format!("lesson=affine&stack={}", ["rotz:1"; 32][..n].join("*"));
    assert_eq!(issue_of(&stack(MAX_FACTORS), "stack"), None);
    let message = issue_of(&stack(MAX_FACTORS + 1), "stack").expect("refused");
    assert!(
        message.contains("17") && message.contains("16"),
        "{message}"
    );
}

#[test]
fn interpolation_draws_up_to_10000_ghosts_and_8_methods() {
    let ghosts = |n: usize| format!("lesson=interp&ghosts={n}");
    assert_eq!(issue_of(&ghosts(MAX_GHOSTS), "ghosts"), None);
    let message = issue_of(&ghosts(MAX_GHOSTS + 1), "ghosts").expect("refused");
    assert!(
        message.contains("10000") && message.contains("10001"),
        "{message}"
    );

    let names = [
        "slerp",
        "nlerp",
        "mlerp",
        "euler:ZYX",
        "euler:XYZ",
        "euler:zxz",
        "euler:ZXZ",
        "euler:YXY",
        "euler:xyz",
    ];
    let methods = |n: usize| format!("lesson=interp&method={}", names[..n].join(","));
    assert_eq!(issue_of(&methods(MAX_METHODS), "method"), None);
    let message = issue_of(&methods(MAX_METHODS + 1), "method").expect("refused");
    assert!(message.contains('8'), "{message}");
}

#[test]
fn numbers_show_up_to_10_decimals() {
    let decimals = |n: u8| format!("decimals={n}");
    assert_eq!(issue_of(&decimals(MAX_DECIMALS), "decimals"), None);
    let message = issue_of(&decimals(MAX_DECIMALS + 1), "decimals").expect("refused");
    assert!(
        message.contains("11") && message.contains("10"),
        "{message}"
    );
}

/// A sound scene file of exactly `bytes` bytes, padded with spaces.
fn scene_of(bytes: usize) -> String {
    let scene = r#"{"gimbal_scene": 1, "state": {"lesson": "euler"}}"#;
    format!("{scene}{}", " ".repeat(bytes - scene.len()))
}

#[test]
fn a_scene_file_is_opened_up_to_64_kib() {
    let (state, issues) =
        scene_file::open(&State::default(), &scene_of(MAX_SCENE_BYTES)).expect("opened");
    assert_eq!((state.lesson.as_str(), issues.len()), ("euler", 0));
    let refused =
        scene_file::open(&State::default(), &scene_of(MAX_SCENE_BYTES + 1)).expect_err("refused");
    assert_eq!(refused, SceneError::TooLarge(MAX_SCENE_BYTES + 1));
    assert!(refused.to_string().contains("65536"), "{refused}");
}

/// A student's answer packet of exactly `bytes` bytes.
fn answer_packet(bytes: usize) -> String {
    let message = AnswerMessage {
        round: 1,
        exercise: gimbal_math::exercise::ExerciseId::QuatOf,
        seed: 3,
        answer: String::new(),
        correct: false,
        diagnosis: None,
        nickname: None,
    };
    let empty = message.to_json();
    let answer = "1".repeat(bytes - empty.len());
    AnswerMessage { answer, ..message }.to_json()
}

#[test]
fn a_broker_packet_is_read_up_to_8_kib_and_dropped_past() {
    let at = answer_packet(MAX_PACKET_BYTES);
    assert_eq!(at.len(), MAX_PACKET_BYTES);
    assert!(AnswerMessage::from_json(&at).is_some());
    assert_eq!(
        AnswerMessage::from_json(&answer_packet(MAX_PACKET_BYTES + 1)),
        None
    );
}

#[test]
fn a_nickname_keeps_24_characters() {
    let name = "Zoë".repeat(10);
    let kept = tidy_nickname(&name).expect("a nickname");
    assert_eq!(kept.chars().count(), MAX_NICKNAME_CHARS);
    assert_eq!(
        tidy_nickname(&kept),
        Some(kept.clone()),
        "at the limit, kept whole"
    );
}

/// A grading file of `rows` rows, each one a bad row (cheap to judge).
fn grading_file(rows: usize) -> String {
    let mut csv = String::from("student,link,answer\n");
    for _ in 0..rows {
        csv.push_str("s,x,1\n");
    }
    csv
}

#[test]
fn a_grading_file_holds_150000_rows() {
    let (_, bad) = grade(&grading_file(MAX_ROWS), false).expect("graded");
    assert_eq!(bad.len(), MAX_ROWS);
    let refused = grade(&grading_file(MAX_ROWS + 1), false).expect_err("refused");
    assert!(refused.contains("150000"), "{refused}");
}

#[test]
fn a_grading_file_past_32_mib_is_not_read() {
    let dir = std::env::temp_dir().join(format!("gimbal-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let file = dir.join("huge.csv");
    // Sparse: the size is set, nothing is written.
    std::fs::File::create(&file)
        .and_then(|f| f.set_len(MAX_FILE_BYTES + 1))
        .expect("a large file");
    let refused = run(&GradeArgs {
        file: file.clone(),
        json: false,
    })
    .expect_err("refused");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(refused.contains(&MAX_FILE_BYTES.to_string()), "{refused}");
}
