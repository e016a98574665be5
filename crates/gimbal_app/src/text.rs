//! Every string the UI shows, in one catalog.
//!
//! A plain table rather than an i18n crate: a struct with one field per
//! string costs nothing in the wasm bundle (fluent and its parser add
//! hundreds of kilobytes), and a translation is one more `static` of the
//! same struct, which the compiler refuses until every string is there.
//! Templates mark their arguments with `{}`, filled in order by [`fill`].
//! Error messages of gimbal_math's text format are its own (the CLI prints
//! the same words).

macro_rules! catalog {
    ($($key:ident: $text:literal,)*) => {
        /// The UI's strings, one field each.
        #[derive(Debug)]
        pub struct Catalog {
            $(
                #[doc = $text]
                pub $key: &'static str,
            )*
        }

        /// English.
        pub static EN: Catalog = Catalog { $($key: $text,)* };

        impl Catalog {
            /// Every string with its key, for tests and translators.
            #[must_use]
            pub fn entries(&self) -> Vec<(&'static str, &'static str)> {
                vec![$((stringify!($key), self.$key),)*]
            }
        }
    };
}

catalog! {
    app_name: "Gimbal",
    try_this_prefix: "Try this:",
    representations: "Representations",
    toggle_representations: "Representations",
    toggle_controls: "Controls",
    present: "Present",
    present_hint: "Presentation mode (P): large type and thick lines for a projector",
    settings: "Settings",
    copy_link: "Copy link",
    copy_link_hint: "A link that opens exactly this view",
    copy_embed: "Copy embed snippet",
    open_in_gimbal: "Open in Gimbal ↗",
    open_in_gimbal_short: "Gimbal ↗",
    open_in_gimbal_hint: "The whole lab on this view, in a new tab",
    copy_embed_hint: "An iframe tag, a live figure and a mount() call that show this view in lecture notes",
    help_title: "Keyboard",
    share: "Share",
    share_hint: "Copy a link or an embed snippet, save a picture or the scene",
    save_image: "Save image…",
    save_scene: "Save or open scene…",
    save_size: "Size",
    save_transparent: "Transparent background (for slides)",
    save_file: "File",
    save_png: "Save PNG",
    save_scene_button: "Save scene",
    save_done: "Saved {}",
    save_downloading: "{} is downloading",
    save_no_gpu: "Pictures need the 3D view, which could not start here",
    save_scene_hint: "The scene is the state as JSON: open it again here, or drop it on the window.",
    open_scene: "Open",
    close: "Close",
    dismiss: "Dismiss",
    unit: "Angles in",
    degrees: "degrees",
    radians: "radians",
    decimals: "decimals",
    theme: "Theme",
    theme_system: "System",
    theme_light: "Light",
    theme_dark: "Dark",
    ui_scale: "size of the controls",
    no_gpu: "The 3D view needs WebGPU or WebGL2, and this device offers neither.",
    intrinsic: "intrinsic",
    extrinsic: "extrinsic",
    tait_bryan: "Tait–Bryan",
    proper_euler: "proper Euler",
    image_e1: "R e₁",
    image_e2: "R e₂",
    image_e3: "R e₃",
    copy: "Copy",
    copy_spec: "as text (Gimbal's format)",
    copy_latex: "as LaTeX",
    copy_glam: "as Rust (glam)",
    copy_scipy: "as Python (scipy)",
    warn_antipodal: "this quaternion and its negative −q name the same rotation; Gimbal shows the one with w ≥ 0",
    warn_gimbal_lock: "gimbal lock in {}: the first and third angles turn about the same axis, so only their sum (or difference) is fixed; the third is set to 0",
    link_whole: "the link",
    link_too_long: "it is {} bytes long, more than {}: it was not opened",
    link_no_value: "has no value: write key=value",
    link_repeated: "is given more than once: the first one was used",
    link_bad_percent: "has a `%` that is not followed by two hexadecimal digits",
    link_bad_utf8: "decodes to bytes that are not UTF-8 text",
    link_one_of: "`{}` is none of: {}",
    link_decimals: "`{}` is no whole number from 0 to {}",
    link_elementary: "`{}` is no axis and angle: write x, y or z, a comma, and an angle in degrees (z,30)",
    link_unknown_key: "is not a key Gimbal knows; the keys are: {}",
    link_cam_count: "needs azimuth,elevation,distance (and optionally tx,ty,tz): 3 or 6 numbers, not {}",
    link_cam_number: "number {} (`{}`) is not a finite number",
    link_cam_range: "the {} {} is outside {} to {}",
    link_cam_azimuth: "azimuth",
    link_cam_elevation: "elevation",
    link_cam_distance: "distance",
    link_cam_target: "target coordinate",
    link_banner: "Parts of this link could not be used; the rest was applied:",
    state_refused: "This state was not applied, and the view is unchanged:",
    rep_matrix: "Matrix R (3 × 3)",
    rep_matrix4: "Homogeneous 4 × 4",
    rep_quat: "Quaternion (w, x, y, z)",
    rep_quat_note: "q and −q are the same rotation; a quaternion that is not unit is normalised.",
    rep_axis_angle: "Axis and angle",
    rep_angle: "angle",
    rep_rotvec: "Rotation vector",
    rep_rotvec_note: "The axis times the angle, always in radians.",
    rep_euler: "Euler angles ({})",
    rep_euler_short: "Euler angle",
    rep_convention: "Euler convention of this row",
    lesson_picker: "Lesson",
    paste_heading: "Paste a rotation",
    paste_hint: "euler:ZYX:30,20,10 · axis:0,0,1,90 · quat:w,x,y,z",
    paste_apply: "Apply",
    paste_note: "Any of Gimbal's text formats: quat:, matrix:, axis:, rotvec:, euler:SEQ:.",
    matrix_title: "Rotation matrices",
    matrix_intro: "A rotation matrix's columns are where it sends the basis vectors e₁, e₂, e₃.\nEdit any entry: the object follows, and the report says whether it is still a rotation.",
    matrix_try: "type 2 into the top-left entry and watch the object stretch, then press \"Nearest rotation\".",
    matrix_columns_heading: "Columns are the images of the basis",
    matrix_columns_note: "Column j is R eⱼ: the arrow of the same colour. Hover a column to light its arrow.",
    matrix_entry_hint: "entry r{}{}",
    matrix_report_heading: "Is it a rotation?",
    report_norm_1: "|R e₁|",
    report_norm_2: "|R e₂|",
    report_norm_3: "|R e₃|",
    report_dot_12: "R e₁ · R e₂",
    report_dot_23: "R e₂ · R e₃",
    report_dot_31: "R e₃ · R e₁",
    report_det: "det R",
    report_error: "‖RᵀR − I‖",
    matrix_not_rotation: "not a rotation, drawn as it is: {}",
    matrix_nearest: "Nearest rotation",
    matrix_nearest_hint: "Replace the matrix by the rotation closest to it (its polar factor)",
    matrix_transpose_heading: "The inverse is the transpose",
    matrix_apply_transpose: "Apply Rᵀ after R",
    matrix_transpose_note: "RᵀR = I, so the object is back home; the ghost shows it at R.",
    matrix_product_label: "Rᵀ R =",
    matrix_ghost_label: "at R",
    matrix_elementary_heading: "Elementary rotations",
    matrix_elementary_angle: "φ",
    matrix_use_elementary: "Use it as the rotation",
    euler_title: "Euler angles",
    euler_intro: "Three turns about coordinate axes, one after another, make any rotation.\nPick a convention, turn the three rings, and find the angle where two of them lock.",
    euler_try: "press \"Gimbal lock\", then move θ₁ and θ₃: they turn the object about the same axis.",
    euler_convention: "convention",
    euler_equivalence: "Intrinsic and extrinsic are the same turns read backwards: {} with (a, b, c) equals {} with (c, b, a).",
    euler_slider_intrinsic: "θ{} about {}",
    euler_slider_extrinsic: "θ{} about fixed {}",
    euler_play: "Play the sequence",
    euler_play_hint: "The three turns one after another; the frames already reached stay as ghosts",
    euler_playing: "Playing turn {} of 3",
    euler_lock_button: "Gimbal lock: θ₂ = {}",
    euler_lock_hint: "Set the middle angle to where the outer and inner rings line up",
    euler_zero: "Zero angles",
    euler_locked: "Gimbal lock: the outer and inner rings lie in one plane. θ₁ and θ₃ both turn about the axis {}, so only θ₁ ± θ₃ matters.",
    euler_recovered: "Recovered from the matrix: θ₁ = {}, θ₂ = {}, θ₃ = {}",
    euler_not_unique: "At lock, infinitely many (θ₁, θ₃) give the same rotation; like scipy, Gimbal reports the one with θ₃ = 0.",
    euler_show_rings: "Show the gimbal rings",
    euler_rings_intrinsic: "Intrinsic: the outer ring turns by θ₁ about its fixed axis, the middle ring rides on it (θ₂), the inner ring rides on both (θ₃) and carries the object.",
    euler_rings_extrinsic: "Extrinsic: each turn is about a fixed axis, so the last turn (θ₃) is the outer ring and the first (θ₁) the inner ring, which carries the object.",
    euler_compare: "Intrinsic and extrinsic side by side",
    euler_symbolic_heading: "The matrix of {}, symbol by symbol",
    euler_formulas_heading: "Recovering the angles from the matrix",
    euler_formulas_at_lock: "At gimbal lock θ₁'s and θ₃'s formulas read atan2(0, 0): the matrix does not determine them separately.",
    affine_title: "Affine transforms",
    affine_intro: "A 4 × 4 matrix moves points with w = 1 and directions with w = 0; a product is applied right to left.\nBuild a stack of transforms, step through it, and swap two factors to see that order matters.",
    affine_try: "press \"T · R vs R · T\": the same two factors, in the other order, put the object somewhere else.",
    affine_presets: "Presets from the lecture",
    affine_preset_tr: "T · R vs R · T",
    affine_preset_sr: "R · S vs S · R",
    affine_preset_shear: "z-shear",
    affine_preset_about_point: "Rotate about a point: T · R · T⁻¹",
    affine_preset_scale_rotate: "Non-uniform scale, then rotate",
    affine_stack_heading: "The stack, applied right to left",
    affine_stack_note: "M = F₁ · F₂ ⋯ Fₙ sends p to F₁(F₂(⋯ Fₙ(p))): the bottom factor acts first. Drag ↕ to reorder.",
    affine_add: "Add a factor",
    affine_add_translate: "translate",
    affine_add_scale: "scale",
    affine_add_shearz: "z-shear (the lecture's)",
    affine_add_shearx: "x-shear",
    affine_add_sheary: "y-shear",
    affine_add_rotx: "rotation about x",
    affine_add_roty: "rotation about y",
    affine_add_rotz: "rotation about z",
    affine_add_rotation: "the rotation of Representations",
    affine_full: "A stack holds at most {} factors",
    affine_step: "step {}",
    affine_factor_on: "factor {} applied",
    affine_drag_hint: "Drag onto another row to move this factor there",
    affine_move_left: "Move up: applied later",
    affine_move_right: "Move down: applied earlier",
    affine_delete: "Remove this factor",
    affine_delete_named: "remove factor {}",
    affine_compare: "Reversed order side by side",
    affine_show_steps: "steps shown",
    affine_steps_note: "The ghosts, numbered, show the object after each step; 0 is where it starts.",
    affine_partial_heading: "Each factor and the product so far",
    affine_step_line: "Step {}: {}{}",
    affine_off_suffix: " (off: the identity)",
    affine_factor_label: "factor",
    affine_so_far_label: "product so far",
    affine_composed: "M, the product of the steps shown",
    affine_inverse: "M⁻¹",
    affine_apply_inverse: "Apply M⁻¹ after M",
    affine_singular: "M is singular (det M = {}): no inverse, the transform flattens space",
    affine_point_heading: "A point and a direction",
    affine_point_note: "The translation column moves the point (w = 1) and leaves the direction (w = 0) as it is.",
    affine_after_step: "after step",
    affine_point_label: "p",
    affine_direction_label: "d",
    affine_link_off: "`{}` is no factor position from 1 to {}",
    affine_link_step: "`{}` is no step count from 0 to {}",
    rodrigues_title: "Axis and angle",
    rodrigues_intro: "Every rotation turns about one axis n by one angle ω; Rodrigues' formula builds its matrix from n and ω.\nDrag the axis handle, turn ω, and watch p split into the part that stays and the part that turns.",
    rodrigues_try: "press 179.9999° and then 180°: the trace alone can no longer tell the axis, so the answer takes the other route.",
    rodrigues_axis_heading: "The axis n and the angle ω",
    rodrigues_axis_note: "Type n (any length: it is normalised) or drag the round handle in the view; ω turns about n by the right-hand rule.",
    rodrigues_axis_refused: "this axis was not used: {}",
    rodrigues_rotvec_hint: "The rotation vector: the axis times the angle, in radians",
    rodrigues_point_heading: "A point p, taken apart",
    rodrigues_split_note: "p∥ lies on the axis and stays; p⊥ turns in the plane across the axis, towards n × p.",
    rodrigues_terms_heading: "Rodrigues' formula, term by term",
    rodrigues_terms_note: "P projects onto the axis, I − P onto the plane across it, and Q takes p to n × p.",
    rodrigues_inverse_heading: "The inverse problem: axis and angle of a matrix",
    rodrigues_inverse_note: "From the matrix alone, as on a slide: the angle from the trace and the skew part, the axis from whichever part keeps its digits. Edit the matrix under Representations, or pick a case:",
    rodrigues_not_rotation: "the matrix is no rotation, so it has no axis and angle: {}",
    rodrigues_route: "Route: {}",
    rodrigues_route_identity: "the angle is 0: every axis is fixed (reported as +x)",
    rodrigues_route_skew: "the skew part, (R − Rᵀ)/2 = sin ω [n]×, accurate while cos ω ≥ 0 (up to 90°)",
    rodrigues_route_symmetric: "the symmetric part, the eigenvector for λ = 1: near 180° sin ω vanishes and the skew part loses the axis, so n comes from (R + Rᵀ)/2 − cos ω I = (1 − cos ω) n nᵀ, its sign from the skew part",
    link_vector: "`{}` is not three finite numbers x,y,z",
    quat_title: "Quaternions",
    quat_intro: "A unit quaternion q = (cos ω/2, n sin ω/2) is a turn by ω about n, and it turns v as q (0, v) q⁻¹.\nTurn ω past 360° and q becomes −q while the object is home: two quaternions for every rotation.",
    quat_try: "slide ω to 360°: the object is back where it started, but q = (−1, 0, 0, 0); at 720° q is 1 again.",
    quat_half_angle_heading: "The half-angle form",
    quat_half_angle_note: "ω turns from 0 to 720° about the rotation's axis; q carries half of it.",
    quat_angle_name: "angle ω, 0 to 720°",
    quat_double_cover: "q and −q are the same rotation: R(q) has products of two components in every entry, and (−a)(−b) = ab.",
    quat_negative: "w < 0 here: this q is the negative of the one with w ≥ 0 that Representations shows.",
    quat_algebra_heading: "Conjugate, norm and inverse",
    quat_algebra_note: "For a unit quaternion the inverse is the conjugate: q q* = |q|² = 1.",
    quat_sandwich_heading: "The sandwich q (0, v) q⁻¹",
    quat_sandwich_note: "v becomes the pure quaternion (0, v); the product on the left is not pure, the one on the right is pure again, and its vector part is R v.",
    quat_products_heading: "Products: first q₂, then q₁",
    quat_second_name: "the second rotation q₂",
    quat_products_note: "q₁ q₂ turns by q₂ first and then by q₁; q₂ q₁ is the other order, and in general another rotation.",
    quat_both_orders: "Both orders side by side",
    quat_caption_q1q2: "q₁ q₂: first q₂, then q₁",
    quat_caption_q2q1: "q₂ q₁: first q₁, then q₂",
    quat_mirrors_heading: "Two reflections",
    quat_mirrors_show: "Show the two mirrors",
    quat_mirrors_note: "Any rotation is two reflections in planes through its axis that meet at half its angle: the first mirror swaps left and right (the ghost, det −1), the second swaps them back and the object has turned by ω. The half angle is the one a quaternion carries.",
    quat_mirror_first: "mirror 1",
    quat_mirror_second: "mirror 2",
    quat_mirrors_angle: "angle between the mirrors, ω/2",
    quat_complex_heading: "In the plane: unit complex numbers",
    quat_complex_note: "Multiplying by z = cos ω + i sin ω turns every w by ω and keeps its length, since |z| = 1. A quaternion does this in 3D, with the half angle, because v is multiplied by q on the left and by q⁻¹ on the right.",
    interp_title: "Interpolation",
    interp_intro: "Two key orientations, and the ways to go from one to the other as t runs from 0 to 1.\nMatrix lerp leaves the rotations, Euler lerp takes a detour, quaternion lerp leaves the unit sphere and nlerp runs at uneven speed; slerp turns at constant speed on the shortest arc.",
    interp_try: "press 180° apart and set t to 0.5: the matrix lerp squashes the object flat (det 0), while slerp is half-way round.",
    interp_keys_heading: "The two keys",
    interp_from: "from",
    interp_to: "to",
    interp_from_name: "the key at t = 0",
    interp_to_name: "the key at t = 1",
    interp_use_current: "← Representations",
    interp_use_current_hint: "Take the rotation the Representations panel shows",
    interp_between: "Angle between the keys: {}",
    interp_handle: "The handle in the view turns",
    interp_presets: "Presets:",
    interp_preset_detour: "Euler detour",
    interp_preset_half_turn: "180° apart",
    interp_preset_half_turn_hint: "From the identity to a half turn about z: the linear methods break half-way",
    interp_play: "Play",
    interp_pause: "Pause",
    interp_play_hint: "t runs to 1 and back; pause to keep the t reached",
    interp_t_name: "the parameter t",
    interp_methods_heading: "Methods",
    interp_mlerp: "mlerp: (1 − t) A + t B, entry by entry",
    interp_mlerp_orth: "mlerp-orth: mlerp, then the nearest rotation",
    interp_euler: "Euler lerp: each {} angle lerped",
    interp_qlerp: "qlerp: (1 − t) p + t q, not normalised",
    interp_nlerp: "nlerp: qlerp, normalised",
    interp_slerp: "slerp: the short arc at constant speed",
    interp_slerp_long: "slerp-long: the long way round",
    interp_overlay: "All methods in one view",
    interp_ghosts: "ghosts along each path",
    interp_numbers_heading: "At t = {}",
    interp_col_from_start: "from start",
    interp_col_speed: "speed",
    interp_col_in_all: "turned in all",
    interp_singular: "The matrix lerp is singular here: no rotation is nearest, and the nearest one jumps by 180°.",
    interp_numbers_note: "det M and ‖MᵀM − I‖ are 1 and 0 for a rotation. Speeds are per unit of t; the angle turned in all is θ on any one great circle, more for a detour.",
    interp_plots_heading: "Plots against t",
    interp_plot_speed: "Angular speed ({} per unit of t)",
    interp_plot_orthogonality: "Orthogonality error ‖MᵀM − I‖",
    interp_plot_det: "det M",
    interp_plot_norm: "Quaternion norm |q|",
    interp_speed_note: "Speeds are exact, from each method's formula, not differences: slerp θ; nlerp and qlerp 2 sin Ω / |(1 − t) p + t q|² (Ω = θ/2); mlerp and mlerp-orth sin θ / |1 − t + t e^{iθ}|²; Euler lerp |a′ e₁ + b′ R₁e₂ + c′ R₁R₂e₃|. Only Euler lerp's angle turned in all is numerical: Simpson's rule on 512 steps, within 1e-9.",
    interp_bad_t: "`t` must be a number from 0 to 1, not `{}`",
    interp_bad_ghosts: "`ghosts` must be 0 or a whole number from 2 to 10000, not `{}`",
    interp_no_method: "`method` names no method: `{}`",
    interp_too_many_methods: "at most {} methods at once",
    key_lessons: "switch lesson",
    key_reset: "reset the rotation and the view",
    key_present: "presentation mode on or off",
    key_help: "this help",
    key_arrows: "nudge the focused number",
    key_escape: "close this help",
    key_mouse_name: "drag · scroll · pinch",
    key_mouse: "orbit (drag), zoom (scroll or pinch), reset the view (double-click)",
}

/// The catalog in use.
#[must_use]
pub fn tr() -> &'static Catalog {
    &EN
}

/// `template` with each `{}` replaced by the next of `args`.
///
/// ```
/// # use gimbal_app::text::fill;
/// assert_eq!(fill("{} of {}", &["1", "3"]), "1 of 3");
/// ```
#[must_use]
pub fn fill(template: &str, args: &[&str]) -> String {
    let mut out = String::with_capacity(template.len());
    let mut args = args.iter();
    let mut rest = template;
    while let Some(at) = rest.find("{}") {
        out.push_str(&rest[..at]);
        out.push_str(args.next().copied().unwrap_or("{}"));
        rest = &rest[at + 2..];
    }
    out.push_str(rest);
    out
}

/// The keyboard help: each key and what it does.
#[must_use]
pub fn key_help() -> [(&'static str, &'static str); 7] {
    let t = tr();
    [
        ("1 – 6", t.key_lessons),
        ("R", t.key_reset),
        ("P", t.key_present),
        ("?", t.key_help),
        ("↑ ↓", t.key_arrows),
        ("Esc", t.key_escape),
        (t.key_mouse_name, t.key_mouse),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_string_is_non_empty_and_templates_are_balanced() {
        for (key, text) in EN.entries() {
            assert!(!text.trim().is_empty(), "{key} is empty");
            assert!(!text.contains("{{") && !text.contains("}}"), "{key}");
            assert_eq!(
                text.matches('{').count(),
                text.matches('}').count(),
                "{key}"
            );
        }
    }

    #[test]
    fn fill_leaves_missing_arguments_visible() {
        assert_eq!(fill("a {} b {}", &["1"]), "a 1 b {}");
    }
}
