//! Depth precision (egui_plot): NDC depth against the distance in front of
//! the eye, from the near plane to the far one, in both depth ranges, with
//! the traced point marked. A perspective spends most of its depth values
//! just past the near plane: the plot and the sentence under it show how
//! much.

use super::{Setup, projection, world_from_object};
use crate::link::state::State;
use crate::words::{fill, tr};
use gimbal_math::view::{DepthRange, Projection};
use glam::DVec3;

/// Samples along each line: spaced geometrically, so that the steep part
/// next to a small near plane is drawn as finely as the rest.
const SAMPLES: usize = 160;

/// `[distance, NDC depth]` from near to far in `depth`; empty when the
/// projection is bad.
#[must_use]
pub fn curve(projection: &Projection, depth: DepthRange) -> Vec<[f64; 2]> {
    let (near, far) = match *projection {
        Projection::Perspective { near, far, .. } | Projection::Orthographic { near, far, .. } => {
            (near, far)
        }
    };
    (0..=SAMPLES)
        .filter_map(|k| {
            let d = near * (far / near).powf(k as f64 / SAMPLES as f64);
            projection.ndc_depth(depth, d).map(|z| [d, z])
        })
        .collect()
}

/// The distance by which half of the range's depth values are spent, and
/// that distance as a share of the way from near to far.
#[must_use]
pub fn half_spent(projection: &Projection, depth: DepthRange) -> Option<(f64, f64)> {
    let (near, far) = match *projection {
        Projection::Perspective { near, far, .. } | Projection::Orthographic { near, far, .. } => {
            (near, far)
        }
    };
    let middle = (depth.near_ndc() + 1.0) / 2.0;
    let d = projection.distance_at_ndc_depth(depth, middle)?;
    Some((d, (d - near) / (far - near)))
}

/// The plot and its sentence.
pub fn show(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    ui.label(egui::RichText::new(t.viewing_depth_heading).strong());
    let s = &state.lessons.view;
    let projection = projection(s);
    let chosen = s.depth.range();
    let Ok(setup) = Setup::of(s) else {
        return;
    };
    let traced = setup.trace(world_from_object(state).transform_point3(DVec3::from_array(s.point)));
    let distance = -traced.eye.z;
    let strong = ui.visuals().strong_text_color();
    let weak = ui.visuals().weak_text_color();
    let marker = crate::lessons::color32([0.95, 0.55, 0.10, 1.0]);
    // The key in words above the plot, in the lines' colours: a legend
    // and point markers would bring in egui_plot code that no other plot
    // uses (2.2 KB of the bundle, gzip).
    let name = DepthRange::interval;
    ui.horizontal_wrapped(|ui| {
        ui.colored_label(strong, name(chosen));
        ui.colored_label(weak, name(chosen.other()));
        ui.colored_label(marker, t.viewing_point_label);
    });
    egui_plot::Plot::new("view-depth-plot")
        .height(150.0)
        .include_y(-1.0)
        .include_y(1.0)
        .allow_zoom(false)
        .allow_drag(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .x_axis_label(t.viewing_depth_x)
        .y_axis_label(t.viewing_depth_y)
        .x_axis_formatter(crate::widgets::plot_tick)
        .y_axis_formatter(crate::widgets::plot_tick)
        .show(ui, |plot_ui| {
            for depth in [chosen, chosen.other()] {
                let (color, width) = if depth == chosen {
                    (strong, 2.5)
                } else {
                    (weak, 1.5)
                };
                plot_ui.line(
                    egui_plot::Line::new(name(depth), curve(&projection, depth))
                        .color(color)
                        .width(width),
                );
            }
            // The traced point's distance, where it is in front of the eye.
            if traced.ndc.is_some() && distance > 0.0 {
                plot_ui.vline(
                    egui_plot::VLine::new(t.viewing_point_label, distance)
                        .color(marker)
                        .width(1.5),
                );
            }
        });
    if let Some((d, share)) = half_spent(&projection, chosen) {
        crate::widgets::secondary(
            ui,
            state,
            &fill(
                t.viewing_depth_half,
                &[&state.number(d), &format!("{:.0}", share * 100.0)],
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_near_plane_spends_half_the_depth_right_past_it() {
        let p = |near: f64| Projection::Perspective {
            fovy_rad: 1.0,
            aspect: 1.0,
            near,
            far: 100.0,
        };
        for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
            let (d, share) = half_spent(&p(0.01), depth).expect("valid");
            // 2nf/(n+f), in both ranges.
            assert!((d - 2.0 * 0.01 * 100.0 / 100.01).abs() < 1e-12);
            assert!(share < 1e-3);
            let (_, wider) = half_spent(&p(10.0), depth).expect("valid");
            assert!(wider > 0.05);
        }
        let line = curve(&p(0.1), DepthRange::ZeroToOne);
        assert_eq!(line.len(), SAMPLES + 1);
        assert!(line.windows(2).all(|w| w[1][1] > w[0][1]), "depth grows");
    }
}
