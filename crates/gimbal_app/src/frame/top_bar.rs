//! The bar across the top: the lessons, and the settings every lesson shares.

use crate::frame::layout::Layout;
use crate::lessons::LESSONS;
use crate::link::state::{AngleUnit, MAX_DECIMALS, State, ThemeChoice};
use crate::words::{Lang, fill, tr};

/// The lesson bar and the settings; `fragment` is the current link,
/// `app_folder` the app's folder when it runs inside another page, and
/// `teach` opens "Teach a class" where class mode is offered, and
/// `sheet_builder` the exercise sheet builder where the page can pack one. The Share
/// button's rectangle, for the browser tests.
pub fn top_bar(
    ui: &mut egui::Ui,
    (state, system_lang): (&mut State, Lang),
    (help_open, panel_open): (&mut bool, &mut bool),
    save: &mut crate::share::export::SaveDialog,
    layout: Layout,
    (fragment, app_folder): (&str, Option<&str>),
    (teach, sheet_builder): (
        Option<&mut crate::class::panel::TeachWindow>,
        Option<&mut crate::sheet::SheetBuilder>,
    ),
) -> egui::Rect {
    let t = tr();
    let mut share = egui::Rect::NOTHING;
    egui::Panel::top("top-bar").show(ui, |ui| {
        // The lessons as a row of buttons when the whole bar fits on one
        // line, with their titles or else their short titles, and otherwise
        // as a drop-down: a wrapped bar would eat the viewport, and a
        // clipped one would hide lessons.
        let fits = |titles| {
            layout != Layout::Stacked && bar_width(ui, layout, titles) <= ui.available_width()
        };
        let one_line = [Titles::Full, Titles::Short]
            .into_iter()
            .find(|&titles| fits(titles));
        ui.horizontal_wrapped(|ui| {
            if layout != Layout::Stacked {
                ui.strong(t.app_name);
                ui.separator();
            }
            if let Some(titles) = one_line {
                lesson_buttons(ui, state, titles);
            } else {
                let current = crate::lessons::by_id(&state.lesson).title();
                let picker = egui::ComboBox::from_id_salt("lesson-picker")
                    .selected_text(current)
                    .show_ui(ui, |ui| lesson_buttons(ui, state, Titles::Full));
                crate::widgets::named(picker.response, t.lesson_picker);
            }
            ui.separator();
            if layout != Layout::Stacked {
                let label = if layout == Layout::Wide {
                    t.toggle_representations
                } else {
                    t.toggle_controls
                };
                ui.toggle_value(panel_open, label);
            }
            ui.toggle_value(&mut state.present, t.present)
                .on_hover_text(t.present_hint);
            ui.menu_button(t.settings, |ui| settings_menu(ui, state, system_lang));
            let share_menu = ui
                .menu_button(t.share, |ui| {
                    if ui
                        .button(t.copy_link)
                        .on_hover_text(t.copy_link_hint)
                        .clicked()
                    {
                        ui.ctx()
                            .copy_text(crate::share::snippet::link_text(app_folder, fragment));
                    }
                    if ui
                        .button(t.copy_embed)
                        .on_hover_text(t.copy_embed_hint)
                        .clicked()
                    {
                        ui.ctx().copy_text(crate::share::snippet::embed_snippet(
                            &app_folder
                                .map_or_else(crate::share::snippet::page_folder, str::to_owned),
                            fragment,
                        ));
                    }
                    if let Some(window) = teach {
                        let item = ui.button(t.class_teach).on_hover_text(t.class_teach_hint);
                        window.menu_item = Some(item.rect);
                        if item.clicked() {
                            window.open = true;
                        }
                    }
                    if let Some(builder) = sheet_builder {
                        let item = ui.button(t.share_sheet).on_hover_text(t.share_sheet_hint);
                        builder.menu_item = Some(item.rect);
                        if item.clicked() {
                            builder.open = true;
                        }
                    }
                    ui.separator();
                    crate::share::export::save_menu(ui, save);
                })
                .response
                .on_hover_text(t.share_hint);
            share = share_menu.rect;
            if ui.button("?").on_hover_text(t.help_title).clicked() {
                *help_open = true;
            }
        });
    });
    share
}

/// Which of a lesson's names its button shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Titles {
    /// The title, as its heading.
    Full,
    /// The short title, where the titles do not fit.
    Short,
}

/// A lesson button's text: its key and its name.
fn button_text(index: usize, lesson: &dyn crate::lessons::Lesson, titles: Titles) -> String {
    let name = match titles {
        Titles::Full => lesson.title(),
        Titles::Short => lesson.short_title(),
    };
    format!("{} {name}", index + 1)
}

/// The width of the bar on one line with a button per lesson, in points.
fn bar_width(ui: &egui::Ui, layout: Layout, titles: Titles) -> f32 {
    let t = tr();
    let spacing = ui.spacing();
    let button = |text: String| {
        let galley = ui.painter().layout_no_wrap(
            text,
            egui::TextStyle::Button.resolve(ui.style()),
            egui::Color32::WHITE,
        );
        galley.size().x + 2.0 * spacing.button_padding.x + spacing.item_spacing.x
    };
    let lessons: f32 = LESSONS
        .iter()
        .enumerate()
        .map(|(i, lesson)| button(button_text(i, *lesson, titles)))
        .sum();
    let toggle = if layout == Layout::Wide {
        t.toggle_representations
    } else {
        t.toggle_controls
    };
    let rest: f32 = [t.app_name, toggle, t.present, t.settings, t.share, "?"]
        .into_iter()
        .map(|text| button(text.to_owned()))
        .sum();
    let separators = 2.0 * (2.0 * spacing.item_spacing.x + 1.0);
    lessons + rest + separators
}

/// One button per lesson, numbered as their keys; a short title tells
/// the whole one on hover.
fn lesson_buttons(ui: &mut egui::Ui, state: &mut State, titles: Titles) {
    for (index, lesson) in LESSONS.iter().enumerate() {
        let selected = state.lesson == lesson.id();
        let mut button = ui.selectable_label(selected, button_text(index, *lesson, titles));
        if titles == Titles::Short {
            button = button.on_hover_text(lesson.title());
        }
        if button.clicked() {
            state.lesson = lesson.id().to_owned();
        }
    }
}

fn settings_menu(ui: &mut egui::Ui, state: &mut State, system_lang: Lang) {
    let t = tr();
    ui.horizontal_wrapped(|ui| {
        ui.label(t.language);
        let before = state.lang;
        let automatic = fill(t.language_auto, &[system_lang.native_name()]);
        ui.selectable_value(&mut state.lang, None, automatic);
        for lang in Lang::ALL {
            ui.selectable_value(&mut state.lang, Some(lang), lang.native_name());
        }
        if state.lang != before {
            crate::words::remember_choice(state.lang);
        }
    });
    ui.horizontal(|ui| {
        ui.label(t.unit);
        ui.selectable_value(&mut state.unit, AngleUnit::Degrees, t.degrees);
        ui.selectable_value(&mut state.unit, AngleUnit::Radians, t.radians);
    });
    ui.add(egui::Slider::new(&mut state.decimals, 0..=MAX_DECIMALS).text(t.decimals));
    ui.horizontal(|ui| {
        ui.label(t.theme);
        ui.selectable_value(&mut state.theme, ThemeChoice::System, t.theme_system);
        ui.selectable_value(&mut state.theme, ThemeChoice::Light, t.theme_light);
        ui.selectable_value(&mut state.theme, ThemeChoice::Dark, t.theme_dark);
    });
    ui.add(
        egui::Slider::new(&mut state.ui_scale, 0.75..=2.0)
            .step_by(0.05)
            .custom_formatter(|v, _| crate::words::numbers::fixed(v, 2))
            .custom_parser(crate::words::numbers::parse)
            .text(t.ui_scale),
    );
}
