//! Render the 3-D vehicle view into an off-screen texture and read the pixels back (RGBA8, row-major,
//! top row first). Used by the native GPU tests and for screenshots without a window.

use super::vehicle_view::{FrameInput, VehicleRenderer};
use eframe::egui_wgpu::wgpu;

/// Why an off-screen render failed.
#[derive(Debug, thiserror::Error)]
pub enum OffscreenError {
    /// No adapter (e.g. no Vulkan/GL driver such as Mesa lavapipe installed).
    #[error("no wgpu adapter available: {0}")]
    NoAdapter(String),
    /// The adapter refused to create a device.
    #[error("wgpu device request failed: {0}")]
    Device(String),
    /// Mapping the read-back buffer failed.
    #[error("read-back failed: {0}")]
    Readback(String),
}

/// A headless device (any backend wgpu finds; software adapters welcome).
pub fn headless_device() -> Result<(wgpu::Adapter, wgpu::Device, wgpu::Queue), OffscreenError> {
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::LowPower,
        force_fallback_adapter: false,
        compatible_surface: None,
        apply_limit_buckets: false,
    }))
    .map_err(|e| OffscreenError::NoAdapter(e.to_string()))?;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("uam-comfort offscreen"),
        required_limits: wgpu::Limits::downlevel_webgl2_defaults(),
        ..Default::default()
    }))
    .map_err(|e| OffscreenError::Device(e.to_string()))?;
    Ok((adapter, device, queue))
}

/// Renders one frame of the 3-D vehicle view off-screen with `renderer` and reads back the
/// resolved colour (`width · height · 4` bytes, RGBA8, top row first).
pub fn render_vehicle_rgba(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    renderer: &mut VehicleRenderer,
    frame: &FrameInput<'_>,
) -> Result<Vec<u8>, OffscreenError> {
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    renderer.render_offscreen(device, queue, &mut encoder, frame);
    queue.submit([encoder.finish()]);
    let texture = renderer
        .resolved_texture()
        .ok_or_else(|| OffscreenError::Readback("no target".to_owned()))?;
    let size = texture.size();
    read_rgba(device, queue, texture, size.width, size.height)
}

/// Copies an `Rgba8Unorm` texture into a buffer and maps it (rows unpadded).
pub fn read_rgba(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, OffscreenError> {
    // Rows of a texture-to-buffer copy are padded to 256 bytes.
    let unpadded = width * 4;
    let padded =
        unpadded.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("offscreen readback"),
        size: u64::from(padded) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| OffscreenError::Readback(e.to_string()))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| OffscreenError::Readback(e.to_string()))?;
    let mut out = Vec::with_capacity((unpadded * height) as usize);
    for row in data.chunks(padded as usize).take(height as usize) {
        out.extend_from_slice(&row[..unpadded as usize]);
    }
    Ok(out)
}
