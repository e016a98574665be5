//! Lesson `view`: viewing and perspective, the lecture after this one. The
//! camera as a rigid transform (eye, target and up give its frame; the view
//! matrix is that frame's inverse), the projections in both depth ranges,
//! one point's way through the spaces with the divide by w, the frustum in
//! the world beside the scene as the projection sees it (NDC), and the
//! depth precision a near plane buys.

pub mod depth_plot;
pub mod panel;
pub mod scene;

use super::{Lesson, Live, View, Words};
use crate::link::state::State;
use crate::words::{fill, tr};
use gimbal_math::view::{Camera, DepthRange, Projection, Trace, trace};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

/// Perspective or orthographic.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// A vertical field of view: far things look smaller.
    #[default]
    Perspective,
    /// A box: sizes do not change with distance.
    Orthographic,
}

/// The depth range, as a link names it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Depth {
    /// OpenGL's [−1, 1] (`gl`).
    #[default]
    Gl,
    /// [0, 1]: WebGPU, Vulkan, Direct3D, Metal (`zero`).
    Zero,
}

impl Depth {
    /// gimbal_math's range.
    #[must_use]
    pub fn range(self) -> DepthRange {
        match self {
            Self::Gl => DepthRange::NegativeOneToOne,
            Self::Zero => DepthRange::ZeroToOne,
        }
    }

    /// The setting of gimbal_math's `range`.
    #[must_use]
    pub fn of(range: DepthRange) -> Self {
        match range {
            DepthRange::NegativeOneToOne => Self::Gl,
            DepthRange::ZeroToOne => Self::Zero,
        }
    }

    /// The name in links: `gl` or `zero`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Gl => "gl",
            Self::Zero => "zero",
        }
    }
}

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Where the camera is, world space.
    pub eye: [f64; 3],
    /// The point it looks at.
    pub target: [f64; 3],
    /// Which way is up (need not be orthogonal to the view).
    pub up: [f64; 3],
    /// Perspective or orthographic.
    pub kind: Kind,
    /// The vertical field of view, degrees (perspective).
    pub fovy_deg: f64,
    /// Half the view's height (orthographic).
    pub half_height: f64,
    /// The near plane's distance.
    pub near: f64,
    /// The far plane's distance.
    pub far: f64,
    /// Where depth lands in NDC.
    pub depth: Depth,
    /// The traced point, in the object's own coordinates.
    pub point: [f64; 3],
}

impl Default for Settings {
    fn default() -> Self {
        // A camera at the front left, looking past the F away from the
        // lab's own view, so that its view volume is seen whole and from
        // the side; and a corner of the F to trace.
        Self {
            eye: [0.3, -2.2, 1.1],
            target: [0.0, 0.0, 0.0],
            up: [0.0, 0.0, 1.0],
            kind: Kind::Perspective,
            fovy_deg: 40.0,
            half_height: 1.2,
            near: 0.5,
            far: 3.5,
            depth: Depth::Gl,
            point: [0.4, -0.1, 0.6],
        }
    }
}

/// The viewport the window coordinates are in, pixels: its aspect is the
/// projection's.
pub const VIEWPORT: [f64; 2] = [800.0, 600.0];

/// The projection's aspect: the viewport's width over its height.
#[must_use]
pub fn aspect() -> f64 {
    VIEWPORT[0] / VIEWPORT[1]
}

/// Everything the settings give, once they give a camera and a projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// The camera.
    pub camera: Camera,
    /// The projection.
    pub projection: Projection,
    /// Its depth range.
    pub depth: DepthRange,
    /// `view_from_world`.
    pub view: DMat4,
    /// `clip_from_view`.
    pub clip_from_view: DMat4,
}

impl Setup {
    /// The camera and projection of `s`, or why there are none, in words.
    ///
    /// # Errors
    /// The camera's or the projection's error, worded in the language in use.
    pub fn of(s: &Settings) -> Result<Self, String> {
        let camera = Camera::new(
            DVec3::from_array(s.eye),
            DVec3::from_array(s.target),
            DVec3::from_array(s.up),
        )
        .map_err(|e| crate::words::math::camera_error(&e))?;
        let projection = projection(s);
        let depth = s.depth.range();
        let clip_from_view = projection
            .clip_from_view(depth)
            .map_err(|e| crate::words::math::projection_error(&e))?;
        Ok(Self {
            camera,
            projection,
            depth,
            view: camera.view_from_world(),
            clip_from_view,
        })
    }

    /// `clip_from_world = P · V`.
    #[must_use]
    pub fn clip_from_world(&self) -> DMat4 {
        self.clip_from_view * self.view
    }

    /// A world point's way through the spaces.
    #[must_use]
    pub fn trace(&self, world: DVec3) -> Trace {
        trace(
            &self.view,
            &self.clip_from_view,
            self.depth,
            VIEWPORT,
            world,
        )
    }
}

/// The projection the settings name (checked when its matrix is made).
#[must_use]
pub fn projection(s: &Settings) -> Projection {
    match s.kind {
        Kind::Perspective => Projection::Perspective {
            fovy_rad: s.fovy_deg.to_radians(),
            aspect: aspect(),
            near: s.near,
            far: s.far,
        },
        Kind::Orthographic => Projection::Orthographic {
            half_height: s.half_height,
            aspect: aspect(),
            near: s.near,
            far: s.far,
        },
    }
}

/// The object's `world_from_object`: the rotation every lesson shares.
#[must_use]
pub fn world_from_object(state: &State) -> DMat4 {
    DMat4::from_mat3(state.rotation.rotation().matrix())
}

/// The lesson.
pub struct ViewLesson;

impl Lesson for ViewLesson {
    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "view",
            title: t.viewing_title,
            short_title: t.viewing_short_title,
            intro: t.viewing_intro,
            try_this: t.viewing_try,
        }
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let (s, d) = (&state.lessons.view, Settings::default());
        let mut keys = Vec::new();
        let vector = |v: [f64; 3]| v.map(|x| x.to_string()).join(",");
        for (key, value, default) in [
            ("eye", s.eye, d.eye),
            ("target", s.target, d.target),
            ("up", s.up, d.up),
        ] {
            if value != default {
                keys.push((key, vector(value)));
            }
        }
        if s.kind != d.kind {
            keys.push(("proj", "ortho".to_owned()));
        }
        if s.fovy_deg != d.fovy_deg {
            keys.push(("fovy", s.fovy_deg.to_string()));
        }
        if s.half_height != d.half_height {
            keys.push(("ortho", s.half_height.to_string()));
        }
        // Near and far together, so that a link never pairs one with the
        // other's default (far is checked against near).
        if (s.near, s.far) != (d.near, d.far) {
            keys.push(("near", s.near.to_string()));
            keys.push(("far", s.far.to_string()));
        }
        if s.depth != d.depth {
            keys.push(("depth", s.depth.name().to_owned()));
        }
        if s.point != d.point {
            keys.push(("trace", vector(s.point)));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &[
            "eye", "target", "up", "proj", "fovy", "ortho", "near", "far", "depth", "trace",
        ]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        use crate::link::values::vector_key;
        let s = &mut state.lessons.view;
        let t = tr();
        let positive = |text: &str| -> Option<f64> {
            text.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x > 0.0)
        };
        // Links apply keys in the order above: far is checked with near, and
        // `settle_link_keys` checks the camera and the pair once all are in.
        Some(match key {
            "eye" => vector_key(value).map(|v| s.eye = v),
            "target" => vector_key(value).and_then(|v| {
                if v == s.eye {
                    Err(crate::words::math::camera_error(
                        &gimbal_math::view::CameraError::EyeAtTarget,
                    ))
                } else {
                    s.target = v;
                    Ok(())
                }
            }),
            "up" => vector_key(value).map(|v| s.up = v),
            "proj" => match value {
                "perspective" => Ok(Kind::Perspective),
                "ortho" => Ok(Kind::Orthographic),
                _ => Err(fill(t.link_one_of, &[value, "perspective, ortho"])),
            }
            .map(|kind| s.kind = kind),
            "fovy" => value
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|deg| *deg > 0.0 && *deg < 180.0)
                .map(|deg| s.fovy_deg = deg)
                .ok_or_else(|| fill(t.viewing_link_fovy, &[value])),
            "ortho" => positive(value)
                .map(|h| s.half_height = h)
                .ok_or_else(|| fill(t.viewing_link_positive, &[value])),
            "near" => positive(value)
                .map(|n| s.near = n)
                .ok_or_else(|| fill(t.viewing_link_positive, &[value])),
            "far" => positive(value)
                .filter(|f| *f > s.near)
                .map(|f| s.far = f)
                .ok_or_else(|| {
                    let near = crate::words::numbers::localized(s.near.to_string());
                    fill(t.viewing_link_far, &[value, &near])
                }),
            "depth" => match value {
                "gl" => Ok(Depth::Gl),
                "zero" => Ok(Depth::Zero),
                _ => Err(fill(t.link_one_of, &[value, "gl, zero"])),
            }
            .map(|depth| s.depth = depth),
            "trace" => vector_key(value).map(|v| s.point = v),
            _ => return None,
        })
    }

    fn settle_link_keys(&self, state: &mut State) -> Vec<(&'static str, String)> {
        use gimbal_math::view::CameraError;
        let s = &mut state.lessons.view;
        let d = Settings::default();
        let mut problems = Vec::new();
        if let Err(e) = Camera::new(
            DVec3::from_array(s.eye),
            DVec3::from_array(s.target),
            DVec3::from_array(s.up),
        ) {
            let key = if e == CameraError::UpAlongView {
                "up"
            } else {
                "eye"
            };
            problems.push((key, crate::words::math::camera_error(&e)));
            (s.eye, s.target, s.up) = (d.eye, d.target, d.up);
        }
        if let Err(e) = projection(s).clip_from_view(s.depth.range()) {
            use gimbal_math::view::ProjectionError;
            let key = match (e, s.kind) {
                (ProjectionError::Near, _) => "near",
                (ProjectionError::Far, _) => "far",
                (ProjectionError::HalfHeight, _) | (_, Kind::Orthographic) => "ortho",
                _ => "fovy",
            };
            problems.push((key, crate::words::math::projection_error(&e)));
            // The projection as it was before the link: its default.
            (s.kind, s.fovy_deg, s.half_height, s.near, s.far) =
                (d.kind, d.fovy_deg, d.half_height, d.near, d.far);
        }
        problems
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, _live: &mut Live) {
        panel::show(ui, state);
    }

    fn views(&self, state: &State, _live: &Live, dark_mode: bool) -> Vec<View> {
        vec![
            scene::world_view(state, dark_mode),
            scene::ndc_view(state, dark_mode),
        ]
    }

    fn view_notes(&self, state: &State, view_id: &str) -> Vec<String> {
        scene::notes(state, view_id)
    }

    fn drag_handle(&self, state: &mut State, view_id: &str, direction: DVec3) {
        // The eye moves over the sphere about the origin through it; a
        // place where up lies along the view is refused (the eye stays).
        if view_id != scene::WORLD_VIEW {
            return;
        }
        let s = &mut state.lessons.view;
        let radius = DVec3::from_array(s.eye).length();
        let eye = direction * radius;
        let fits = Camera::new(eye, DVec3::from_array(s.target), DVec3::from_array(s.up)).is_ok();
        if fits {
            s.eye = eye.to_array();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::link::fragment::{state_from_fragment, to_fragment};

    #[test]
    fn the_defaults_give_a_camera_that_sees_the_traced_point() {
        let state = State::default();
        let setup = Setup::of(&state.lessons.view).expect("valid");
        let world =
            world_from_object(&state).transform_point3(DVec3::from_array(state.lessons.view.point));
        assert!(setup.trace(world).inside);
    }

    #[test]
    fn links_carry_every_key_and_refuse_bad_values() {
        let mut state = State {
            lesson: "view".to_owned(),
            ..State::default()
        };
        let s = &mut state.lessons.view;
        s.eye = [1.0, -4.0, 2.0];
        s.target = [0.5, 0.0, 0.2];
        s.up = [0.0, 0.2, 1.0];
        s.kind = Kind::Orthographic;
        s.fovy_deg = 70.0;
        s.half_height = 2.5;
        s.near = 0.1;
        s.far = 100.0;
        s.depth = Depth::Zero;
        s.point = [1.0, 2.0, 3.0];
        let link = to_fragment(&state);
        let (back, issues) = state_from_fragment(&State::default(), &link);
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(back.lessons.view, state.lessons.view, "{link}");

        for bad in [
            "lesson=view&eye=1,2",
            "lesson=view&eye=1,1,1&target=1,1,1",
            "lesson=view&up=0.3,-2.2,1.1",
            "lesson=view&proj=fisheye",
            "lesson=view&fovy=180",
            "lesson=view&fovy=0",
            "lesson=view&ortho=-1",
            "lesson=view&near=0",
            "lesson=view&near=2&far=1",
            "lesson=view&depth=reversed",
            "lesson=view&trace=NaN,0,0",
        ] {
            let (opened, issues) = state_from_fragment(&State::default(), bad);
            assert_eq!(issues.len(), 1, "{bad}: {issues:?}");
            assert!(Setup::of(&opened.lessons.view).is_ok(), "{bad}");
        }
    }
}
