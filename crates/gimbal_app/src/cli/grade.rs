//! `gimbal grade FILE.csv`: a class's answers judged as the app judges
//! them, one verdict per row, then a summary per exercise. The CSV has a
//! header line naming the columns `student`, `link` (a Gimbal link or its
//! part after `#`, holding `exercise=ID&seed=N`) and `answer`; a bad row is
//! reported by its line number on standard error and skipped.

use super::exercise::verdict_json;
use crate::link::fragment::state_from_fragment;
use crate::link::state::State;
use crate::words::feedback;
use gimbal_math::exercise::{Diagnosis, Exercise, ExerciseId};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The class list and the output's form.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct GradeArgs {
    /// The CSV file: a header line, then student,link,answer
    #[arg(value_name = "FILE.csv")]
    pub file: PathBuf,
    /// JSON lines instead of CSV
    #[arg(long)]
    pub json: bool,
}

/// The most rows a file may hold: a lecture hall's answers (500 students,
/// every exercise, three tries each) fit six times over. A larger file is
/// refused whole rather than graded in part.
pub const MAX_ROWS: usize = 150_000;

/// The largest file read (a row is rarely over 100 bytes).
pub const MAX_FILE_BYTES: u64 = 32 * 1024 * 1024;

/// One judged row.
struct Graded {
    line: u64,
    student: String,
    exercise: Exercise,
    attempt: usize,
    verdict: gimbal_math::exercise::Verdict,
}

/// A row that could not be judged, and why.
#[derive(Debug, PartialEq, Eq)]
pub struct BadRow {
    /// Its line in the file.
    pub line: u64,
    /// Why.
    pub reason: String,
}

impl std::fmt::Display for BadRow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}: {}", self.line, self.reason)
    }
}

/// The exercise a link opens.
fn exercise_of(link: &str) -> Result<Exercise, String> {
    let fragment = link.split_once('#').map_or(link, |(_, after)| after);
    let (state, issues) = state_from_fragment(&State::default(), fragment);
    if let Some(issue) = issues
        .iter()
        .find(|i| i.key == "exercise" || i.key == "seed")
    {
        return Err(format!("the link's {issue}"));
    }
    match state.exercise {
        Some(choice) => choice
            .seed
            .map(|seed| Exercise::new(choice.id, seed))
            .ok_or_else(|| format!("the link `{link}` names no seed: add &seed=N")),
        None => Err(format!(
            "the link `{link}` names no exercise: add exercise=ID&seed=N"
        )),
    }
}

/// Judges every row of `csv`: the verdicts in order, and the bad rows.
fn judge(csv: &str) -> Result<(Vec<Graded>, Vec<BadRow>), String> {
    // The csv crate counts lines at `\n` after a record ends at `\r`, one
    // short for spreadsheets' CRLF files: read LF line ends.
    let text = csv.trim_start_matches('\u{feff}').replace("\r\n", "\n");
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| format!("the header line: {e}"))?
        .clone();
    let column = |name: &str| {
        headers
            .iter()
            .position(|h| h.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                format!("the header line names no `{name}` column: write student,link,answer")
            })
    };
    let (student_at, link_at, answer_at) = (column("student")?, column("link")?, column("answer")?);
    let mut graded = Vec::new();
    let mut bad = Vec::new();
    let mut attempts: BTreeMap<(String, ExerciseId, u32), usize> = BTreeMap::new();
    for (index, record) in reader.records().enumerate() {
        if index == MAX_ROWS {
            return Err(format!(
                "the file has more than {MAX_ROWS} rows: grade it in parts"
            ));
        }
        let record = match record {
            Ok(r) => r,
            Err(e) => {
                let line = e.position().map_or(0, csv::Position::line);
                bad.push(BadRow {
                    line,
                    reason: e.to_string(),
                });
                continue;
            }
        };
        let line = record.position().map_or(0, csv::Position::line);
        let field = |i: usize| record.get(i).unwrap_or("");
        let (student, link, answer) = (field(student_at), field(link_at), field(answer_at));
        if record.len() <= student_at.max(link_at).max(answer_at) {
            bad.push(BadRow {
                line,
                reason: format!(
                    "{} fields, and the header names {}",
                    record.len(),
                    headers.len()
                ),
            });
            continue;
        }
        let exercise = match exercise_of(link) {
            Ok(e) => e,
            Err(reason) => {
                bad.push(BadRow { line, reason });
                continue;
            }
        };
        let verdict = match exercise.check_text(answer) {
            Ok(v) => v,
            Err(e) => {
                bad.push(BadRow {
                    line,
                    reason: format!("the answer `{answer}`: {}", feedback::answer_error(&e)),
                });
                continue;
            }
        };
        let attempt = attempts
            .entry((student.to_owned(), exercise.id(), exercise.seed()))
            .or_insert(0);
        *attempt += 1;
        graded.push(Graded {
            line,
            student: student.to_owned(),
            attempt: *attempt,
            exercise,
            verdict,
        });
    }
    Ok((graded, bad))
}

/// Attempts, share right and the three commonest diagnoses of each exercise.
fn summaries(graded: &[Graded]) -> Vec<Value> {
    let mut by_id: BTreeMap<ExerciseId, Vec<&Graded>> = BTreeMap::new();
    for g in graded {
        by_id.entry(g.exercise.id()).or_default().push(g);
    }
    by_id
        .into_iter()
        .map(|(id, rows)| {
            let right = rows.iter().filter(|g| g.verdict.correct).count();
            let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
            for d in rows.iter().filter_map(|g| g.verdict.diagnosis) {
                let order = Diagnosis::CODES.iter().position(|c| *c == d.code()).unwrap_or(0);
                *counts.entry(order).or_default() += 1;
            }
            let mut common: Vec<(usize, usize)> = counts.into_iter().collect();
            // Most frequent first; ties in the diagnoses' order.
            common.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
            let common: Vec<Value> = common
                .iter()
                .take(3)
                .map(|(order, count)| json!({ "diagnosis": Diagnosis::CODES[*order], "count": count }))
                .collect();
            json!({
                "exercise": id.name(),
                "attempts": rows.len(),
                "correct": right,
                "share_correct": right as f64 / rows.len() as f64,
                "common_diagnoses": common,
            })
        })
        .collect()
}

/// Grades `csv`: the output text, and the bad rows for standard error.
///
/// # Errors
/// A file without the header's three columns, or with more than
/// [`MAX_ROWS`] rows.
pub fn grade(csv: &str, as_json: bool) -> Result<(String, Vec<BadRow>), String> {
    let (graded, bad) = judge(csv)?;
    let summaries = summaries(&graded);
    let mut out = String::new();
    if as_json {
        for g in &graded {
            let mut value = verdict_json(&g.verdict);
            value["line"] = json!(g.line);
            value["student"] = json!(g.student);
            value["exercise"] = json!(g.exercise.id().name());
            value["seed"] = json!(g.exercise.seed());
            value["attempt"] = json!(g.attempt);
            out.push_str(&value.to_string());
            out.push('\n');
        }
        for s in summaries {
            out.push_str(&json!({ "summary": s }).to_string());
            out.push('\n');
        }
        return Ok((out, bad));
    }
    let mut writer = csv::Writer::from_writer(Vec::new());
    let write = |w: &mut csv::Writer<Vec<u8>>, row: &[String]| {
        w.write_record(row).map_err(|e| e.to_string())
    };
    write(
        &mut writer,
        &[
            "line",
            "student",
            "exercise",
            "seed",
            "attempt",
            "correct",
            "diagnosis",
            "off",
            "message",
        ]
        .map(String::from),
    )?;
    for g in &graded {
        let v = verdict_json(&g.verdict);
        write(
            &mut writer,
            &[
                g.line.to_string(),
                g.student.clone(),
                g.exercise.id().name().to_owned(),
                g.exercise.seed().to_string(),
                g.attempt.to_string(),
                g.verdict.correct.to_string(),
                v["diagnosis"].as_str().unwrap_or("").to_owned(),
                v["off"]
                    .as_f64()
                    .map(|o| format!("{o:.3}"))
                    .unwrap_or_default(),
                v["message"].as_str().unwrap_or("").to_owned(),
            ],
        )?;
    }
    let table = String::from_utf8(writer.into_inner().map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;
    out.push_str(&table);
    out.push('\n');
    let mut writer = csv::Writer::from_writer(Vec::new());
    write(
        &mut writer,
        &["exercise", "attempts", "share_correct", "common_diagnoses"].map(String::from),
    )?;
    for s in &summaries {
        let common: Vec<String> = s["common_diagnoses"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|c| format!("{} ({})", c["diagnosis"].as_str().unwrap_or(""), c["count"]))
            .collect();
        write(
            &mut writer,
            &[
                s["exercise"].as_str().unwrap_or("").to_owned(),
                s["attempts"].to_string(),
                format!("{:.3}", s["share_correct"].as_f64().unwrap_or(0.0)),
                common.join("; "),
            ],
        )?;
    }
    let summary = String::from_utf8(writer.into_inner().map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;
    out.push_str(&summary);
    Ok((out, bad))
}

/// Runs `grade` on the file: the output, and the bad rows.
///
/// # Errors
/// A file that cannot be read, or has no header naming the columns.
pub fn run(args: &GradeArgs) -> Result<(String, Vec<BadRow>), String> {
    let size = std::fs::metadata(&args.file).map_or(0, |m| m.len());
    if size > MAX_FILE_BYTES {
        return Err(format!(
            "{} has {size} bytes, more than the {MAX_FILE_BYTES} a class's answers take: grade it in parts",
            args.file.display()
        ));
    }
    let text = std::fs::read_to_string(&args.file)
        .map_err(|e| format!("cannot read {}: {e}", args.file.display()))?;
    grade(&text, args.json)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_rows_are_named_and_the_rest_is_graded() {
        let right = Exercise::new(ExerciseId::EulerAngles, 3).expected_text();
        let wrong = {
            let e = Exercise::new(ExerciseId::EulerAngles, 3);
            let t = e.expected().numbers().to_vec();
            format!("{},{},{}", t[2], t[1], t[0])
        };
        let csv = format!(
            "\u{feff}Student,Link,Answer\r\n\
             ada,https://gimbal.example/#lesson=euler&exercise=euler-angles&seed=3,\"{right}\"\r\n\
             bob,exercise=euler-angles&seed=3,\"{wrong}\"\r\n\
             bob,exercise=euler-angles&seed=3,\"{right}\"\r\n\
             cy,exercise=euler-angle&seed=3,\"1,2,3\"\r\n\
             dee,exercise=euler-angles,\"1,2,3\"\r\n\
             eve,exercise=euler-angles&seed=3,\"1,2\"\r\n\
             fay,exercise=euler-angles&seed=3\r\n"
        );
        let (out, bad) = grade(&csv, false).expect("graded");
        let lines: Vec<u64> = bad.iter().map(|b| b.line).collect();
        assert_eq!(lines, [5, 6, 7, 8], "{bad:?}");
        assert!(
            bad[0].reason.contains("no exercise `euler-angle`"),
            "{}",
            bad[0]
        );
        assert!(bad[1].reason.contains("names no seed"), "{}", bad[1]);
        assert!(
            bad[2].reason.contains("three ZYX") || bad[2].reason.contains("angles θ₁"),
            "{}",
            bad[2]
        );
        assert!(bad[3].reason.contains("fields"), "{}", bad[3]);
        let rows: Vec<&str> = out.lines().collect();
        assert!(rows[1].starts_with("2,ada,euler-angles,3,1,true,"), "{out}");
        assert!(
            rows[2].starts_with("3,bob,euler-angles,3,1,false,angle_order,"),
            "{out}"
        );
        assert!(rows[3].starts_with("4,bob,euler-angles,3,2,true,"), "{out}");
        assert!(
            out.contains("euler-angles,3,0.667,angle_order (1)"),
            "{out}"
        );

        let (json_out, _) = grade(&csv, true).expect("graded");
        let values: Vec<Value> = json_out
            .lines()
            .map(|l| serde_json::from_str(l).expect("JSON"))
            .collect();
        assert_eq!(values.len(), 4);
        assert_eq!(values[1]["diagnosis"], "angle_order");
        assert_eq!(values[1]["attempt"], 1);
        assert_eq!(values[3]["summary"]["attempts"], 3);
        assert_eq!(
            values[3]["summary"]["common_diagnoses"][0]["diagnosis"],
            "angle_order"
        );
    }

    #[test]
    fn a_file_without_the_columns_is_refused() {
        let e = grade("name,answer\nada,1\n", false).expect_err("no link column");
        assert!(e.contains("no `student` column"), "{e}");
    }
}
