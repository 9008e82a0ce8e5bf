//! The page's GPU side (wasm32 only): a wgpu surface on the canvas, WebGPU when the browser gives an adapter and
//! WebGL2 otherwise, each where the build has it (features `webgpu`, `webgl`); the drawing itself is the shared
//! painter's.

use crate::camera::Orbit;
use crate::painter::{depth_view, Painter};
use crate::scene::Scene;

pub struct Gpu {
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    depth: wgpu::TextureView,
    painter: Painter,
    pub backend: &'static str,
    pub adapter: String,
}

/// WebGPU's instance and adapter where the browser gives one. The adapter is asked for once, before the canvas is
/// touched: a canvas holds one kind of context, so WebGL2 stays possible when WebGPU has no adapter (Chromium on
/// Linux can show `navigator.gpu` without one), and the start pays for one adapter request, not a probe and a
/// second request (each 100-300 ms on a fresh browser's software WebGPU).
/// Without `navigator.gpu` the instance has no backend at all and the request fails at once.
#[cfg(feature = "webgpu")]
async fn webgpu_adapter() -> Option<(wgpu::Instance, wgpu::Adapter)> {
    let instance = wgpu::Instance::new(instance_descriptor(wgpu::Backends::BROWSER_WEBGPU));
    let adapter = instance.request_adapter(&wgpu::RequestAdapterOptions::default()).await.ok()?;
    Some((instance, adapter))
}

/// A build without WebGPU (the page loads it where WebGPU gives no adapter) goes to WebGL2 at once.
#[cfg(not(feature = "webgpu"))]
async fn webgpu_adapter() -> Option<(wgpu::Instance, wgpu::Adapter)> {
    None
}

/// WebGL2's surface on the canvas and its adapter.
#[cfg(feature = "webgl")]
async fn webgl_adapter(canvas: web_sys::HtmlCanvasElement) -> Result<(wgpu::Surface<'static>, wgpu::Adapter), String> {
    let instance = wgpu::Instance::new(instance_descriptor(wgpu::Backends::GL));
    let surface = canvas_surface(&instance, canvas)?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions { compatible_surface: Some(&surface), ..Default::default() })
        .await
        .map_err(|e| format!("no graphics adapter (neither WebGPU nor WebGL2): {e}"))?;
    Ok((surface, adapter))
}

/// A build without WebGL2 has nothing to fall back on; the page then loads the WebGL2 build.
#[cfg(not(feature = "webgl"))]
async fn webgl_adapter(_: web_sys::HtmlCanvasElement) -> Result<(wgpu::Surface<'static>, wgpu::Adapter), String> {
    Err("WebGPU gives no adapter, and this build of the renderer draws with WebGPU only".to_owned())
}

fn instance_descriptor(backends: wgpu::Backends) -> wgpu::InstanceDescriptor {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = backends;
    desc
}

fn canvas_surface(
    instance: &wgpu::Instance,
    canvas: web_sys::HtmlCanvasElement,
) -> Result<wgpu::Surface<'static>, String> {
    instance.create_surface(wgpu::SurfaceTarget::Canvas(canvas)).map_err(|e| format!("cannot draw on the canvas: {e}"))
}

impl Gpu {
    pub async fn new(canvas: web_sys::HtmlCanvasElement) -> Result<Self, String> {
        let (width, height) = (canvas.width().max(1), canvas.height().max(1));
        let (surface, adapter) = match webgpu_adapter().await {
            Some((instance, adapter)) => (canvas_surface(&instance, canvas)?, adapter),
            None => webgl_adapter(canvas).await?,
        };
        let info = adapter.get_info();
        let backend = if info.backend == wgpu::Backend::BrowserWebGpu { "WebGPU" } else { "WebGL2" };
        let limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("salto"),
                required_limits: limits,
                ..Default::default()
            })
            .await
            .map_err(|e| format!("cannot open the graphics device: {e}"))?;
        let caps = surface.get_capabilities(&adapter);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| !f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or("the canvas offers no surface format")?;
        let mut config =
            surface.get_default_config(&adapter, width, height).ok_or("the canvas cannot be configured")?;
        config.format = format;
        surface.configure(&device, &config);
        Ok(Self {
            depth: depth_view(&device, width, height),
            painter: Painter::new(&device, format),
            surface,
            device,
            queue,
            config,
            backend,
            adapter: info.name,
        })
    }

    pub fn resize(&mut self, width: u32, height: u32) {
        let max = self.device.limits().max_texture_dimension_2d;
        let (w, h) = (width.clamp(1, max), height.clamp(1, max));
        if (w, h) != (self.config.width, self.config.height) {
            self.config.width = w;
            self.config.height = h;
            self.surface.configure(&self.device, &self.config);
            self.depth = depth_view(&self.device, w, h);
        }
    }

    /// Width over height of the drawing buffer.
    pub fn aspect(&self) -> f32 {
        self.config.width as f32 / self.config.height as f32
    }

    pub fn render(&mut self, scene: &Scene, orbit: &Orbit) -> Result<(), String> {
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => return Ok(()),
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Validation => return Err("the canvas surface reported an error".into()),
        };
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        let aspect = self.aspect();
        self.painter.draw(&self.device, &self.queue, (&view, &self.depth), aspect, scene, orbit);
        self.queue.present(frame);
        Ok(())
    }
}
