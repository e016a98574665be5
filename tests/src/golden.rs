//! Compares rendered images with committed PNGs under a stated tolerance.

use image::RgbaImage;
use std::path::{Path, PathBuf};

/// How far two images may differ and still match.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// A pixel differs when any channel differs by more than this (0–255).
    pub channel: u8,
    /// The images match while at most this fraction of pixels differ.
    pub differing_fraction: f64,
}

impl Tolerance {
    /// For 3D renders: rasterisers may move an edge by one pixel or round a
    /// shade differently, nothing more.
    pub const RENDER: Self = Self {
        channel: 24,
        differing_fraction: 0.002,
    };
}

/// Where a golden image lives: `tests/golden/NAME.png`.
#[must_use]
pub fn golden_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("golden")
        .join(format!("{name}.png"))
}

/// How `actual` differs from `expected`.
#[derive(Debug, PartialEq)]
pub struct Difference {
    /// Pixels over the channel tolerance.
    pub differing_pixels: usize,
    /// All pixels.
    pub total_pixels: usize,
    /// A picture of where they differ: red where over tolerance.
    pub diff_image: RgbaImage,
}

/// Pixel-by-pixel difference, or `None` when the sizes do not match.
#[must_use]
pub fn difference(actual: &RgbaImage, expected: &RgbaImage, channel: u8) -> Option<Difference> {
    if actual.dimensions() != expected.dimensions() {
        return None;
    }
    let mut diff_image = RgbaImage::new(actual.width(), actual.height());
    let mut differing_pixels = 0;
    for ((a, e), d) in actual
        .pixels()
        .zip(expected.pixels())
        .zip(diff_image.pixels_mut())
    {
        let worst =
            a.0.iter()
                .zip(e.0)
                .map(|(&x, y)| x.abs_diff(y))
                .max()
                .unwrap_or(0);
        if worst > channel {
            differing_pixels += 1;
            *d = image::Rgba([255, 0, 0, 255]);
        } else {
            // A faint copy of the expected image, for orientation.
            let grey = (u16::from(e.0[0]) + u16::from(e.0[1]) + u16::from(e.0[2])) / 12;
            let g = u8::try_from(grey).unwrap_or(u8::MAX);
            *d = image::Rgba([g, g, g, 255]);
        }
    }
    Some(Difference {
        differing_pixels,
        total_pixels: actual.pixels().len(),
        diff_image,
    })
}

/// Asserts that `actual` matches the golden image `name` within `tolerance`.
///
/// On a mismatch it writes `NAME.new.png` and `NAME.diff.png` beside the
/// golden image (git ignores them). With `UPDATE_SNAPSHOTS` set it rewrites
/// the golden image instead: when they differ, or always for `force`.
///
/// # Panics
/// When the images differ beyond `tolerance` and no update was asked for.
pub fn assert_matches_golden(name: &str, actual: &RgbaImage, tolerance: Tolerance) {
    let path = golden_path(name);
    let update = std::env::var("UPDATE_SNAPSHOTS").ok();
    let force = update.as_deref() == Some("force");
    let save = |path: &Path, image: &RgbaImage| {
        image
            .save(path)
            .unwrap_or_else(|err| panic!("writing {}: {err}", path.display()));
    };
    let verdict = match image::open(&path) {
        Err(err) => Err(format!("no golden image at {} ({err})", path.display())),
        Ok(expected) => match difference(actual, &expected.to_rgba8(), tolerance.channel) {
            None => Err(format!(
                "size {:?} differs from the golden image's {:?}",
                actual.dimensions(),
                expected.to_rgba8().dimensions()
            )),
            Some(diff) => {
                let fraction = diff.differing_pixels as f64 / diff.total_pixels as f64;
                if fraction <= tolerance.differing_fraction {
                    Ok(())
                } else {
                    save(&path.with_extension("diff.png"), &diff.diff_image);
                    Err(format!(
                        "{} of {} pixels ({:.3}%) differ by more than {} (allowed: {:.3}%)",
                        diff.differing_pixels,
                        diff.total_pixels,
                        100.0 * fraction,
                        tolerance.channel,
                        100.0 * tolerance.differing_fraction
                    ))
                }
            }
        },
    };
    if update.is_some() && (force || verdict.is_err()) {
        save(&path, actual);
        return;
    }
    if let Err(reason) = verdict {
        let new_path = path.with_extension("new.png");
        save(&new_path, actual);
        panic!(
            "golden image `{name}`: {reason}.\n  actual: {}\n  Run with UPDATE_SNAPSHOTS=1 to accept it.",
            new_path.display()
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_counts_pixels_over_the_channel_tolerance() {
        let a = RgbaImage::from_pixel(4, 2, image::Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(0, 0, image::Rgba([110, 100, 100, 255]));
        b.put_pixel(1, 0, image::Rgba([100, 140, 100, 255]));
        let diff = difference(&a, &b, 24).expect("same size");
        assert_eq!(diff.differing_pixels, 1);
        assert_eq!(diff.total_pixels, 8);
        assert!(difference(&a, &RgbaImage::new(2, 2), 24).is_none());
    }
}
