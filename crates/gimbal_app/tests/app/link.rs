//! The link grammar: state → fragment → state is the identity, and every
//! malformed fragment is reported, key by key, without a panic.

use gimbal_app::lessons::LESSONS;
use gimbal_app::link::current_rotation::CurrentRotation;
use gimbal_app::link::fragment::{MAX_FRAGMENT_BYTES, state_from_fragment, to_fragment};
use gimbal_app::link::state::{AngleUnit, CameraState, ExerciseChoice, State, ThemeChoice};
use gimbal_app::words::Lang;
use gimbal_math::euler::EulerSequence;
use gimbal_math::exercise::ExerciseId;
use gimbal_math::spec::RotationSpec;
use glam::DVec3;
use proptest::prelude::*;

fn finite(range: std::ops::RangeInclusive<f64>) -> impl Strategy<Value = f64> {
    range
}

fn rotation_spec() -> impl Strategy<Value = RotationSpec> {
    let quat = [
        finite(-2.0..=2.0),
        finite(-2.0..=2.0),
        finite(-2.0..=2.0),
        finite(-2.0..=2.0),
    ]
    .prop_filter("not zero", |q| q.iter().map(|c| c * c).sum::<f64>() > 1e-6)
    .prop_map(RotationSpec::Quat);
    let axis = (
        [finite(-1.0..=1.0), finite(-1.0..=1.0), finite(-1.0..=1.0)],
        finite(-720.0..=720.0),
    )
        .prop_filter("axis not zero", |(a, _)| {
            a.iter().map(|c| c * c).sum::<f64>() > 1e-6
        })
        .prop_map(|(a, angle_deg)| RotationSpec::AxisAngle {
            axis: DVec3::from_array(a),
            angle_deg,
        });
    let rotvec = [finite(-4.0..=4.0), finite(-4.0..=4.0), finite(-4.0..=4.0)]
        .prop_map(|v| RotationSpec::RotVec(DVec3::from_array(v)));
    let euler = (
        0..24_usize,
        [
            finite(-360.0..=360.0),
            finite(-360.0..=360.0),
            finite(-360.0..=360.0),
        ],
    )
        .prop_map(|(i, angles_deg)| RotationSpec::Euler {
            sequence: EulerSequence::ALL[i],
            angles_deg,
        });
    let matrix =
        [finite(-1.5..=1.5), finite(-1.5..=1.5), finite(-1.5..=1.5)].prop_map(|[a, b, c]| {
            // Any matrix, rotation or not: the matrix lesson draws it as it is.
            RotationSpec::Matrix([a, b, c, 0.0, 1.0, 0.0, c, 0.0, a])
        });
    prop_oneof![quat, axis, rotvec, euler, matrix]
}

fn state() -> impl Strategy<Value = State> {
    (
        0..LESSONS.len(),
        rotation_spec(),
        0..24_usize,
        (
            finite(-360.0..=360.0),
            finite(-89.0..=89.0),
            finite(1.5..=40.0),
        ),
        proptest::option::of([
            finite(-100.0..=100.0),
            finite(-100.0..=100.0),
            finite(-100.0..=100.0),
        ]),
        any::<bool>(),
        0..=10_u8,
        any::<bool>(),
        0..3_usize,
        0..3_usize,
        proptest::option::of((0..ExerciseId::ALL.len(), any::<u32>(), 0..4_usize)),
    )
        .prop_map(
            |(
                lesson,
                spec,
                convention,
                (az, el, dist),
                target,
                radians,
                decimals,
                present,
                theme,
                lang,
                exercise,
            )| State {
                // An exercise opens in one of its own lessons.
                lesson: exercise
                    .map_or(LESSONS[lesson].id(), |(id, _, home)| {
                        let lessons = ExerciseId::ALL[id].lessons();
                        lessons[home % lessons.len()]
                    })
                    .to_owned(),
                exercise: exercise.map(|(id, seed, _)| ExerciseChoice {
                    id: ExerciseId::ALL[id],
                    seed: Some(seed),
                }),
                rotation: CurrentRotation::from_spec(spec)
                    .expect("the strategy makes rotations or matrices"),
                convention: EulerSequence::ALL[convention],
                camera: CameraState {
                    azimuth_deg: az,
                    elevation_deg: el,
                    distance: dist,
                    target: target.unwrap_or(CameraState::HOME.target),
                },
                unit: if radians {
                    AngleUnit::Radians
                } else {
                    AngleUnit::Degrees
                },
                decimals,
                present,
                theme: [ThemeChoice::System, ThemeChoice::Light, ThemeChoice::Dark][theme],
                lang: [None, Some(Lang::En), Some(Lang::De)][lang],
                ..State::default()
            },
        )
}

proptest! {
    #[test]
    fn state_to_fragment_to_state_is_the_identity(state in state()) {
        let fragment = to_fragment(&state);
        let (back, issues) = state_from_fragment(&State::default(), &fragment);
        prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
        prop_assert_eq!(back, state);
    }

    #[test]
    fn any_text_is_handled(text in ".{0,300}") {
        let _ = state_from_fragment(&State::default(), &text);
    }

    #[test]
    fn any_key_value_soup_is_handled(
        pieces in proptest::collection::vec(("[a-z%=&#]{0,12}", "[-0-9a-zA-Z.,:%eE+]{0,24}"), 0..12)
    ) {
        let text: String = pieces.iter().map(|(k, v)| format!("{k}={v}&")).collect();
        let _ = state_from_fragment(&State::default(), &text);
    }
}

/// Each malformed fragment, the key the banner must name, and a word its
/// message must contain.
const MALFORMED: &[(&str, &str, &str)] = &[
    ("lesson=quaternions", "lesson", "none of"),
    ("lesson=", "lesson", "none of"),
    ("lesson=MATRIX", "lesson", "none of"),
    ("rotation=quat:1,0,0", "rotation", "needs 4 numbers"),
    ("rotation=quat:NaN,0,0,0", "rotation", "finite"),
    ("rotation=quat:0,0,0,0", "rotation", "zero quaternion"),
    ("rotation=axis:0,0,0,90", "rotation", "zero vector"),
    ("rotation=euler:ZQZ:1,2,3", "rotation", "not an axis"),
    ("rotation=euler:ZYX", "rotation", "euler:SEQ:a,b,c"),
    ("rotation=spin:90", "rotation", "unknown rotation kind"),
    ("rotation=quat:1e999,0,0,0", "rotation", "finite"),
    ("rotation=quat:1,0,0,x", "rotation", "`x`"),
    ("convention=ZZY", "convention", "same axis twice"),
    ("convention=XyZ", "convention", "mixes upper and lower case"),
    ("convention=ABCD", "convention", "three axis letters"),
    ("cam=1,2", "cam", "3 or 6 numbers"),
    ("cam=0,0,5,1", "cam", "3 or 6 numbers"),
    ("cam=NaN,0,5", "cam", "not a finite number"),
    ("cam=0,0,inf", "cam", "not a finite number"),
    ("cam=0,95,5", "cam", "elevation"),
    ("cam=0,0,1e300", "cam", "distance"),
    ("cam=1e9,0,5", "cam", "azimuth"),
    ("cam=0,0,5,0,0,1e6", "cam", "target"),
    ("unit=grad", "unit", "none of"),
    ("decimals=11", "decimals", "0 to 10"),
    ("decimals=-1", "decimals", "0 to 10"),
    ("decimals=2.5", "decimals", "0 to 10"),
    ("decimals=99999999999999999999", "decimals", "0 to 10"),
    ("present=yes", "present", "none of"),
    ("a11y=on", "a11y", "none of"),
    ("theme=blue", "theme", "none of"),
    ("lang=fr", "lang", "no language Gimbal speaks: en, de"),
    ("lang=DE", "lang", "no language"),
    ("zoom=2", "zoom", "not a key"),
    (
        "exercise=euler-angle",
        "exercise",
        "no exercise `euler-angle`",
    ),
    ("exercise=", "exercise", "no exercise"),
    ("exercise=quat-of&seed=x", "seed", "not a whole number"),
    (
        "exercise=quat-of&seed=4294967296",
        "seed",
        "0 to 4294967295",
    ),
    ("exercise=quat-of&seed=-3", "seed", "not a whole number"),
    ("seed=3", "seed", "belongs to an exercise"),
    ("lesson", "lesson", "no value"),
    ("lesson=matrix;rotation=quat:1,0,0,0", "lesson", "none of"),
    ("rotation=%zz", "rotation", "hexadecimal"),
    ("rotation=%E2%82", "rotation", "UTF-8"),
    ("rot%ation=1", "rot%ation", "hexadecimal"),
    ("lesson=euler&lesson=matrix", "lesson", "more than once"),
    ("compare=2", "compare", "none of"),
    ("rings=yes", "rings", "none of"),
    ("transpose=on", "transpose", "none of"),
    ("elementary=w,30", "elementary", "no axis and angle"),
    ("elementary=z", "elementary", "no axis and angle"),
    ("elementary=z,1e400", "elementary", "no axis and angle"),
];

#[test]
fn every_malformed_fragment_is_reported_by_key() {
    assert!(MALFORMED.len() >= 30);
    for (fragment, key, word) in MALFORMED {
        let (_, issues) = state_from_fragment(&State::default(), fragment);
        assert_eq!(issues.len(), 1, "{fragment}: {issues:?}");
        assert_eq!(issues[0].key, *key, "{fragment}");
        assert!(
            issues[0].message.contains(word),
            "{fragment}: `{}` lacks `{word}`",
            issues[0].message
        );
    }
}

#[test]
fn the_other_keys_still_apply() {
    let (state, issues) = state_from_fragment(
        &State::default(),
        "lesson=euler&rotation=quat:0,0,0,0&convention=zxz&decimals=77&unit=rad",
    );
    assert_eq!(issues.len(), 2, "{issues:?}");
    assert_eq!(state.lesson, "euler");
    assert_eq!(state.convention.name(), "zxz");
    assert_eq!(state.unit, AngleUnit::Radians);
    assert_eq!(state.rotation, State::default().rotation);
}

#[test]
fn lesson_settings_travel_in_the_link_only_when_changed() {
    assert!(!to_fragment(&State::default()).contains("compare"));
    let (state, issues) = state_from_fragment(
        &State::default(),
        "lesson=euler&compare=1&rings=0&transpose=1&elementary=x,-45",
    );
    assert!(issues.is_empty(), "{issues:?}");
    assert!(state.lessons.euler.compare_frames && !state.lessons.euler.show_rings);
    assert!(state.lessons.matrix.apply_transpose);
    assert_eq!(
        (
            state.lessons.matrix.elementary_axis,
            state.lessons.matrix.elementary_deg
        ),
        (0, -45.0)
    );
    let again = to_fragment(&state);
    assert!(
        again.ends_with("&transpose=1&elementary=x,-45&rings=0&compare=1"),
        "{again}"
    );
}

#[test]
fn a_fragment_over_4_kib_is_refused_whole() {
    let long = format!("lesson=euler&pad={}", "x".repeat(MAX_FRAGMENT_BYTES));
    let (state, issues) = state_from_fragment(&State::default(), &long);
    assert_eq!(issues.len(), 1);
    assert!(
        issues[0].message.contains("not opened"),
        "{}",
        issues[0].message
    );
    assert_eq!(state.lesson, State::default().lesson, "nothing applied");
}

#[test]
fn empty_and_hash_only_fragments_are_the_defaults() {
    for fragment in ["", "#", "&&", "#&"] {
        let (state, issues) = state_from_fragment(&State::default(), fragment);
        assert!(issues.is_empty(), "{fragment:?}");
        assert_eq!(state, State::default());
    }
}

mod affine {
    //! The affine lesson's keys: `stack`, `off`, `step`, `p`, `d`,
    //! `reversed`, `inverse`.

    use super::*;
    use gimbal_app::lessons::Lesson as _;
    use gimbal_app::lessons::affine::stack::{Entry, MAX_FACTORS};
    use gimbal_math::spec::TransformFactor;

    fn factor() -> impl Strategy<Value = TransformFactor> {
        let v = || [finite(-5.0..=5.0), finite(-5.0..=5.0), finite(-5.0..=5.0)];
        prop_oneof![
            v().prop_map(|a| TransformFactor::Translate(DVec3::from_array(a))),
            v().prop_map(|a| TransformFactor::Scale(DVec3::from_array(a))),
            (finite(-2.0..=2.0), finite(-2.0..=2.0))
                .prop_map(|(a, b)| TransformFactor::ShearX(a, b)),
            (finite(-2.0..=2.0), finite(-2.0..=2.0))
                .prop_map(|(a, b)| TransformFactor::ShearY(a, b)),
            (finite(-2.0..=2.0), finite(-2.0..=2.0))
                .prop_map(|(a, b)| TransformFactor::ShearZ(a, b)),
            finite(-360.0..=360.0).prop_map(TransformFactor::RotX),
            finite(-360.0..=360.0).prop_map(TransformFactor::RotY),
            finite(-360.0..=360.0).prop_map(TransformFactor::RotZ),
            rotation_spec()
                .prop_filter("a rotation", |s| s.rotation().is_ok())
                .prop_map(TransformFactor::Rotation),
        ]
    }

    proptest! {
        #[test]
        fn affine_settings_round_trip(
            factors in proptest::collection::vec((factor(), any::<bool>()), 1..8),
            step in proptest::option::of(0..8_usize),
            p in [finite(-9.0..=9.0), finite(-9.0..=9.0), finite(-9.0..=9.0)],
            d in [finite(-9.0..=9.0), finite(-9.0..=9.0), finite(-9.0..=9.0)],
            reversed in any::<bool>(),
            inverse in any::<bool>(),
        ) {
            let mut state = State { lesson: "affine".into(), ..State::default() };
            let count = factors.len();
            state.lessons.affine.stack = factors
                .into_iter()
                .map(|(factor, enabled)| Entry { factor, enabled })
                .collect();
            state.lessons.affine.shown_steps = step.map(|k| k.min(count));
            state.lessons.affine.point = p;
            state.lessons.affine.direction = d;
            state.lessons.affine.compare = reversed;
            state.lessons.affine.apply_inverse = inverse;
            let fragment = to_fragment(&state);
            let (back, issues) = state_from_fragment(&State::default(), &fragment);
            prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
            prop_assert_eq!(back.lessons.affine, state.lessons.affine);
        }
    }

    /// The issue reported for `key` when `fragment` is opened.
    fn issue_for(fragment: &str, key: &str) -> String {
        let (state, issues) = state_from_fragment(&State::default(), fragment);
        let defaults = State::default();
        if key == "stack" {
            assert_eq!(
                state.lessons.affine.stack, defaults.lessons.affine.stack,
                "{fragment}: the stack is kept"
            );
        }
        issues
            .iter()
            .find(|i| i.key == key)
            .unwrap_or_else(|| panic!("{fragment}: no issue for {key} in {issues:?}"))
            .message
            .clone()
    }

    #[test]
    fn bad_stacks_are_reported_and_the_stack_is_kept() {
        for (fragment, expected) in [
            ("lesson=affine&stack=spin:1", "spin"),
            ("lesson=affine&stack=rotz:1,2", "rotz"),
            ("lesson=affine&stack=translate:1,2", "translate"),
            ("lesson=affine&stack=rotz:NaN", "NaN"),
            ("lesson=affine&stack=rotz:1*", "empty"),
            ("lesson=affine&stack=matrix:2,0,0,0,2,0,0,0,2", "factor"),
        ] {
            let message = issue_for(fragment, "stack");
            assert!(message.contains(expected), "{fragment}: {message}");
        }
        // One factor more than a stack holds, in a link…
        let over = format!(
            "lesson=affine&stack={}",
            ["rotz:1"; MAX_FACTORS + 1].join("*")
        );
        let message = issue_for(&over, "stack");
        assert!(
            message.contains(&format!("the {MAX_FACTORS} a stack holds")),
            "{message}"
        );
        // …and a thousand, which no link can carry (4 KiB), handed to the lesson.
        let thousand = vec!["rotz:1"; 1000].join("*");
        let mut state = State::default();
        let result = gimbal_app::lessons::affine::AffineLesson
            .apply_link_key(&mut state, "stack", &thousand);
        assert!(
            matches!(result, Some(Err(ref m)) if m.contains("1000 factors")),
            "{result:?}"
        );
        let huge = format!("lesson=affine&stack={}", "rotz:1*".repeat(700));
        let (_, issues) = state_from_fragment(&State::default(), &huge);
        assert_eq!(issues.len(), 1, "refused whole: {issues:?}");
    }

    #[test]
    fn bad_affine_keys_are_reported_by_key() {
        for (fragment, key) in [
            ("lesson=affine&off=3", "off"),
            ("lesson=affine&off=x", "off"),
            ("lesson=affine&step=3", "step"),
            ("lesson=affine&step=-1", "step"),
            ("lesson=affine&p=1,2", "p"),
            ("lesson=affine&d=1,NaN,0", "d"),
            ("lesson=affine&reversed=2", "reversed"),
            ("lesson=affine&inverse=yes", "inverse"),
        ] {
            let _ = issue_for(fragment, key);
        }
        // `off` refers to the stack given in the same link, in whatever order.
        let (state, issues) = state_from_fragment(
            &State::default(),
            "off=3&stack=rotx:1*roty:2*rotz:3&lesson=affine",
        );
        assert!(issues.is_empty(), "{issues:?}");
        assert!(!state.lessons.affine.stack[2].enabled);
    }
}

mod rodrigues {
    //! The Rodrigues lesson's key: `point`.

    use super::*;

    proptest! {
        #[test]
        fn the_point_round_trips(
            p in [finite(-9.0..=9.0), finite(-9.0..=9.0), finite(-9.0..=9.0)],
            spec in rotation_spec(),
        ) {
            let mut state = State { lesson: "rodrigues".into(), ..State::default() };
            state.lessons.rodrigues.point = p;
            if state.rotation.set(spec).is_ok() {
                let fragment = to_fragment(&state);
                let (back, issues) = state_from_fragment(&State::default(), &fragment);
                prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
                prop_assert_eq!(back, state);
            }
        }
    }

    #[test]
    fn a_bad_point_is_reported_and_the_point_kept() {
        for bad in ["1,2", "1,2,3,4", "x,0,0", "NaN,0,0", "1e999,0,0", ""] {
            let (state, issues) =
                state_from_fragment(&State::default(), &format!("lesson=rodrigues&point={bad}"));
            assert_eq!(state.lessons.rodrigues, Default::default(), "{bad}");
            assert!(
                issues
                    .iter()
                    .any(|i| i.key == "point" && i.message.contains("three finite numbers")),
                "{bad}: {issues:?}"
            );
        }
    }
}

mod quat {
    //! The quaternion lesson's keys: `q2`, `v`, `orders`.

    use super::*;

    proptest! {
        #[test]
        fn quat_settings_round_trip(
            second in rotation_spec().prop_filter("a rotation", |s| s.rotation().is_ok()),
            v in [finite(-9.0..=9.0), finite(-9.0..=9.0), finite(-9.0..=9.0)],
            orders in any::<bool>(),
        ) {
            let mut state = State { lesson: "quat".into(), ..State::default() };
            state.lessons.quat.second = second;
            state.lessons.quat.vector = v;
            state.lessons.quat.both_orders = orders;
            let fragment = to_fragment(&state);
            let (back, issues) = state_from_fragment(&State::default(), &fragment);
            prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
            prop_assert_eq!(back.lessons.quat, state.lessons.quat);
        }
    }

    #[test]
    fn bad_quat_keys_are_reported_and_ignored() {
        for (fragment, key) in [
            ("lesson=quat&q2=quat:0,0,0,0", "q2"),
            ("lesson=quat&q2=spin:1", "q2"),
            ("lesson=quat&q2=matrix:2,0,0,0,1,0,0,0,1", "q2"),
            ("lesson=quat&v=1,2", "v"),
            ("lesson=quat&orders=yes", "orders"),
        ] {
            let (state, issues) = state_from_fragment(&State::default(), fragment);
            assert_eq!(state.lessons.quat, Default::default(), "{fragment}");
            assert!(
                issues.iter().any(|i| i.key == key),
                "{fragment}: {issues:?}"
            );
        }
    }
}

mod interp {
    //! The interpolation lesson's keys: `from`, `to`, `t`, `method`,
    //! `ghosts`, `overlay`.

    use super::*;
    use gimbal_app::lessons::interp::{MAX_GHOSTS, MAX_METHODS};
    use gimbal_math::interpolate::Method;

    fn method() -> impl Strategy<Value = Method> {
        let named = prop::sample::select(vec![
            "mlerp",
            "mlerp-orth",
            "qlerp",
            "nlerp",
            "slerp",
            "slerp-long",
        ])
        .prop_map(|name| Method::parse(name).expect("a method"));
        let euler = prop::sample::select(vec!["XYZ", "ZYX", "ZXZ", "zyx", "yxy"])
            .prop_map(|seq| Method::parse(&format!("euler:{seq}")).expect("a method"));
        prop_oneof![named, euler]
    }

    proptest! {
        #[test]
        fn interp_settings_round_trip(
            from in rotation_spec().prop_filter("a rotation", |s| s.rotation().is_ok()),
            to in rotation_spec().prop_filter("a rotation", |s| s.rotation().is_ok()),
            t in 0.0..=1.0_f64,
            methods in prop::collection::vec(method(), 1..=MAX_METHODS),
            ghosts in prop_oneof![Just(0_usize), 2..=MAX_GHOSTS],
            overlay in any::<bool>(),
        ) {
            let mut state = State { lesson: "interp".into(), ..State::default() };
            let s = &mut state.lessons.interp;
            s.from = from;
            s.to = to;
            s.t = t;
            let mut unique = Vec::new();
            for m in methods {
                if !unique.contains(&m) {
                    unique.push(m);
                }
            }
            s.methods = unique;
            s.ghosts = ghosts;
            s.overlay = overlay;
            let fragment = to_fragment(&state);
            let (back, issues) = state_from_fragment(&State::default(), &fragment);
            prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
            prop_assert_eq!(back.lessons.interp, state.lessons.interp);
        }
    }

    #[test]
    fn a_method_named_twice_counts_once() {
        let (state, issues) =
            state_from_fragment(&State::default(), "lesson=interp&method=slerp,nlerp,slerp");
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(state.lessons.interp.methods.len(), 2);
    }

    #[test]
    fn bad_interp_keys_are_reported_and_ignored() {
        for (fragment, key, words) in [
            ("lesson=interp&from=quat:0,0,0,0", "from", "zero quaternion"),
            ("lesson=interp&to=spin:1", "to", "unknown rotation kind"),
            ("lesson=interp&to=matrix:2,0,0,0,1,0,0,0,1", "to", ""),
            ("lesson=interp&t=1.5", "t", "from 0 to 1"),
            ("lesson=interp&t=NaN", "t", "from 0 to 1"),
            ("lesson=interp&t=", "t", "from 0 to 1"),
            ("lesson=interp&method=lerp", "method", "unknown method"),
            ("lesson=interp&method=euler:ZZX", "method", "same axis"),
            ("lesson=interp&method=", "method", "names no method"),
            ("lesson=interp&method=,,", "method", "names no method"),
            (
                "lesson=interp&method=mlerp,mlerp-orth,qlerp,nlerp,slerp,slerp-long,euler:XYZ,euler:ZYX,euler:ZXZ",
                "method",
                "at most 8",
            ),
            ("lesson=interp&ghosts=1", "ghosts", "from 2 to 10000"),
            ("lesson=interp&ghosts=10001", "ghosts", "from 2 to 10000"),
            ("lesson=interp&ghosts=-3", "ghosts", "from 2 to 10000"),
            ("lesson=interp&ghosts=1e9", "ghosts", "from 2 to 10000"),
            ("lesson=interp&overlay=2", "overlay", ""),
        ] {
            let (state, issues) = state_from_fragment(&State::default(), fragment);
            assert_eq!(state.lessons.interp, Default::default(), "{fragment}");
            assert!(
                issues
                    .iter()
                    .any(|i| i.key == key && i.message.contains(words)),
                "{fragment}: {issues:?}"
            );
        }
    }
}

#[test]
fn a11y_is_written_only_when_set_and_read_back() {
    let (state, issues) = state_from_fragment(&State::default(), "lesson=euler&a11y=1");
    assert!(issues.is_empty(), "{issues:?}");
    assert!(state.access);
    assert!(to_fragment(&state).ends_with("&a11y=1"));
    assert!(!to_fragment(&State::default()).contains("a11y"));
}

mod view {
    //! The viewing lesson's keys: `eye`, `target`, `up`, `proj`, `fovy`,
    //! `ortho`, `near`, `far`, `depth`, `trace`.

    use super::*;
    use gimbal_app::lessons::view::{Depth, Kind, Settings, Setup};

    fn vector() -> impl Strategy<Value = [f64; 3]> {
        [finite(-9.0..=9.0), finite(-9.0..=9.0), finite(-9.0..=9.0)]
    }

    proptest! {
        #[test]
        fn the_view_settings_round_trip(
            (eye, target, up) in (vector(), vector(), vector()),
            ortho in any::<bool>(),
            zero in any::<bool>(),
            fovy in 0.5..179.5_f64,
            half_height in 0.01..50.0_f64,
            near in 0.001..10.0_f64,
            depth_span in 0.001..1e4_f64,
            point in vector(),
        ) {
            let settings = Settings {
                eye,
                target,
                up,
                kind: if ortho { Kind::Orthographic } else { Kind::Perspective },
                fovy_deg: fovy,
                half_height,
                near,
                far: near + depth_span,
                depth: if zero { Depth::Zero } else { Depth::Gl },
                point,
            };
            // Only cameras there are: a link of a bad one is refused.
            prop_assume!(Setup::of(&settings).is_ok());
            let state = State {
                lesson: "view".into(),
                lessons: gimbal_app::lessons::Settings {
                    view: settings,
                    ..Default::default()
                },
                ..State::default()
            };
            let fragment = to_fragment(&state);
            let (back, issues) = state_from_fragment(&State::default(), &fragment);
            prop_assert!(issues.is_empty(), "{fragment}: {issues:?}");
            prop_assert_eq!(back, state);
        }
    }

    #[test]
    fn bad_view_keys_are_reported_by_key_and_the_rest_kept() {
        for (fragment, key, word) in [
            ("eye=1,2", "eye", "three finite numbers"),
            (
                "eye=1,1,1&target=1,1,1",
                "target",
                "the eye is at the target",
            ),
            ("up=0.3,-2.2,1.1", "up", "along the view direction"),
            ("up=0,0,0", "up", "along the view direction"),
            ("proj=fisheye", "proj", "none of"),
            ("fovy=180", "fovy", "strictly between 0 and 180"),
            ("fovy=-5", "fovy", "strictly between 0 and 180"),
            ("fovy=wide", "fovy", "strictly between 0 and 180"),
            ("ortho=0", "ortho", "positive"),
            ("near=-1", "near", "positive"),
            ("near=inf", "near", "positive"),
            ("near=2&far=1", "far", "greater than near"),
            ("far=0.1", "far", "greater than near"),
            ("depth=reversed", "depth", "none of"),
            ("trace=NaN,0,0", "trace", "three finite numbers"),
            // Good alone, bad together: checked once all keys are in.
            ("eye=0,0,0", "eye", "the eye is at the target"),
            ("eye=0,0,5", "up", "along the view direction"),
            ("near=5", "far", "greater than near"),
            ("fovy=180e-320", "fovy", "overflows"),
            ("proj=ortho&ortho=1e-320", "ortho", "overflows"),
        ] {
            let link = format!("lesson=view&{fragment}");
            let (state, issues) = state_from_fragment(&State::default(), &link);
            assert_eq!(issues.len(), 1, "{link}: {issues:?}");
            assert_eq!(issues[0].key, key, "{link}");
            assert!(
                issues[0].message.contains(word),
                "{link}: `{}` lacks `{word}`",
                issues[0].message
            );
            assert_eq!(state.lesson, "view", "{link}: the rest applies");
            assert!(Setup::of(&state.lessons.view).is_ok(), "{link}");
        }
    }
}
