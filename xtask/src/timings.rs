//! Where a `cargo xtask test` run's time went: each step's wall time, and
//! with `--timings` each test binary's and each browser suite's too.

use std::time::{Duration, Instant};

/// The steps of one run, in order, each with its parts.
#[derive(Default)]
pub struct Timings {
    steps: Vec<Step>,
}

struct Step {
    name: String,
    took: Duration,
    parts: Vec<(String, Duration)>,
}

impl Timings {
    /// Runs `step`, recording its wall time under `name`.
    pub fn time<T>(&mut self, name: &str, step: impl FnOnce() -> T) -> T {
        let started = Instant::now();
        let result = step();
        self.record(name, started.elapsed());
        result
    }

    /// Records a step that took `took`.
    pub fn record(&mut self, name: &str, took: Duration) {
        self.steps.push(Step {
            name: name.to_owned(),
            took,
            parts: Vec::new(),
        });
    }

    /// Adds `parts` (what the last step was made of) to the last step.
    pub fn add_parts(&mut self, parts: Vec<(String, Duration)>) {
        if let Some(step) = self.steps.last_mut() {
            step.parts.extend(parts);
        }
    }

    /// The table: every step, and with `detailed` the parts of each, the
    /// longest first.
    #[must_use]
    pub fn table(&self, total: Duration, detailed: bool) -> String {
        let mut out =
            String::from("where the time went (wall clock; steps in the background overlap):\n");
        for step in &self.steps {
            out.push_str(&format!(
                "  {:>7.1} s  {}\n",
                step.took.as_secs_f64(),
                step.name
            ));
            if detailed {
                let mut parts: Vec<&(String, Duration)> = step.parts.iter().collect();
                parts.sort_by_key(|part| std::cmp::Reverse(part.1));
                for (name, took) in parts {
                    out.push_str(&format!("  {:>17.1} s  {name}\n", took.as_secs_f64()));
                }
            }
        }
        out.push_str(&format!("  {:>7.1} s  in all\n", total.as_secs_f64()));
        out
    }
}

/// Each test binary's time, from cargo test's output: the name of its
/// `Running …` or `Doc-tests …` line and libtest's `finished in N s`.
#[must_use]
pub fn cargo_test_binaries(output: &str) -> Vec<(String, Duration)> {
    let mut current: Option<String> = None;
    let mut binaries = Vec::new();
    for line in output.lines().map(str::trim) {
        if let Some(rest) = line.strip_prefix("Running ") {
            // `Running tests/link.rs (target/debug/deps/link-…)`: the source,
            // with its crate's folder from the binary's name when it is a lib.
            current = Some(rest.split(" (").next().unwrap_or(rest).to_owned());
            if let (Some(name), Some(binary)) = (&mut current, rest.split('(').nth(1)) {
                let crate_name = binary
                    .rsplit('/')
                    .next()
                    .and_then(|file| file.rsplit_once('-'))
                    .map_or("", |(name, _)| name);
                if name.starts_with("unittests") {
                    *name = format!("{crate_name}: {name}");
                } else {
                    *name = format!("{name} ({crate_name})");
                }
            }
        } else if let Some(name) = line.strip_prefix("Doc-tests ") {
            current = Some(format!("doctests of {name}"));
        } else if line.starts_with("test result: ")
            && let Some(seconds) = line
                .rsplit_once("finished in ")
                .and_then(|(_, s)| s.trim_end_matches('s').parse::<f64>().ok())
            && let Some(name) = current.take()
        {
            binaries.push((name, Duration::from_secs_f64(seconds)));
        }
    }
    binaries
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_binary_gets_its_time() {
        let out = "     Running unittests src/lib.rs (target/debug/deps/gimbal_math-1a2b)\n\
                   running 3 tests\n\
                   test result: ok. 3 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.50s\n\
                   \n     Running tests/layout.rs (target/debug/deps/layout-9f8e)\n\
                   test result: ok. 1 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 87.25s\n\
                   \n   Doc-tests gimbal_math\n\
                   test result: ok. 38 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.12s\n\
                   \n\
                   all doctests ran in 0.92s; merged doctests compilation took 0.80s\n";
        let binaries = cargo_test_binaries(out);
        assert_eq!(binaries.len(), 3, "{:?}", binaries);
        assert_eq!(binaries[2].0, "doctests of gimbal_math");
        assert_eq!(binaries[0].0, "gimbal_math: unittests src/lib.rs");
        assert_eq!(
            binaries[1],
            (
                "tests/layout.rs (layout)".to_owned(),
                Duration::from_millis(87_250)
            )
        );
    }

    #[test]
    fn the_table_lists_steps_and_their_longest_parts_first() {
        let mut timings = Timings::default();
        timings.record("cargo test", Duration::from_secs(10));
        timings.add_parts(vec![
            ("a".into(), Duration::from_secs(1)),
            ("b".into(), Duration::from_secs(7)),
        ]);
        let table = timings.table(Duration::from_secs(12), true);
        let b = table.find("  b\n").expect("b listed");
        let a = table.find("  a\n").expect("a listed");
        assert!(b < a, "{table}");
        assert!(table.contains("12.0 s  in all"), "{table}");
        assert!(
            !timings
                .table(Duration::from_secs(12), false)
                .contains("  a\n")
        );
    }
}
