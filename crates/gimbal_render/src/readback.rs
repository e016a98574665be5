//! Copying a texture back to the CPU, in two halves so that both the
//! headless tests (which wait for the GPU) and the web (where the browser
//! maps the buffer later, in a callback) share them: [`copy_to_buffer`]
//! records and submits the copy, [`Readback::read_async`] (or, once the
//! buffer is mapped, [`Readback::take_pixels`]) hands back the pixels
//! without the row padding.

/// A texture's pixels on their way to the CPU.
#[derive(Debug)]
pub struct Readback {
    /// The buffer the texture was copied into; map it for reading.
    pub buffer: wgpu::Buffer,
    /// Bytes of one row of the texture.
    pub row_bytes: u32,
    /// Bytes of one row in the buffer: `row_bytes` rounded up to
    /// `wgpu::COPY_BYTES_PER_ROW_ALIGNMENT`.
    pub padded_row_bytes: u32,
}

/// Copies `texture` (one layer of `bytes_per_texel`-wide texels) into a new
/// mappable buffer and submits the copy to `queue`.
#[must_use]
pub fn copy_to_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    bytes_per_texel: u32,
) -> Readback {
    let (width, height) = (texture.width(), texture.height());
    let row_bytes = width * bytes_per_texel;
    let padded_row_bytes = row_bytes.next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(padded_row_bytes * height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row_bytes),
                rows_per_image: Some(height),
            },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);
    Readback {
        buffer,
        row_bytes,
        padded_row_bytes,
    }
}

impl Readback {
    /// Maps the buffer and calls `done` with the pixels, rows tightly
    /// packed, or why not, once the GPU has them: on the web in a later
    /// task (WebGL2 maps a buffer only within a device poll), natively
    /// within a poll.
    pub fn read_async(
        self,
        done: impl FnOnce(Result<Vec<u8>, String>) + wgpu::WasmNotSend + 'static,
    ) {
        let buffer = self.buffer.clone();
        buffer.map_async(wgpu::MapMode::Read, .., move |result| {
            done(
                result
                    .map_err(|err| err.to_string())
                    .and_then(|()| self.take_pixels()),
            );
        });
    }

    /// The mapped buffer's pixels, rows tightly packed; unmaps it.
    ///
    /// # Errors
    /// The buffer is not mapped.
    pub fn take_pixels(&self) -> Result<Vec<u8>, String> {
        let mapped = self
            .buffer
            .get_mapped_range(..)
            .map_err(|err| err.to_string())?;
        let pixels = self.packed(&mapped);
        drop(mapped);
        self.buffer.unmap();
        Ok(pixels)
    }

    /// The pixels, rows tightly packed, from the buffer's mapped bytes.
    #[must_use]
    pub fn packed(&self, mapped: &[u8]) -> Vec<u8> {
        let mut pixels = Vec::with_capacity(mapped.len());
        for row in mapped.chunks_exact(self.padded_row_bytes as usize) {
            pixels.extend_from_slice(&row[..self.row_bytes as usize]);
        }
        pixels
    }
}
