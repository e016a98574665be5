//! Every pipeline's WGSL parses, validates with naga's default capabilities
//! (what WebGPU guarantees, so a WebGL-incompatible feature fails) and
//! translates to GLSL ES 3.00, the WebGL2 path. All failures are collected
//! and reported together.

use gimbal_render::shaders::{self, ShaderSource};
use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// Parses, validates and translates `wgsl`; `Err` says which step failed and why.
fn check(file_name: &str, wgsl: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(wgsl)
        .map_err(|err| err.emit_to_string_with_path(wgsl, file_name))?;
    let info = Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .map_err(|err| err.emit_to_string_with_path(wgsl, file_name))?;
    if module.entry_points.is_empty() {
        return Err(format!("{file_name}: no entry points"));
    }
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        writer_flags: glsl::WriterFlags::empty(),
        binding_map: glsl::BindingMap::default(),
        zero_initialize_workgroup_memory: true,
    };
    for entry_point in &module.entry_points {
        let pipeline_options = glsl::PipelineOptions {
            shader_stage: entry_point.stage,
            entry_point: entry_point.name.clone(),
            multiview: None,
        };
        let mut glsl_source = String::new();
        glsl::Writer::new(
            &mut glsl_source,
            &module,
            &info,
            &options,
            &pipeline_options,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .and_then(|mut writer| writer.write())
        .map_err(|err| format!("{file_name}: `{}` to GLSL ES 3.00: {err}", entry_point.name))?;
    }
    Ok(())
}

#[test]
fn every_pipeline_validates_and_translates_for_webgl2() {
    let failures: Vec<String> = shaders::ALL
        .iter()
        .filter_map(|ShaderSource { file_name, wgsl }| check(file_name, wgsl).err())
        .collect();
    assert!(
        failures.is_empty(),
        "{} shader(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_shader_file_is_checked() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shaders");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .expect("shaders/ exists")
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter(|name| name.ends_with(".wgsl"))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = shaders::ALL
        .iter()
        .map(|s| s.file_name.to_owned())
        .collect();
    listed.push(shaders::PRELUDE_FILE_NAME.to_owned());
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "every shaders/*.wgsl must be in gimbal_render::shaders::ALL"
    );
}

/// The checks must catch a broken shader, or they prove nothing.
#[test]
fn broken_shaders_are_rejected() {
    let prelude = include_str!("../../../shaders/transform.wgsl");
    let vertex = "@vertex fn vs_main() -> @builtin(position) vec4<f32> { return vec4<f32>(0.0); }";
    assert!(
        check("good.wgsl", vertex).is_ok(),
        "the control case must pass"
    );
    let cases = [
        (
            "syntax",
            "@vertex fn vs_main() -> @builtin(position) vec4<f32> { return vec4<f32>(0.0) }",
        ),
        (
            "types",
            "@vertex fn vs_main() -> @builtin(position) vec4<f32> { return 1.0; }",
        ),
        // f64 is not in WebGPU's default capabilities.
        (
            "capability",
            "@vertex fn vs_main() -> @builtin(position) vec4<f32> { let x: f64 = 1.0lf; return vec4<f32>(f32(x)); }",
        ),
        // GLSL ES 3.00 (WebGL2) has no compute shaders or storage buffers.
        (
            "webgl2",
            "@group(0) @binding(0) var<storage, read_write> data: array<f32>;\n@compute @workgroup_size(1) fn cs_main() { data[0] = 1.0; }",
        ),
        (
            "prelude misuse",
            "@vertex fn vs_main() -> @builtin(position) vec4<f32> { return world_from_local_point(1.0); }",
        ),
    ];
    for (what, body) in cases {
        let source = format!("{prelude}\n{body}");
        match check("broken.wgsl", &source) {
            Ok(()) => panic!("a {what} error was not caught"),
            Err(message) => eprintln!("{what}: rejected as expected:\n{message}"),
        }
    }
}
