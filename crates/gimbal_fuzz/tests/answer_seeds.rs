//! The `answer` target's seeds are every exercise's right answer and the
//! answer of each mistake it diagnoses, for three seeds each, in the
//! target's layout (exercise, seed, text). Made from the exercises
//! themselves, so they follow them: `UPDATE_SEEDS=1` writes them anew.

use gimbal_math::exercise::{Exercise, ExerciseId, answer_text};
use std::collections::BTreeMap;
use std::path::Path;

/// The seeds' files, by name.
fn expected() -> BTreeMap<String, Vec<u8>> {
    let mut files = BTreeMap::new();
    for (index, id) in ExerciseId::ALL.into_iter().enumerate() {
        for seed in 1..=3_u16 {
            let exercise = Exercise::new(id, u32::from(seed));
            let mut texts = vec![("right".to_owned(), exercise.expected_text())];
            for (diagnosis, answer) in exercise.mistakes() {
                texts.push((
                    diagnosis.code().to_owned(),
                    answer_text(&answer, exercise.form()),
                ));
            }
            for (what, text) in texts {
                let [high, low] = seed.to_be_bytes();
                let mut input = vec![u8::try_from(index).expect("17 exercises"), high, low];
                input.extend_from_slice(text.as_bytes());
                files.insert(format!("{id}-{seed}-{what}"), input);
            }
        }
    }
    files
}

#[test]
fn answer_seeds_are_the_exercises_own() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("seeds/answer");
    let expected = expected();
    if std::env::var_os("UPDATE_SEEDS").is_some() {
        let _ = std::fs::remove_dir_all(&folder);
        std::fs::create_dir_all(&folder).expect("the seeds' folder");
        for (name, bytes) in &expected {
            std::fs::write(folder.join(name), bytes).expect("a seed written");
        }
    }
    let mut found = BTreeMap::new();
    for entry in std::fs::read_dir(&folder).expect("seeds/answer (UPDATE_SEEDS=1 writes it)") {
        let path = entry.expect("an entry").path();
        let name = path
            .file_name()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        found.insert(name, std::fs::read(&path).expect("a seed read"));
    }
    assert!(
        found == expected,
        "seeds/answer is out of date: run with UPDATE_SEEDS=1"
    );
}
