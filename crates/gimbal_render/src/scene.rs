//! What the viewport shows, as plain data: the renderer turns it into draws.

use crate::gizmo::{AXIS_COLORS, ArrowInstances, ArrowStyle, basis_arrows};
use crate::vertex::MeshInstance;
use glam::DMat4;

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

/// One frame's content.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    /// The object's `world_from_local` transform.
    pub world_from_object: DMat4,
    /// The ground grid in the `z = 0` plane.
    pub show_grid: bool,
    /// The world's x, y, z axes from the origin.
    pub show_world_axes: bool,
    /// The object's own basis vectors: the columns of `world_from_object`.
    pub show_object_basis: bool,
    /// Theme colours.
    pub style: SceneStyle,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            world_from_object: DMat4::IDENTITY,
            show_grid: true,
            show_world_axes: true,
            show_object_basis: true,
            style: SceneStyle::DARK,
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

/// The instances of one frame, grouped by the mesh they draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawList {
    /// Placements of the letter F.
    pub figure: Vec<MeshInstance>,
    /// Placements of the unit cylinder (arrow shafts).
    pub cylinders: Vec<MeshInstance>,
    /// Placements of the unit cone (arrow heads).
    pub cones: Vec<MeshInstance>,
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
            figure: vec![MeshInstance::new(self.world_from_object, [1.0; 4])],
            ..DrawList::default()
        };
        if self.show_world_axes {
            list.push_arrows(basis_arrows(
                DMat4::IDENTITY,
                WORLD_AXIS_LENGTH,
                WORLD_AXIS_STYLE,
                AXIS_COLORS,
            ));
        }
        if self.show_object_basis {
            // The object's basis starts at the object's origin and shows its
            // linear part's columns, scale and shear included.
            list.push_arrows(basis_arrows(
                self.world_from_object,
                OBJECT_BASIS_LENGTH,
                OBJECT_BASIS_STYLE,
                AXIS_COLORS.map(|[r, g, b, a]| [r * 1.1 + 0.08, g * 1.1 + 0.08, b * 1.1 + 0.08, a]),
            ));
        }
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
