//! The short pass `cargo xtask test` runs of every fuzz target: each kept
//! input (seeds from the tests' cases, past findings), then mutations of
//! them from a fixed seed. The coverage-guided search is `cargo xtask fuzz`.

use gimbal_fuzz::mutate::Mutator;
use gimbal_fuzz::{kept_inputs, target, text};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Mutated inputs per target: a second or two each in the tests' build.
const MUTATIONS: usize = 4000;

fn short_pass(name: &str) {
    let target = target(name).expect("a target of that name");
    let kept = kept_inputs(name);
    assert!(!kept.is_empty(), "{name} has no seeds in seeds/{name}/");
    for (file, input) in &kept {
        let ran = catch_unwind(AssertUnwindSafe(|| (target.run)(input)));
        assert!(
            ran.is_ok(),
            "{name}: the kept input {file} broke it: {:?}",
            text(input)
        );
    }
    let pool: Vec<Vec<u8>> = kept.into_iter().map(|(_, input)| input).collect();
    let mut mutator = Mutator::new(0x5EED ^ name.len() as u64);
    for i in 0..MUTATIONS {
        let input = mutator.mutate(&pool[i % pool.len()], &pool);
        let ran = catch_unwind(AssertUnwindSafe(|| (target.run)(&input)));
        assert!(
            ran.is_ok(),
            "{name}: mutation {i} broke it (keep it as a regression): {:?}",
            text(&input)
        );
    }
}

macro_rules! short_passes {
    ($($name:ident),* $(,)?) => {
        $(#[test]
        fn $name() {
            short_pass(stringify!($name));
        })*

        #[test]
        fn every_target_has_a_short_pass() {
            let mut tested = vec![$(stringify!($name)),*];
            let mut targets: Vec<_> = gimbal_fuzz::TARGETS.iter().map(|t| t.name).collect();
            tested.sort_unstable();
            targets.sort_unstable();
            assert_eq!(tested, targets);
        }
    };
}

short_passes!(
    rotation_spec,
    transform_spec,
    library_printing,
    affine_stack,
    number,
    link,
    view_lesson,
    embed_set,
    scene_file,
    answer,
    grading_csv,
    class_payload,
    class_state,
    class_topic,
);
