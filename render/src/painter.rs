//! The drawing code shared by both targets: one shader (shaders/solid.wgsl) in two pipelines (opaque, and
//! translucent without depth writes), the unit meshes and the per-layer instance buffers. It draws a scene into any
//! colour view of its format: the page's canvas (gpu.rs, wasm32) or an offscreen texture (offscreen.rs, native).

use wgpu::util::DeviceExt;

use crate::camera::Orbit;
use crate::mesh::{unit_box, unit_sphere, Vertex};
use crate::scene::{Scene, INSTANCE_FLOATS};

const SHADER: &str = include_str!("../../shaders/solid.wgsl");
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Background: what a pixel holds where nothing was drawn.
pub const CLEAR: wgpu::Color = wgpu::Color { r: 0.06, g: 0.07, b: 0.09, a: 1.0 };
/// Light direction (towards the light), world.
const LIGHT: [f32; 4] = [0.4, 0.9, 0.5, 0.0];

struct Mesh {
    buffer: wgpu::Buffer,
    count: u32,
}

/// A growable instance buffer.
struct Instances {
    buffer: Option<wgpu::Buffer>,
    capacity: usize,
    count: u32,
}

impl Instances {
    fn new() -> Self {
        Self { buffer: None, capacity: 0, count: 0 }
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[f32]) {
        self.count = (data.len() / INSTANCE_FLOATS) as u32;
        if data.is_empty() {
            return;
        }
        if data.len() > self.capacity {
            self.capacity = data.len().next_power_of_two();
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("instances"),
                size: (self.capacity * 4) as u64,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        if let Some(b) = &self.buffer {
            queue.write_buffer(b, 0, bytes(data));
        }
    }
}

fn bytes(data: &[f32]) -> &[u8] {
    // SAFETY: f32 has no padding or invalid bit patterns; the slice covers exactly the floats' memory.
    unsafe { std::slice::from_raw_parts(data.as_ptr().cast::<u8>(), std::mem::size_of_val(data)) }
}

fn vertex_bytes(v: &[Vertex]) -> &[u8] {
    // SAFETY: as `bytes`; a Vertex is six f32.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
}

/// A 2-D render target, one sample, no mipmaps.
pub fn target_texture(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

pub fn depth_view(device: &wgpu::Device, width: u32, height: u32) -> wgpu::TextureView {
    target_texture(device, "depth", (width, height), DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT)
        .create_view(&wgpu::TextureViewDescriptor::default())
}

fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    format: wgpu::TextureFormat,
    translucent: bool,
) -> wgpu::RenderPipeline {
    let vertex_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
    let instance_attrs = wgpu::vertex_attr_array![2 => Float32x3, 3 => Float32x4, 4 => Float32x3, 5 => Float32x4];
    let buffers = [
        Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &vertex_attrs,
        }),
        Some(wgpu::VertexBufferLayout {
            array_stride: (INSTANCE_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &instance_attrs,
        }),
    ];
    let blend = if translucent { wgpu::BlendState::ALPHA_BLENDING } else { wgpu::BlendState::REPLACE };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(if translucent { "translucent" } else { "opaque" }),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &buffers,
        },
        primitive: wgpu::PrimitiveState { cull_mode: Some(wgpu::Face::Back), ..Default::default() },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(!translucent),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState { format, blend: Some(blend), write_mask: wgpu::ColorWrites::ALL })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

pub struct Painter {
    opaque: wgpu::RenderPipeline,
    translucent: wgpu::RenderPipeline,
    camera_buffer: wgpu::Buffer,
    camera_bind: wgpu::BindGroup,
    sphere: Mesh,
    cube: Mesh,
    layers: [Instances; 4],
}

impl Painter {
    /// Pipelines for colour targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("solid.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera"),
            size: 96,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("camera"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let camera_bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("camera"),
            layout: &bind_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: camera_buffer.as_entire_binding() }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("solid"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        let mesh = |label, v: Vec<Vertex>| Mesh {
            buffer: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: vertex_bytes(&v),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            count: v.len() as u32,
        };
        Self {
            opaque: pipeline(device, &layout, &module, format, false),
            translucent: pipeline(device, &layout, &module, format, true),
            camera_buffer,
            camera_bind,
            sphere: mesh("sphere", unit_sphere(16, 28)),
            cube: mesh("box", unit_box()),
            layers: [Instances::new(), Instances::new(), Instances::new(), Instances::new()],
        }
    }

    /// Draws the scene through the camera into `view` (cleared first), with `depth` of the same size, and submits.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        targets: (&wgpu::TextureView, &wgpu::TextureView),
        aspect: f32,
        scene: &Scene,
        orbit: &Orbit,
    ) {
        let (view, depth) = targets;
        let mut uniform = [0.0f32; 24];
        uniform[..16].copy_from_slice(&orbit.view_proj(aspect).to_cols_array());
        uniform[16..19].copy_from_slice(&orbit.eye().to_array());
        uniform[20..24].copy_from_slice(&LIGHT);
        queue.write_buffer(&self.camera_buffer, 0, bytes(&uniform));
        let data =
            [scene.opaque_spheres(), scene.opaque_boxes(), scene.translucent_spheres(), scene.translucent_boxes()];
        for (layer, d) in self.layers.iter_mut().zip(&data) {
            layer.upload(device, queue, d);
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(CLEAR), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.camera_bind, &[]);
            // Opaque first, then the translucent layers over them without writing depth.
            let draws = [
                (&self.opaque, &self.sphere, 0),
                (&self.opaque, &self.cube, 1),
                (&self.translucent, &self.sphere, 2),
                (&self.translucent, &self.cube, 3),
            ];
            for (pipeline, mesh, layer) in draws {
                let inst = &self.layers[layer];
                if let (Some(buffer), true) = (&inst.buffer, inst.count > 0) {
                    pass.set_pipeline(pipeline);
                    pass.set_vertex_buffer(0, mesh.buffer.slice(..));
                    pass.set_vertex_buffer(1, buffer.slice(..));
                    pass.draw(0..mesh.count, 0..inst.count);
                }
            }
        }
        queue.submit([encoder.finish()]);
    }
}
