//! `gimbal exercise list | show | check`: the exercises for teachers, their
//! solutions, and one answer judged as the app judges it.

use super::json;
use crate::words::{exercises, feedback};
use gimbal_math::exercise::{Exercise, ExerciseId, Off, Verdict, answer_text, parse_seed};
use serde_json::{Map, Value, json};

/// The exercise subcommands.
#[derive(Clone, Debug, PartialEq, clap::Subcommand)]
pub enum ExerciseCommand {
    /// Every exercise: its id, lessons and title
    List {
        /// One JSON array instead of a table
        #[arg(long)]
        json: bool,
    },
    /// An exercise's prompt, given data and expected answer
    Show {
        /// The exercise's id (see `gimbal exercise list`)
        #[arg(value_parser = exercise_id)]
        id: ExerciseId,
        /// Which variant: a whole number from 0 to 4294967295
        #[arg(long, value_parser = seed, allow_hyphen_values = true)]
        seed: u32,
        /// One JSON object
        #[arg(long)]
        json: bool,
    },
    /// Judge an answer: exit 0 right or wrong, 2 when it is malformed
    Check {
        /// The exercise's id
        #[arg(value_parser = exercise_id)]
        id: ExerciseId,
        /// Which variant
        #[arg(long, value_parser = seed, allow_hyphen_values = true)]
        seed: u32,
        /// The answer as the student typed it, e.g. '30, 45, -60' (quote it)
        #[arg(long, allow_hyphen_values = true)]
        answer: String,
        /// One JSON object {correct, diagnosis, message, off}
        #[arg(long)]
        json: bool,
    },
}

/// An exercise id, for clap.
pub(crate) fn exercise_id(text: &str) -> Result<ExerciseId, String> {
    ExerciseId::parse(text).map_err(|e| e.to_string())
}

/// A seed, for clap.
pub(crate) fn seed(text: &str) -> Result<u32, String> {
    parse_seed(text).map_err(|e| e.to_string())
}

/// What `exercise list --json` writes of one exercise.
fn summary(id: ExerciseId) -> Value {
    json!({
        "id": id.name(),
        "lesson": id.lesson(),
        "lessons": id.lessons(),
        "title": exercises::text(id).title,
        "diagnoses": id.diagnoses(),
    })
}

/// `exercise show --json`: the prompt, the given data by name (each in the
/// text format), the expected answer in the asked form, the hint and the link.
#[must_use]
pub fn show_json(exercise: &Exercise) -> Value {
    let id = exercise.id();
    let given: Map<String, Value> = exercise
        .given()
        .into_iter()
        .map(|g| (g.name.to_owned(), Value::String(g.value.to_string())))
        .collect();
    json!({
        "id": id.name(),
        "lesson": id.lesson(),
        "seed": exercise.seed(),
        "title": exercises::text(id).title,
        "prompt": exercises::text(id).prompt,
        "given": given,
        "form": feedback::form(exercise.form()),
        "answer": exercise.expected_text(),
        "hint": exercises::text(id).hint,
        "link": exercise.link(),
    })
}

/// A verdict as `exercise check --json` and `grade --json` write it.
#[must_use]
pub fn verdict_json(verdict: &Verdict) -> Value {
    let (off, unit) = match verdict.off {
        Some(Off::Degrees(d)) => (json!(d), json!("degrees")),
        Some(Off::Distance(d)) => (json!(d), json!("distance")),
        None => (Value::Null, Value::Null),
    };
    json::without_negative_zeros(json!({
        "correct": verdict.correct,
        "diagnosis": verdict.diagnosis.map(|d| d.code()),
        "message": feedback::verdict(verdict),
        "off": off,
        "off_unit": unit,
    }))
}

/// Runs an exercise subcommand; its output, or the message for standard error.
///
/// # Errors
/// A malformed answer, or one of another form than the one asked.
pub fn run(command: &ExerciseCommand) -> Result<String, String> {
    match command {
        ExerciseCommand::List { json: true } => {
            Ok(Value::Array(ExerciseId::ALL.map(summary).to_vec()).to_string())
        }
        ExerciseCommand::List { json: false } => Ok(ExerciseId::ALL
            .iter()
            .map(|id| {
                format!(
                    "{:<20} {:<28} {}",
                    id.name(),
                    id.lessons().join(","),
                    exercises::text(*id).title
                )
            })
            .collect::<Vec<_>>()
            .join("\n")),
        ExerciseCommand::Show { id, seed, json } => {
            let exercise = Exercise::new(*id, *seed);
            if *json {
                return Ok(show_json(&exercise).to_string());
            }
            let words = exercises::text(*id);
            let mut lines = vec![
                format!(
                    "{} (seed {seed}, lesson {}): {}",
                    id.name(),
                    id.lesson(),
                    words.title
                ),
                words.prompt.to_owned(),
            ];
            lines.extend(
                exercise
                    .given()
                    .iter()
                    .map(|g| format!("  {} = {}", g.name, g.value)),
            );
            lines.push(format!("Answer: {}", exercise.expected_text()));
            Ok(lines.join("\n"))
        }
        ExerciseCommand::Check {
            id,
            seed,
            answer,
            json,
        } => {
            let exercise = Exercise::new(*id, *seed);
            let verdict = exercise
                .check_text(answer)
                .map_err(|e| feedback::answer_error(&e))?;
            if *json {
                return Ok(verdict_json(&verdict).to_string());
            }
            let mut text = feedback::verdict(&verdict);
            if !verdict.correct {
                text.push_str(&format!(
                    "\nExpected: {}",
                    answer_text(&exercise.expected(), exercise.form())
                ));
            }
            Ok(text)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::tests::subcommand;

    fn exercise(args: &[&str]) -> Result<String, String> {
        match subcommand("exercise", args).map_err(|e| e.to_string())? {
            crate::cli::Command::Exercise { command } => run(&command),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn list_names_every_exercise() {
        let table = exercise(&["list"]).expect("lists");
        assert_eq!(table.lines().count(), ExerciseId::ALL.len());
        let all: Value =
            serde_json::from_str(&exercise(&["list", "--json"]).expect("lists")).expect("JSON");
        assert_eq!(all[6]["id"], "euler-angles");
        assert_eq!(all[6]["lesson"], "euler");
        assert_eq!(all[16]["lessons"].as_array().map(Vec::len), Some(4));
    }

    #[test]
    fn show_gives_the_data_and_the_answer_that_check_accepts() {
        let shown: Value = serde_json::from_str(
            &exercise(&["show", "euler-angles", "--seed", "3", "--json"]).expect("shows"),
        )
        .expect("JSON");
        for key in ["id", "lesson", "seed", "prompt", "given", "answer"] {
            assert!(!shown[key].is_null(), "{key}: {shown}");
        }
        assert!(
            shown["given"]["rotation"]
                .as_str()
                .expect("a spec")
                .starts_with("matrix:")
        );
        assert!(shown["given"]["convention"].is_string());
        let answer = shown["answer"].as_str().expect("text");
        let verdict: Value = serde_json::from_str(
            &exercise(&[
                "check",
                "euler-angles",
                "--seed",
                "3",
                "--answer",
                answer,
                "--json",
            ])
            .expect("judged"),
        )
        .expect("JSON");
        assert_eq!(verdict["correct"], true);
        assert_eq!(verdict["diagnosis"], Value::Null);
    }

    #[test]
    fn a_wrong_answer_is_judged_and_a_malformed_one_refused() {
        let e = Exercise::new(ExerciseId::QuatOf, 1);
        let q = e.expected().numbers().to_vec();
        let scalar_last = format!("{},{},{},{}", q[1], q[2], q[3], q[0]);
        let verdict: Value = serde_json::from_str(
            &exercise(&[
                "check",
                "quat-of",
                "--seed",
                "1",
                "--answer",
                &scalar_last,
                "--json",
            ])
            .expect("judged"),
        )
        .expect("JSON");
        assert_eq!(verdict["correct"], false);
        assert_eq!(verdict["diagnosis"], "scalar_last");
        assert!(
            verdict["message"]
                .as_str()
                .expect("text")
                .contains("w comes first")
        );
        assert_eq!(verdict["off_unit"], "degrees");
        let refused = exercise(&["check", "quat-of", "--seed", "1", "--answer", "1,2"])
            .expect_err("malformed");
        assert!(refused.contains("4 numbers w, x, y, z"), "{refused}");
        let other_kind = exercise(&[
            "check",
            "quat-of",
            "--seed",
            "1",
            "--answer",
            "matrix:1,0,0,0,1,0,0,0,1",
        ])
        .expect_err("another kind");
        assert!(
            other_kind.contains("converting is the exercise"),
            "{other_kind}"
        );
    }

    #[test]
    fn bad_ids_and_seeds_are_clap_errors() {
        let e =
            subcommand("exercise", &["show", "euler-angle", "--seed", "1"]).expect_err("bad id");
        assert!(e.to_string().contains("no exercise `euler-angle`"), "{e}");
        assert_eq!(e.exit_code(), 2);
        let e = subcommand("exercise", &["show", "euler-angles", "--seed", "-4"])
            .expect_err("bad seed");
        assert!(e.to_string().contains("not a whole number"), "{e}");
        assert_eq!(e.exit_code(), 2);
    }
}
