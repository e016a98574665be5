//! Plots against t (egui_plot): angular speed, orthogonality error
//! ‖MᵀM − I‖, det M and the quaternion norm, one line per method, with a
//! marker at the t shown. The data are `gimbal_math::interpolate`'s, kept in
//! [`Live`] as drawn, so that tests check the numbers, not the pixels.

use super::paths::{endpoints, method_color, plot_points};
use super::shown_t;
use crate::lessons::{Live, color32};
use crate::link::state::State;
use crate::words::tr;
use gimbal_math::interpolate::Method;

/// What a plot shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Angular speed, in the state's unit per unit of t.
    Speed,
    /// ‖MᵀM − I‖ (Frobenius).
    Orthogonality,
    /// det M.
    Det,
    /// |q|, for the methods that make a quaternion.
    QuatNorm,
}

/// Every plot, top to bottom.
pub const QUANTITIES: [Quantity; 4] = [
    Quantity::Speed,
    Quantity::Orthogonality,
    Quantity::Det,
    Quantity::QuatNorm,
];

/// One method's line in one plot: `[t, value]` runs, split where the value
/// does not exist (the matrix lerp's speed where it is singular).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Which plot.
    pub quantity: Quantity,
    /// Which method.
    pub method: Method,
    /// The runs of points.
    pub runs: Vec<Vec<[f64; 2]>>,
}

/// Every line of every plot for the state's keys and methods.
#[must_use]
pub fn series(state: &State) -> Vec<Series> {
    let keys = endpoints(&state.lessons.interp);
    let mut all = Vec::new();
    for &method in &state.lessons.interp.methods {
        let points = plot_points(method, &keys);
        for quantity in QUANTITIES {
            let mut runs = vec![Vec::new()];
            for p in &points {
                let value = match quantity {
                    Quantity::Speed => p.speed.map(|w| state.unit.from_rad(w)),
                    Quantity::Orthogonality => Some(p.sample.orthogonality_error),
                    Quantity::Det => Some(p.sample.det),
                    Quantity::QuatNorm => p.sample.quat_norm,
                };
                match value {
                    Some(y) => runs.last_mut().expect("one run at least").push([p.t, y]),
                    None => runs.push(Vec::new()),
                }
            }
            runs.retain(|run| !run.is_empty());
            if !runs.is_empty() {
                all.push(Series {
                    quantity,
                    method,
                    runs,
                });
            }
        }
    }
    all
}

/// What the plots' lines depend on: the keys, the methods and the unit
/// (not t, which only moves the marker).
#[derive(Clone, Debug, PartialEq)]
pub struct PlotKey {
    from: gimbal_math::spec::RotationSpec,
    to: gimbal_math::spec::RotationSpec,
    methods: Vec<Method>,
    unit: crate::link::state::AngleUnit,
}

impl PlotKey {
    fn of(state: &State) -> Self {
        Self {
            from: state.lessons.interp.from,
            to: state.lessons.interp.to,
            methods: state.lessons.interp.methods.clone(),
            unit: state.unit,
        }
    }
}

/// The plots, folded under a heading.
pub fn show(ui: &mut egui::Ui, state: &State, live: &mut Live) {
    let t = tr();
    let key = PlotKey::of(state);
    if live.lessons.interp.plots_of.as_ref() != Some(&key) {
        live.lessons.interp.plots = series(state);
        live.lessons.interp.plots_of = Some(key);
    }
    let all = std::mem::take(&mut live.lessons.interp.plots);
    let at = shown_t(state, live);
    egui::CollapsingHeader::new(egui::RichText::new(t.interp_plots_heading).strong())
        .id_salt("interp-plots")
        .default_open(true)
        .show(ui, |ui| {
            for quantity in QUANTITIES {
                let title = match quantity {
                    Quantity::Speed => {
                        crate::words::fill(t.interp_plot_speed, &[state.unit.suffix().trim()])
                    }
                    Quantity::Orthogonality => t.interp_plot_orthogonality.to_owned(),
                    Quantity::Det => t.interp_plot_det.to_owned(),
                    Quantity::QuatNorm => t.interp_plot_norm.to_owned(),
                };
                ui.label(title);
                plot(ui, quantity, &all, at);
            }
            crate::widgets::secondary(ui, state, t.interp_speed_note);
        });
    live.lessons.interp.plots = all;
}

/// What hovering a plot shows: the method and the point, as egui_plot
/// writes it (three decimals), with the language's decimal mark.
fn hover_label(position: &egui_plot::HoverPosition<'_>) -> Option<String> {
    let xy = |p: &egui_plot::PlotPoint| {
        let fixed = crate::words::numbers::fixed;
        format!("t = {}\ny = {}", fixed(p.x, 3), fixed(p.y, 3))
    };
    Some(match position {
        egui_plot::HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => format!("{plot_name}\n{}", xy(position)),
        egui_plot::HoverPosition::Elsewhere { position } => xy(position),
    })
}

fn plot(ui: &mut egui::Ui, quantity: Quantity, all: &[Series], at: f64) {
    let marker = ui.visuals().weak_text_color();
    let (low, high) = match quantity {
        Quantity::Speed | Quantity::Orthogonality => (0.0, 0.0),
        Quantity::Det | Quantity::QuatNorm => (0.0, 1.0),
    };
    let id = format!("interp-plot-{quantity:?}");
    egui_plot::Plot::new(id)
        .height(110.0)
        .include_x(0.0)
        .include_x(1.0)
        .include_y(low)
        .include_y(high)
        // The panel scrolls; a plot that caught the wheel or a drag would
        // stop it.
        .allow_zoom(false)
        .allow_drag(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .x_axis_formatter(crate::widgets::plot_tick)
        .y_axis_formatter(crate::widgets::plot_tick)
        .label_formatter(hover_label)
        .show(ui, |plot_ui| {
            for series in all.iter().filter(|s| s.quantity == quantity) {
                let color = color32(method_color(series.method));
                for run in &series.runs {
                    plot_ui.line(
                        egui_plot::Line::new(series.method.to_string(), run.clone())
                            .color(color)
                            .width(2.0),
                    );
                }
            }
            plot_ui.vline(egui_plot::VLine::new("t", at).color(marker));
        });
}
