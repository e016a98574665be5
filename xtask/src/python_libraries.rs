//! The Python the library tests run (`tests/libraries/requirements.txt`:
//! numpy, scipy, Blender's mathutils), in a venv of its own under the
//! target folder, made anew when the requirements change.

use crate::process::{self, root, target_dir};
use std::path::PathBuf;
use std::process::Command;

/// The venv's Python, with the requirements installed, for `GIMBAL_PYTHON`.
///
/// # Errors
/// No `python3` with `venv`, or pip failing (its message).
pub fn ensure() -> Result<PathBuf, String> {
    let requirements = root().join("tests/libraries/requirements.txt");
    let wanted = std::fs::read_to_string(&requirements)
        .map_err(|err| format!("reading {}: {err}", requirements.display()))?;
    let venv = target_dir().join("python-libraries");
    let python = venv.join("bin/python");
    let stamp = venv.join("installed-requirements.txt");
    if python.is_file() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str())
    {
        return Ok(python);
    }
    println!(
        "xtask: installing the library tests' Python packages (numpy, scipy, mathutils) into {}…",
        venv.display()
    );
    if venv.exists() {
        std::fs::remove_dir_all(&venv)
            .map_err(|err| format!("clearing {}: {err}", venv.display()))?;
    }
    process::run(Command::new("python3").args(["-m", "venv"]).arg(&venv)).map_err(|err| {
        format!(
            "{err}\nThe library tests need Python's venv: apt-get install python3-venv python3-dev"
        )
    })?;
    process::run(
        Command::new(&python)
            .args(["-m", "pip", "install", "--quiet", "--no-cache-dir", "-r"])
            .arg(&requirements)
            // mathutils 3.3.0 reads Euler orders by its own endianness test,
            // which knows clang's macro only: without it, GCC's build refuses
            // every order ('XYZ' too) on a little-endian machine.
            .env("CFLAGS", "-D__LITTLE_ENDIAN__"),
    )?;
    std::fs::write(&stamp, wanted).map_err(|err| format!("writing {}: {err}", stamp.display()))?;
    Ok(python)
}
