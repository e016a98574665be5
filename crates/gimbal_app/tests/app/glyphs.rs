//! No tofu: every character of every string the UI can show has a glyph in
//! the fonts Gimbal ships, in both families (text and formulas), in every
//! language.

use egui::FontId;
use gimbal_app::link::fragment::state_from_fragment;
use gimbal_app::link::state::State;
use gimbal_app::words::{Lang, math, speaking};
use gimbal_math::code::{CodeFrame, Library, snippet};
use gimbal_math::euler::EulerSequence;
use gimbal_math::euler_formulas::RecoveryFormulas;
use gimbal_math::export::{Representation, latex};
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::{RotationSpec, TransformSpec};
use gimbal_math::symbolic::SymbolicMatrix;

/// Text that reaches the screen: the catalog, and what is built at run time.
fn every_ui_string() -> Vec<String> {
    // Both catalogs: German brings ä ö ü ß and the „ “ quotes.
    let mut all: Vec<String> = gimbal_app::words::Lang::ALL
        .into_iter()
        .flat_map(|lang| lang.catalog().entries())
        .map(|(_, text)| text.to_owned())
        .collect();
    all.extend(gimbal_app::words::Lang::ALL.map(|lang| lang.native_name().to_owned()));
    all.extend(
        gimbal_app::words::key_help()
            .iter()
            .map(|(key, _)| (*key).to_owned()),
    );
    // Numbers in any unit and decimals, the axis names and the primes of
    // turned axes, ring and slider labels.
    all.push("-0123456789.,:° rad θ₁θ₂θ₃ xyzXYZ ′″ w nx ny nz φ Rx Ry Rz r₁₁ r₃₃".into());
    for sequence in EulerSequence::ALL {
        all.push(sequence.name());
        all.push(gimbal_app::lessons::euler::product_text(sequence));
        let symbolic = SymbolicMatrix::of(sequence);
        all.extend(symbolic.rows.iter().flatten().map(ToString::to_string));
        all.extend(RecoveryFormulas::of(sequence).texts());
    }
    let rotation = Rotation::from_axis_angle(glam::DVec3::new(1.0, -2.0, 0.5), 2.0).expect("valid");
    for kind in Representation::all() {
        // The copy menu shows each as a tooltip.
        all.push(latex(&rotation, kind, 4));
        for library in Library::ALL {
            for frame in [CodeFrame::ZUp, CodeFrame::YUp] {
                all.extend(snippet(library, &rotation, kind, frame).ok());
            }
        }
    }
    // Typed errors and warnings, as the paste box and the panels show them.
    for text in [
        "",
        "quat 1,0,0,0",
        "quaternion:1",
        "quat:1,0,0",
        "quat:1,x,0,0",
        "quat:1,,0,0",
        "quat:NaN,0,0,0",
        "euler:ZQZ:1,2,3",
        "euler:ZxZ:1,2,3",
        "euler:XXY:1,2,3",
        "euler:ZYX",
        "euler:ABCD:1,2,3",
        "matrix:1,0,0,0,1,0,0,0,-1",
        "matrix:0,0,0,0,0,0,0,0,0",
        "matrix:2,0,0,0,1,0,0,0,1",
        "matrix:0.707,-0.707,0,0.707,0.707,0,0,0,1",
        "quat:0,0,0,0",
        "quat:2,0,0,0",
        "quat:-1,0,0,0",
        "axis:0,0,0,1",
    ] {
        for lang in Lang::ALL {
            speaking(lang, || match text.parse::<RotationSpec>() {
                Err(e) => all.push(math::spec_error(&e)),
                Ok(spec) => match spec.rotation() {
                    Err(e) => all.push(math::spec_error(&e)),
                    Ok((_, warnings)) => all.extend(warnings.iter().map(math::spec_warning)),
                },
            });
        }
    }
    for text in ["spin:1", "rotx:1 * ", "scale:1,2,3 * shearz:1"] {
        if let Err(e) = text.parse::<TransformSpec>() {
            for lang in Lang::ALL {
                all.push(speaking(lang, || math::spec_error(&e)));
            }
        }
    }
    // The link banner, in both languages.
    for lang in Lang::ALL {
        let (_, issues) = speaking(lang, || {
            state_from_fragment(
                &State::default(),
                "lesson=x&rotation=%zz&cam=0,95,5&decimals=99&zoom=1&elementary=w&compare=2&present&lang=fr&convention=ZxZ",
            )
        });
        all.extend(issues.iter().map(ToString::to_string));
    }
    all.extend(exercise_strings());
    all
}

/// What the exercises show: titles, prompts, hints, given data, every
/// diagnosis and detail a mistake gets, and malformed answers' messages.
fn exercise_strings() -> Vec<String> {
    use gimbal_app::words::{exercises, feedback};
    use gimbal_math::exercise::{Exercise, ExerciseError, ExerciseId, form_words};
    let mut all = vec!["✔ • ".to_owned()];
    for lang in Lang::ALL {
        speaking(lang, || {
            for id in ExerciseId::ALL {
                let words = exercises::text(id);
                all.extend([words.title, words.prompt, words.hint].map(str::to_owned));
                for seed in 0..4 {
                    let exercise = Exercise::new(id, seed);
                    all.extend(exercise.given().iter().map(|g| g.value.to_string()));
                    all.push(feedback::form(exercise.form()));
                    all.push(form_words(exercise.form()));
                    all.push(feedback::verdict(&exercise.check(&exercise.expected())));
                    for (_, answer) in exercise.mistakes() {
                        all.push(feedback::verdict(&exercise.check(&answer)));
                    }
                    for bad in [
                        "",
                        "1",
                        "x,1,2",
                        "1,inf,2",
                        "matrix:1,0,0,0,1,0,0,0,1",
                        "euler:ZYX:1,2,3",
                        "axis:0,0,0,1",
                        "0,0,0,0",
                        "spin:1",
                    ] {
                        if let Err(e) = exercise.parse_answer(bad) {
                            all.push(feedback::answer_error(&e));
                        }
                    }
                }
            }
            for e in [
                ExerciseError::UnknownId("x".into()),
                ExerciseError::BadSeed("-1".into()),
            ] {
                all.push(feedback::exercise_error(&e));
            }
        });
    }
    all
}

/// A context with Gimbal's fonts loaded (they load at the first pass).
fn context_with_fonts() -> egui::Context {
    let ctx = egui::Context::default();
    gimbal_app::words::fonts::install(&ctx);
    let mut output = ctx.run_ui(Default::default(), |_| {});
    output.textures_delta.clear();
    ctx
}

#[test]
fn every_character_has_a_glyph_in_both_families() {
    let ctx = context_with_fonts();
    let strings = every_ui_string();
    assert!(strings.len() > 300, "only {} strings", strings.len());
    let mut missing = std::collections::BTreeSet::new();
    ctx.fonts_mut(|fonts| {
        for text in &strings {
            for c in text.chars().filter(|c| !c.is_control()) {
                for font in [FontId::proportional(14.0), FontId::monospace(14.0)] {
                    if !fonts.has_glyph(&font, c) {
                        missing.insert((c, format!("{:?}", font.family), text.clone()));
                    }
                }
            }
        }
    });
    assert!(missing.is_empty(), "no glyph for: {missing:#?}");
}

#[test]
fn the_lecture_notation_is_covered() {
    let ctx = context_with_fonts();
    // The issue's list, German, and what the later lessons will need.
    let notation = "ω ∥ ⊥ × ᵀ ⁻¹ ₁₂₃ ‖·‖ √ ≈ ä ö ü ß Ä Ö Ü αβγδεθλμπσφψΩΔΣ ∈ ∉ ⊂ ∘ ⊗ ∑ ∏ ∫ ∞ ≠ ≤ ≥ ± ∓ ° → ↦ ⇒ ⟨⟩ ℝ ⚠ ✓";
    ctx.fonts_mut(|fonts| {
        for c in notation.chars().filter(|c| !c.is_whitespace()) {
            assert!(
                fonts.has_glyph(&FontId::proportional(14.0), c),
                "no glyph for {c}"
            );
        }
    });
}

/// Every text each lesson's panels and views show, as the accessibility
/// tree (one node per label, button and field) and the 3D labels carry it,
/// in light and presentation mode, with the lesson's sections open.
#[test]
#[cfg(not(target_arch = "wasm32"))]
fn every_text_each_lesson_shows_has_a_glyph() {
    use egui_kittest::kittest::{NodeT as _, Queryable as _};
    let mut missing = std::collections::BTreeSet::new();
    for lesson in gimbal_app::lessons::LESSONS {
        for present in [false, true] {
            let mut h = egui_kittest::Harness::builder()
                .with_size(egui::vec2(1280.0, 2400.0))
                .build_eframe(|cc| gimbal_app::GimbalApp::new(cc, Default::default()));
            h.state_mut().state_mut().lesson = lesson.id().to_owned();
            h.state_mut().state_mut().present = present;
            h.run();
            let mut texts: Vec<String> = h
                .query_all_by(|_| true)
                .flat_map(|node| {
                    let node = node.accesskit_node();
                    [node.label(), node.value()]
                })
                .flatten()
                .collect();
            for view in h.state().views(true) {
                texts.extend(view.labels.iter().map(|l| l.text.clone()));
                texts.extend(view.caption);
            }
            assert!(
                texts.len() > 40,
                "{}: only {} texts",
                lesson.id(),
                texts.len()
            );
            h.ctx.fonts_mut(|fonts| {
                for text in &texts {
                    for c in text.chars().filter(|c| !c.is_control()) {
                        // Combining marks (q̄) need the fonts' mark
                        // positioning, which the subsets leave out: they
                        // would be drawn beside their letter, or not at all.
                        let combining = ('\u{300}'..='\u{36f}').contains(&c);
                        if combining || !fonts.has_glyph(&FontId::proportional(14.0), c) {
                            missing.insert((lesson.id(), c, text.clone()));
                        }
                    }
                }
            });
        }
    }
    assert!(missing.is_empty(), "no glyph for: {missing:#?}");
}
