//! GLSL and WGSL: the rotation as a matrix constant (neither language has
//! a quaternion type), column by column as both constructors take it.

use super::literal::{columns, columns4, grouped};
use super::{Holds, Library, Snippet, Source, comments};
use crate::export::Representation;

/// The matrix's columns as the constructor's arguments, one column a line.
fn matrix(source: &Source) -> (String, Holds) {
    let m = source.rotation.matrix();
    match source.representation {
        Representation::Matrix4 => (grouped(&columns4(&m), 4, "", "", ",\n    "), Holds::Mat4),
        _ => (grouped(&columns(&m), 3, "", "", ",\n    "), Holds::Mat3),
    }
}

pub(super) fn glsl(source: &Source) -> Snippet {
    let (arguments, holds) = matrix(source);
    let declaration = match holds {
        Holds::Mat4 => "const mat4 M = mat4",
        _ => "const mat3 R = mat3",
    };
    Snippet {
        code: format!(
            "{}{declaration}(\n    {arguments}\n);\n",
            comments("//", Library::Glsl, &[], source)
        ),
        holds,
    }
}

pub(super) fn wgsl(source: &Source) -> Snippet {
    let (arguments, holds) = matrix(source);
    let declaration = match holds {
        Holds::Mat4 => "const M = mat4x4<f32>",
        _ => "const R = mat3x3<f32>",
    };
    Snippet {
        code: format!(
            "{}{declaration}(\n    {arguments}\n);\n",
            comments("//", Library::Wgsl, &[], source)
        ),
        holds,
    }
}

pub(super) fn glsl_program(snippet: &Snippet) -> String {
    let position = match snippet.holds {
        Holds::Mat4 => "M * vec4(position, 1.0)",
        _ => "vec4(R * position, 1.0)",
    };
    format!(
        "#version 450\n// glslangValidator prog.vert (Debian: glslang-tools)\n\n\
         layout(location = 0) in vec3 position;\n\n{}\n\
         void main() {{\n    gl_Position = {position};\n}}\n",
        snippet.code
    )
}

pub(super) fn wgsl_program(snippet: &Snippet) -> String {
    let position = match snippet.holds {
        Holds::Mat4 => "M * vec4<f32>(position, 1.0)",
        _ => "vec4<f32>(R * position, 1.0)",
    };
    format!(
        "// naga prog.wgsl (cargo install naga-cli), or any WebGPU page\n\n{}\n\
         @vertex\n\
         fn main(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {{\n\
         \x20   return {position};\n}}\n",
        snippet.code
    )
}
