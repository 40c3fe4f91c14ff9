//! GPU side of the 3-D mode view.
//!
//! The scene is drawn into our own off-screen target (colour `Rgba8Unorm` + `Depth24Plus`, 4×
//! MSAA resolved when the adapter supports it for both formats, else 1 sample), then copied into
//! egui's render pass by a full-viewport triangle. Drawing off-screen gives depth testing and
//! anti-aliasing whatever egui's own pass has (egui's pass has no depth buffer), and the same code
//! renders the native off-screen test. Both formats are in WebGL2's core set.
//!
//! Per frame only buffers are written (vertices: the animated positions; uniforms); the index
//! buffer is rewritten only when the scene changes (`index_revision`). Targets are re-created when
//! the view is resized, clamped to `max_texture_dimension_2d` (WebGL2: 2048).

use super::scene::GpuVertex;
use eframe::egui_wgpu::wgpu;

/// Colour format of the off-screen target.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Depth format of the off-screen target.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// MSAA sample count wanted.
pub const WANTED_SAMPLES: u32 = 4;

/// Uniform block of `vehicle_view.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct MeshUniforms {
    /// Column-major clip-from-world matrix.
    pub clip_from_world: [[f32; 4]; 4],
    /// Unit vector towards the light; w unused.
    pub light_dir: [f32; 4],
    /// x: ambient share; rest unused.
    pub params: [f32; 4],
}

/// What one frame draws.
pub struct FrameInput<'a> {
    /// Target size, physical pixels.
    pub size_px: [u32; 2],
    /// Uniforms.
    pub uniforms: MeshUniforms,
    /// Clear colour (sRGB-encoded, as egui's).
    pub background: [f64; 4],
    /// This frame's vertices.
    pub vertices: &'a [GpuVertex],
    /// Triangle list (uploaded only when `index_revision` changes).
    pub indices: &'a [u32],
    /// Identity of `indices`.
    pub index_revision: u64,
}

struct Target {
    size: [u32; 2],
    msaa_view: Option<wgpu::TextureView>,
    resolve: wgpu::Texture,
    resolve_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
}

/// GPU resources of the vehicle view.
pub struct VehicleRenderer {
    samples: u32,
    notes: Vec<String>,
    mesh_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    uniform_buffer: wgpu::Buffer,
    uniform_bind_group: wgpu::BindGroup,
    vertex_buffer: wgpu::Buffer,
    vertex_capacity: usize,
    vertex_count: u32,
    index_buffer: wgpu::Buffer,
    index_capacity: usize,
    index_count: u32,
    index_revision: Option<u64>,
    target: Option<Target>,
}

/// Sample count both formats support on `adapter` (4 or 1), and a note when falling back.
pub fn choose_samples(adapter: Option<&wgpu::Adapter>) -> (u32, Option<String>) {
    let Some(adapter) = adapter else {
        return (
            1,
            Some("no adapter information: anti-aliasing off".to_owned()),
        );
    };
    let ok = |f: wgpu::TextureFormat| {
        let feats = adapter.get_texture_format_features(f);
        feats.flags.sample_count_supported(WANTED_SAMPLES)
            && feats
                .allowed_usages
                .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
    };
    if ok(COLOR_FORMAT) && ok(DEPTH_FORMAT) {
        (WANTED_SAMPLES, None)
    } else {
        (
            1,
            Some(format!(
                "{WANTED_SAMPLES}× MSAA not supported by this adapter for {COLOR_FORMAT:?}/{DEPTH_FORMAT:?}: drawn without anti-aliasing"
            )),
        )
    }
}

impl VehicleRenderer {
    /// Builds both pipelines: the mesh pipeline for the off-screen target and the blit pipeline
    /// for render passes of `target_format` with `target_samples` samples (egui's pass).
    pub fn new(
        device: &wgpu::Device,
        adapter: Option<&wgpu::Adapter>,
        target_format: wgpu::TextureFormat,
        target_samples: u32,
    ) -> Self {
        let (samples, note) = choose_samples(adapter);
        let notes: Vec<String> = note.into_iter().collect();
        let mesh_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("vehicle_view.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("vehicle_view.wgsl").into()),
        });
        let blit_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("vehicle_blit.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("vehicle_blit.wgsl").into()),
        });
        let uniform_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("vehicle uniforms"),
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
        let mesh_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("vehicle mesh"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });
        let mesh_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("vehicle mesh"),
            layout: Some(&mesh_layout),
            vertex: wgpu::VertexState {
                module: &mesh_shader,
                entry_point: Some("vs_mesh"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<GpuVertex>() as wgpu::BufferAddress,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3],
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: samples,
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module: &mesh_shader,
                entry_point: Some("fs_mesh"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("vehicle blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("vehicle blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("vehicle blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &blit_shader,
                entry_point: Some("vs_blit"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState {
                count: target_samples.max(1),
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module: &blit_shader,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_srgb"
                } else {
                    "fs_blit_unorm"
                }),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("vehicle blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("vehicle uniforms"),
            size: std::mem::size_of::<MeshUniforms>() as wgpu::BufferAddress,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("vehicle uniforms"),
            layout: &uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform_buffer.as_entire_binding(),
            }],
        });
        let vertex_capacity = 4096;
        let index_capacity = 8192;
        Self {
            samples,
            notes,
            mesh_pipeline,
            blit_pipeline,
            blit_layout,
            sampler,
            uniform_buffer,
            uniform_bind_group,
            vertex_buffer: buffer(
                device,
                "vehicle vertices",
                vertex_capacity * 36,
                wgpu::BufferUsages::VERTEX,
            ),
            vertex_capacity,
            vertex_count: 0,
            index_buffer: buffer(
                device,
                "vehicle indices",
                index_capacity * 4,
                wgpu::BufferUsages::INDEX,
            ),
            index_capacity,
            index_count: 0,
            index_revision: None,
            target: None,
        }
    }

    /// MSAA samples in use (4, or 1 after a fallback).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Fallbacks taken, for the view to show.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The resolved colour texture of the last frame (`COPY_SRC`), for read-back.
    pub fn resolved_texture(&self) -> Option<&wgpu::Texture> {
        self.target.as_ref().map(|t| &t.resolve)
    }

    fn ensure_target(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        let max = device.limits().max_texture_dimension_2d.max(1);
        let size = [size[0].clamp(1, max), size[1].clamp(1, max)];
        if self.target.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let tex = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let resolve = tex(
            "vehicle colour",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let msaa_view = (self.samples > 1).then(|| {
            tex(
                "vehicle colour msaa",
                COLOR_FORMAT,
                self.samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let depth_view = tex(
            "vehicle depth",
            DEPTH_FORMAT,
            self.samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        )
        .create_view(&wgpu::TextureViewDescriptor::default());
        let resolve_view = resolve.create_view(&wgpu::TextureViewDescriptor::default());
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("vehicle blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolve_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.target = Some(Target {
            size,
            msaa_view,
            resolve,
            resolve_view,
            depth_view,
            blit_bind_group,
        });
    }

    /// Uploads this frame and renders the scene into the off-screen target through `encoder`.
    pub fn render_offscreen(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &FrameInput<'_>,
    ) {
        self.ensure_target(device, frame.size_px);
        if frame.vertices.len() > self.vertex_capacity {
            self.vertex_capacity = frame.vertices.len().next_power_of_two();
            self.vertex_buffer = buffer(
                device,
                "vehicle vertices",
                self.vertex_capacity * std::mem::size_of::<GpuVertex>(),
                wgpu::BufferUsages::VERTEX,
            );
        }
        if self.index_revision != Some(frame.index_revision) {
            if frame.indices.len() > self.index_capacity {
                self.index_capacity = frame.indices.len().next_power_of_two();
                self.index_buffer = buffer(
                    device,
                    "vehicle indices",
                    self.index_capacity * 4,
                    wgpu::BufferUsages::INDEX,
                );
            }
            queue.write_buffer(&self.index_buffer, 0, bytemuck::cast_slice(frame.indices));
            self.index_count = u32::try_from(frame.indices.len()).unwrap_or(0);
            self.index_revision = Some(frame.index_revision);
        }
        queue.write_buffer(&self.vertex_buffer, 0, bytemuck::cast_slice(frame.vertices));
        self.vertex_count = u32::try_from(frame.vertices.len()).unwrap_or(0);
        queue.write_buffer(&self.uniform_buffer, 0, bytemuck::bytes_of(&frame.uniforms));
        let Some(target) = self.target.as_ref() else {
            return;
        };
        let [r, g, b, a] = frame.background;
        let (view, resolve_target) = match &target.msaa_view {
            Some(m) => (m, Some(&target.resolve_view)),
            None => (&target.resolve_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("vehicle view"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        // Indices beyond the vertex count would read stale vertices: draw only a consistent pair.
        if self.index_count > 0 && self.vertex_count > 0 {
            pass.set_pipeline(&self.mesh_pipeline);
            pass.set_bind_group(0, &self.uniform_bind_group, &[]);
            pass.set_vertex_buffer(0, self.vertex_buffer.slice(..));
            pass.set_index_buffer(self.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
    }

    /// Copies the off-screen image into an open render pass (egui's, viewport = the view rect).
    pub fn paint_blit(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(target) = self.target.as_ref() else {
            return;
        };
        pass.set_pipeline(&self.blit_pipeline);
        pass.set_bind_group(0, &target.blit_bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

fn buffer(
    device: &wgpu::Device,
    label: &str,
    size: usize,
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size.max(16) as wgpu::BufferAddress,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Uniforms for `camera` on a viewport of `aspect = width / height`: a head light above and to the
/// left of the eye, 35 % ambient (so that faces turned away stay readable).
pub fn mesh_uniforms(camera: &super::camera::OrbitCamera, aspect: f32) -> MeshUniforms {
    let (r, u) = camera.right_up();
    let l = camera.back() + u * 0.6 - r * 0.3;
    let l = l / l.norm().max(1e-6);
    MeshUniforms {
        clip_from_world: camera.clip_from_world(aspect).into(),
        light_dir: l.push(0.0).into(),
        params: [0.35, 0.0, 0.0, 0.0],
    }
}
