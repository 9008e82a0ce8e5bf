//! Native offscreen drawing (not wasm32): the page's painter on a Vulkan adapter (a GPU, or Mesa's lavapipe on
//! a machine without one), into a texture read back as RGBA bytes. Used by the golden-image test and the
//! renderer's frame-time benchmark; the page's limits are requested so the same limits are tested.

use crate::camera::Orbit;
use crate::painter::{depth_view, target_texture, Painter};
use crate::scene::Scene;

const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// An image's side at most: a frame is read back whole into memory.
pub const MAX_SIDE: u32 = 8192;

pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    painter: Painter,
    colour: wgpu::Texture,
    colour_view: wgpu::TextureView,
    depth: wgpu::TextureView,
    readback: wgpu::Buffer,
    width: u32,
    height: u32,
    padded_row: u32,
    /// The adapter's name and driver, e.g. "llvmpipe (LLVM 19.1.7, 256 bits)".
    pub adapter: String,
}

impl Offscreen {
    /// Opens the first Vulkan adapter and a `width` x `height` target.
    pub fn new(width: u32, height: u32) -> Result<Self, String> {
        if !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
            return Err(format!("image size must be 1 to {MAX_SIDE} pixels a side, got {width} x {height}"));
        }
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN;
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .map_err(|e| format!("no Vulkan adapter (install a GPU driver or Mesa's lavapipe): {e}"))?;
        let info = adapter.get_info();
        let limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("salto offscreen"),
            required_limits: limits,
            ..Default::default()
        }))
        .map_err(|e| format!("cannot open the graphics device: {e}"))?;
        let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
        let colour = target_texture(&device, "colour", (width, height), FORMAT, usage);
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Ok(Self {
            colour_view: colour.create_view(&wgpu::TextureViewDescriptor::default()),
            depth: depth_view(&device, width, height),
            painter: Painter::new(&device, FORMAT),
            colour,
            readback,
            device,
            queue,
            width,
            height,
            padded_row,
            adapter: format!("{} ({})", info.name, info.driver_info),
        })
    }

    /// Draws the scene and waits for the GPU; nothing is read back.
    pub fn draw(&mut self, scene: &Scene, orbit: &Orbit) -> Result<(), String> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let aspect = self.width as f32 / self.height as f32;
        self.painter.draw(&self.device, &self.queue, (&self.colour_view, &self.depth), aspect, scene, orbit);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(format!("drawing failed: {e}"));
        }
        self.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| format!("the GPU did not finish: {e}"))?;
        Ok(())
    }

    /// Draws the scene and returns the image: RGBA, 8 bits a channel, rows top to bottom, no padding.
    pub fn render(&mut self, scene: &Scene, orbit: &Orbit) -> Result<Vec<u8>, String> {
        self.draw(scene, orbit)?;
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("read") });
        encoder.copy_texture_to_buffer(
            self.colour.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
        );
        self.queue.submit([encoder.finish()]);
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| format!("the GPU did not finish: {e}"))?;
        rx.recv()
            .map_err(|_| "the read-back was dropped".to_string())?
            .map_err(|e| format!("cannot read the image back: {e}"))?;
        let row = (self.width * 4) as usize;
        let mut pixels = Vec::with_capacity(row * self.height as usize);
        {
            let mapped = slice.get_mapped_range().map_err(|e| format!("cannot read the image back: {e}"))?;
            for r in mapped.chunks_exact(self.padded_row as usize) {
                pixels.extend_from_slice(&r[..row]);
            }
        }
        self.readback.unmap();
        Ok(pixels)
    }
}
