//! What the viewport shows, as plain data: the renderer turns it into draws.

use crate::gizmo::{AXIS_COLORS, ArrowInstances, ArrowStyle, basis_arrows};
use crate::tube::{Arc, Ring};
use crate::vertex::MeshInstance;
use glam::{DMat4, DVec3};

/// Colours that follow the UI theme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneStyle {
    /// The clear colour, RGBA 0..1.
    pub background: [f32; 4],
    /// Grid lines between the unit lines.
    pub grid_minor: [f32; 4],
    /// Grid lines at whole units.
    pub grid_major: [f32; 4],
}

impl SceneStyle {
    /// For a dark UI.
    pub const DARK: Self = Self {
        background: [0.105, 0.110, 0.125, 1.0],
        grid_minor: [0.20, 0.21, 0.23, 1.0],
        grid_major: [0.32, 0.33, 0.36, 1.0],
    };
    /// For a light UI.
    pub const LIGHT: Self = Self {
        background: [0.955, 0.955, 0.960, 1.0],
        grid_minor: [0.84, 0.84, 0.86, 1.0],
        grid_major: [0.68, 0.68, 0.71, 1.0],
    };
}

/// A translucent copy of the object: where it was, or where it would be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ghost {
    /// Its `world_from_local` transform.
    pub world_from_object: DMat4,
    /// Multiplies the object's colours, RGBA 0..1: its alpha is the opacity.
    pub tint: [f32; 4],
}

/// A translucent square, such as a mirror plane: the local square
/// `[−1, 1]² × {0}` placed by `world_from_plane`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenePlane {
    /// Places and sizes the square (its local z is the plane's normal).
    pub world_from_plane: DMat4,
    /// RGBA 0..1; drawn after everything opaque, blended by its alpha.
    pub color: [f32; 4],
}

/// The path of a point, drawn as a thin tube through its points in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Trail {
    /// The points, world space.
    pub points_world: Vec<DVec3>,
    /// RGBA 0..1.
    pub color: [f32; 4],
    /// The tube's radius, world units.
    pub radius: f64,
}

/// An arrow in the scene, such as a direction vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneArrow {
    /// Where it starts.
    pub tail_world: DVec3,
    /// From its tail to its tip.
    pub vector_world: DVec3,
    /// RGBA 0..1.
    pub color: [f32; 4],
    /// A thin arrow, for paths; otherwise as bold as the object's basis.
    pub thin: bool,
}

/// A point marked in the scene as a small ball; a lesson also draws the
/// handles the user drags this way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenePoint {
    /// Where.
    pub position_world: DVec3,
    /// RGBA 0..1.
    pub color: [f32; 4],
    /// The ball's radius, world units.
    pub radius: f64,
}

/// One frame's content.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The object's `world_from_local` transform. It may be projective (a
    /// last row other than 0, 0, 0, 1): the vertex shader divides by w, so
    /// the object can be drawn as a projection sees it, provided every
    /// vertex lands in front of the eye (w > 0).
    pub world_from_object: DMat4,
    /// The object itself (the letter F).
    pub show_object: bool,
    /// The ground grid in the `z = 0` plane.
    pub show_grid: bool,
    /// The world's x, y, z axes from the origin.
    pub show_world_axes: bool,
    /// The object's own basis vectors: the columns of `world_from_object`.
    pub show_object_basis: bool,
    /// Theme colours.
    pub style: SceneStyle,
    /// Thicker arrows (presentation mode: they must read from the back row).
    pub bold: bool,
    /// The object's basis arrow (0, 1, 2) drawn emphasised, as when its
    /// matrix column is hovered.
    pub emphasised_basis: Option<usize>,
    /// Rings, such as the gimbals of Euler angles.
    pub rings: Vec<Ring>,
    /// Arcs that show a turn.
    pub arcs: Vec<Arc>,
    /// Translucent copies of the object, drawn after everything opaque: the
    /// ones that stay put while an animation plays (a path's ghosts), which
    /// the renderer uploads only when they change.
    pub ghosts: Vec<Ghost>,
    /// Translucent copies that move from frame to frame (the other methods'
    /// objects in an overlay), uploaded with the rest every frame.
    pub moving_ghosts: Vec<Ghost>,
    /// Arrows: directions, and the steps of a point's path.
    pub arrows: Vec<SceneArrow>,
    /// Marked points.
    pub points: Vec<ScenePoint>,
    /// Paths of points.
    pub trails: Vec<Trail>,
    /// Translucent planes, drawn after everything opaque, before the ghosts.
    pub planes: Vec<ScenePlane>,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            world_from_object: DMat4::IDENTITY,
            show_object: true,
            show_grid: true,
            show_world_axes: true,
            show_object_basis: true,
            style: SceneStyle::DARK,
            bold: false,
            emphasised_basis: None,
            rings: Vec::new(),
            arcs: Vec::new(),
            ghosts: Vec::new(),
            moving_ghosts: Vec::new(),
            arrows: Vec::new(),
            points: Vec::new(),
            trails: Vec::new(),
            planes: Vec::new(),
        }
    }
}

/// World axes: long and thin.
const WORLD_AXIS_LENGTH: f64 = 2.2;
const WORLD_AXIS_STYLE: ArrowStyle = ArrowStyle {
    shaft_radius: 0.010,
    head_radius: 0.045,
    head_length: 0.14,
};
/// The object's basis: shorter and bolder, so both read where they overlap.
const OBJECT_BASIS_LENGTH: f64 = 1.25;
const OBJECT_BASIS_STYLE: ArrowStyle = ArrowStyle {
    shaft_radius: 0.028,
    head_radius: 0.07,
    head_length: 0.2,
};

/// A path's arrows: thinner than the world axes' heads.
const THIN_ARROW_STYLE: ArrowStyle = ArrowStyle {
    shaft_radius: 0.012,
    head_radius: 0.05,
    head_length: 0.14,
};
/// How much thicker arrows and rings are in presentation mode.
const BOLD_FACTOR: f64 = 1.7;
/// How much thicker an emphasised basis arrow is.
const EMPHASIS_FACTOR: f64 = 1.6;

/// The instances of one frame, grouped by the mesh they draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawList {
    /// Placements of the letter F.
    pub figure: Vec<MeshInstance>,
    /// Placements of the unit cylinder (arrow shafts).
    pub cylinders: Vec<MeshInstance>,
    /// Placements of the unit cone (arrow heads).
    pub cones: Vec<MeshInstance>,
    /// Placements of the unit sphere (points and handles).
    pub spheres: Vec<MeshInstance>,
    /// Placements of the unit square drawn translucent, after the opaque.
    pub planes: Vec<MeshInstance>,
    /// Placements of the letter F drawn translucent each frame.
    pub moving_ghosts: Vec<MeshInstance>,
    /// Placements of the letter F drawn translucent, after the rest.
    pub ghosts: Vec<MeshInstance>,
}

impl DrawList {
    fn push_arrows(&mut self, arrows: Vec<ArrowInstances>) {
        for arrow in arrows {
            self.cylinders.push(arrow.shaft);
            self.cones.push(arrow.head);
        }
    }
}

impl Scene {
    /// The meshes' instances for this scene.
    #[must_use]
    pub fn draw_list(&self) -> DrawList {
        let mut list = DrawList {
            figure: if self.show_object {
                vec![MeshInstance::new(self.world_from_object, [1.0; 4])]
            } else {
                Vec::new()
            },
            ..DrawList::default()
        };
        let boldness = if self.bold { BOLD_FACTOR } else { 1.0 };
        if self.show_world_axes {
            list.push_arrows(basis_arrows(
                DMat4::IDENTITY,
                WORLD_AXIS_LENGTH,
                WORLD_AXIS_STYLE.thicker(boldness),
                AXIS_COLORS,
            ));
        }
        if self.show_object_basis {
            // The object's basis starts at the object's origin and shows its
            // linear part's columns, scale and shear included.
            let colors =
                AXIS_COLORS.map(|[r, g, b, a]| [r * 1.1 + 0.08, g * 1.1 + 0.08, b * 1.1 + 0.08, a]);
            let arrows = basis_arrows(
                self.world_from_object,
                OBJECT_BASIS_LENGTH,
                OBJECT_BASIS_STYLE.thicker(boldness),
                colors,
            );
            list.push_arrows(arrows);
            if let Some(i) = self.emphasised_basis.filter(|i| *i < 3) {
                // Drawn again, thicker and lighter, around the plain one.
                let [r, g, b, a] = colors[i];
                let light = [r * 0.6 + 0.4, g * 0.6 + 0.4, b * 0.6 + 0.4, a];
                let column = self.world_from_object.col(i).truncate() * OBJECT_BASIS_LENGTH;
                list.push_arrows(
                    crate::gizmo::arrow(
                        self.world_from_object.w_axis.truncate(),
                        column,
                        OBJECT_BASIS_STYLE.thicker(boldness * EMPHASIS_FACTOR),
                        light,
                    )
                    .into_iter()
                    .collect(),
                );
            }
        }
        for ring in &self.rings {
            let ring = Ring {
                tube_radius: ring.tube_radius * boldness,
                ..*ring
            };
            list.cylinders.extend(ring.instances());
        }
        for arc in &self.arcs {
            let arc = Arc {
                tube_radius: arc.tube_radius * boldness,
                ..*arc
            };
            let (tube, head) = arc.instances();
            list.cylinders.extend(tube);
            list.cones.extend(head);
        }
        for a in &self.arrows {
            let style = if a.thin {
                THIN_ARROW_STYLE
            } else {
                OBJECT_BASIS_STYLE
            };
            let arrow = crate::gizmo::arrow(
                a.tail_world,
                a.vector_world,
                style.thicker(boldness),
                a.color,
            );
            list.push_arrows(arrow.into_iter().collect());
        }
        for point in &self.points {
            let world_from_ball = DMat4::from_translation(point.position_world)
                * DMat4::from_scale(DVec3::splat(point.radius * boldness.sqrt()));
            list.spheres
                .push(MeshInstance::new(world_from_ball, point.color));
        }
        for trail in &self.trails {
            list.cylinders.extend(crate::tube::chain(
                &trail.points_world,
                trail.radius * boldness,
                trail.color,
            ));
        }
        list.planes = self
            .planes
            .iter()
            .map(|plane| MeshInstance::new(plane.world_from_plane, plane.color))
            .collect();
        let ghost = |ghost: &Ghost| MeshInstance::new(ghost.world_from_object, ghost.tint);
        list.moving_ghosts = self.moving_ghosts.iter().map(ghost).collect();
        list.ghosts = self.ghosts.iter().map(ghost).collect();
        list
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_has_the_object_and_six_arrows() {
        let list = Scene::default().draw_list();
        assert_eq!(list.figure.len(), 1);
        assert_eq!(list.cylinders.len(), 6);
        assert_eq!(list.cones.len(), 6);
    }

    #[test]
    fn rings_arcs_ghosts_and_emphasis_add_instances() {
        let plain = Scene::default().draw_list();
        let scene = Scene {
            emphasised_basis: Some(1),
            rings: vec![Ring {
                world_from_ring: DMat4::IDENTITY,
                radius: 1.5,
                tube_radius: 0.03,
                color: [1.0; 4],
            }],
            arcs: vec![Arc {
                world_from_arc: DMat4::IDENTITY,
                radius: 1.0,
                angle_rad: 1.0,
                tube_radius: 0.02,
                color: [1.0; 4],
            }],
            ghosts: vec![Ghost {
                world_from_object: DMat4::IDENTITY,
                tint: [1.0, 1.0, 1.0, 0.3],
            }],
            ..Scene::default()
        };
        let list = scene.draw_list();
        assert_eq!(list.ghosts.len(), 1);
        assert_eq!(
            list.cones.len(),
            plain.cones.len() + 2,
            "emphasis and arc heads"
        );
        assert!(list.cylinders.len() > plain.cylinders.len() + crate::tube::SEGMENTS_PER_TURN);
    }

    #[test]
    fn arrows_and_points_add_cylinders_and_cones() {
        let plain = Scene::default().draw_list();
        let scene = Scene {
            arrows: vec![SceneArrow {
                tail_world: DVec3::ZERO,
                vector_world: DVec3::X,
                color: [1.0; 4],
                thin: true,
            }],
            points: vec![ScenePoint {
                position_world: DVec3::ONE,
                color: [1.0; 4],
                radius: 0.1,
            }],
            ..Scene::default()
        };
        let list = scene.draw_list();
        assert_eq!(list.cones.len(), plain.cones.len() + 1);
        assert_eq!(list.cylinders.len(), plain.cylinders.len() + 1);
        assert_eq!(list.spheres.len(), 1);
        assert!(list.planes.is_empty());
        let m = glam::Mat4::from_cols_array_2d(&list.spheres[0].world_from_local).as_dmat4();
        assert!((m.transform_point3(DVec3::ZERO) - DVec3::ONE).length() < 1e-6);
        assert!((m.transform_vector3(DVec3::X).length() - 0.1).abs() < 1e-6);
    }

    #[test]
    fn trails_are_tubes_and_planes_are_squares() {
        let plain = Scene::default().draw_list();
        let scene = Scene {
            trails: vec![Trail {
                points_world: vec![DVec3::X, DVec3::Y, DVec3::Z],
                color: [1.0; 4],
                radius: 0.01,
            }],
            planes: vec![ScenePlane {
                world_from_plane: DMat4::IDENTITY,
                color: [1.0, 1.0, 1.0, 0.2],
            }],
            ..Scene::default()
        };
        let list = scene.draw_list();
        assert_eq!(list.cylinders.len(), plain.cylinders.len() + 2);
        assert_eq!(list.planes.len(), 1);
    }

    #[test]
    fn hidden_gizmos_are_not_drawn() {
        let scene = Scene {
            show_world_axes: false,
            show_object_basis: false,
            ..Scene::default()
        };
        let list = scene.draw_list();
        assert!(list.cylinders.is_empty() && list.cones.is_empty());
    }
}
