//! Render pipelines: shader modules (WGSL through wgpu's front end, SPIR-V
//! and GLSL through passthrough), the vertex buffers and bind group
//! layouts of a [`Layout`], and the pipeline itself.

use std::borrow::Cow;

use super::layout::{Layout, Step};
use super::{
    Backend, DEPTH_FORMAT, Depth, GLSL_ENTRY, Gpu, Pipeline, RuntimeError, Shaders, TextureSet,
    Topology,
};

/// A pipeline's two stages: each one's module and entry point.
struct Stages {
    vertex: (wgpu::ShaderModule, String),
    fragment: (wgpu::ShaderModule, String),
}

impl Gpu {
    fn require_passthrough(&self, what: &str) -> Result<(), RuntimeError> {
        if self
            .device
            .features()
            .contains(wgpu::Features::PASSTHROUGH_SHADERS)
        {
            Ok(())
        } else {
            Err(RuntimeError::Unsupported {
                backend: self.backend,
                adapter: self.adapter_name(),
                what: format!("Features::PASSTHROUGH_SHADERS, which {what} needs"),
            })
        }
    }

    #[expect(
        unsafe_code,
        reason = "passthrough modules are wgpu's only way to run our exact SPIR-V and GLSL"
    )]
    fn passthrough(
        &self,
        descriptor: wgpu::ShaderModuleDescriptorPassthrough<'_>,
    ) -> wgpu::ShaderModule {
        // SAFETY: the words and text come from naga's validated module and
        // are checked by spirv-val and glslangValidator in lightc's tests;
        // the driver compiles them like any application's shaders.
        unsafe { self.device.create_shader_module_passthrough(descriptor) }
    }

    /// Builds the render pipeline for a shader pair under lightc's default
    /// ABI ([`Layout::lightc`]): one dynamic-offset uniform buffer at group
    /// 0, binding 0, position and normal as `Float32x3` at locations 0 and
    /// 1 (24-byte stride), an `Rgba32Float` target, culling off, front
    /// faces counter-clockwise, no depth test.
    pub fn pipeline(
        &self,
        shaders: &Shaders,
        topology: Topology,
    ) -> Result<Pipeline, RuntimeError> {
        self.pipeline_with(shaders, topology, Depth::Off)
    }

    /// [`Gpu::pipeline`], with or without a depth test.
    pub fn pipeline_with(
        &self,
        shaders: &Shaders,
        topology: Topology,
        depth: Depth,
    ) -> Result<Pipeline, RuntimeError> {
        let layout = Layout::lightc(lightc::abi::TRANSFORMS_SIZE, false);
        self.pipeline_for(shaders, &layout, topology, depth, &TextureSet::none(), &[])
    }

    /// [`Gpu::pipeline_with`] for textured shaders: a second vertex buffer
    /// of [`Surface`](super::Surface)s (`Float32x2` at
    /// [`TEXCOORD_LOCATION`](super::TEXCOORD_LOCATION), `Float32x4` at
    /// [`TANGENT_LOCATION`](super::TANGENT_LOCATION)), and bind group
    /// [`TEXTURES_GROUP`](super::TEXTURES_GROUP) holding `set`'s samplers
    /// (filtering where their state filters) and textures (2D or cube,
    /// filterable float where their sampler filters), in increasing binding
    /// order, as the GL backend numbers its units by layout order.
    pub fn textured_pipeline_for(
        &self,
        shaders: &Shaders,
        topology: Topology,
        depth: Depth,
        set: &TextureSet,
    ) -> Result<Pipeline, RuntimeError> {
        let layout = Layout::lightc(lightc::abi::TRANSFORMS_SIZE, true);
        self.pipeline_for(shaders, &layout, topology, depth, set, &[])
    }

    /// The pipeline for a shader pair read through `layout`: its vertex
    /// buffers, one dynamic-offset uniform buffer per block, and, when
    /// the layout has a textures' group, `textures`' samplers and textures
    /// at their bindings in it; with values for the WGSL module's
    /// `override` constants (wgpu's `PipelineCompilationOptions::constants`,
    /// given to both stages): the ubershader's switches in their override
    /// form (`lightc::uber`). Culling is off, front faces
    /// counter-clockwise, the target `Rgba32Float`.
    ///
    /// SPIR-V runs only where every group's bindings are dense
    /// ([`Layout::is_dense`]): wgpu's Vulkan backend numbers a layout's
    /// entries densely and cannot rewrite passthrough SPIR-V to match.
    pub fn pipeline_for(
        &self,
        shaders: &Shaders,
        layout: &Layout,
        topology: Topology,
        depth: Depth,
        textures: &TextureSet,
        constants: &[(String, f64)],
    ) -> Result<Pipeline, RuntimeError> {
        let entries = match layout.textures {
            None if textures.is_empty() => None,
            None => {
                return Err(RuntimeError::Mismatch(
                    "textures need a layout with a textures' group".into(),
                ));
            }
            Some(_) if textures.is_empty() => {
                return Err(RuntimeError::Mismatch(
                    "a layout with a textures' group needs its textures".into(),
                ));
            }
            Some(slot) => {
                if !textures.samplers.iter().any(|s| s.binding == slot.binding) {
                    return Err(RuntimeError::Mismatch(format!(
                        "the layout's first sampler is at binding {}, which the textures \
                         leave without a sampler",
                        slot.binding
                    )));
                }
                Some(texture_entries(textures)?)
            }
        };
        if matches!(shaders, Shaders::SpirV(_)) && !layout.is_dense(textures) {
            return Err(RuntimeError::Mismatch(
                "passthrough SPIR-V needs each bind group's bindings dense from 0: wgpu's \
                 Vulkan backend renumbers a layout's entries densely and cannot rewrite the \
                 SPIR-V's bindings to match (WGSL, which wgpu rewrites, runs with any)"
                    .into(),
            ));
        }
        let constants: Vec<(&str, f64)> = constants.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let compilation_options = || wgpu::PipelineCompilationOptions {
            constants: &constants,
            ..Default::default()
        };
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let stages = self.shader_modules(shaders, layout)?;
        let groups = self.group_layouts(layout, entries.as_deref());
        let group_refs: Vec<Option<&wgpu::BindGroupLayout>> = {
            let count = groups.last().map_or(0, |(g, _)| *g as usize + 1);
            (0..count)
                .map(|g| {
                    groups
                        .iter()
                        .find(|(i, _)| *i as usize == g)
                        .map(|(_, l)| l)
                })
                .collect()
        };
        let pipeline_layout = self
            .device
            .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("lightc"),
                bind_group_layouts: &group_refs,
                immediate_size: 0,
            });
        let attributes: Vec<Vec<wgpu::VertexAttribute>> = layout
            .buffers
            .iter()
            .map(|buffer| {
                let mut offset = 0;
                buffer
                    .attributes
                    .iter()
                    .map(|a| {
                        let attribute = wgpu::VertexAttribute {
                            format: vertex_format(a.format),
                            offset,
                            shader_location: a.location,
                        };
                        offset += u64::from(a.format.size());
                        attribute
                    })
                    .collect()
            })
            .collect();
        let buffers: Vec<Option<wgpu::VertexBufferLayout<'_>>> = layout
            .buffers
            .iter()
            .zip(&attributes)
            .map(|(buffer, attributes)| {
                Some(wgpu::VertexBufferLayout {
                    array_stride: buffer.stride(),
                    step_mode: match buffer.step {
                        Step::Vertex => wgpu::VertexStepMode::Vertex,
                        Step::Instance => wgpu::VertexStepMode::Instance,
                    },
                    attributes,
                })
            })
            .collect();
        let pipeline = self
            .device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("lightc"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &stages.vertex.0,
                    entry_point: Some(&stages.vertex.1),
                    compilation_options: compilation_options(),
                    buffers: &buffers,
                },
                primitive: primitive_state(topology),
                depth_stencil: depth_stencil_state(depth),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &stages.fragment.0,
                    entry_point: Some(&stages.fragment.1),
                    compilation_options: compilation_options(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: wgpu::TextureFormat::Rgba32Float,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            });
        self.check("creating the pipeline", pollster::block_on(scope.pop()))?;
        let texture_bindings = entries.map(|entries| {
            entries
                .iter()
                .filter(|e| matches!(e, Entry::Texture { .. }))
                .map(Entry::binding)
                .collect()
        });
        Ok(Pipeline {
            pipeline,
            topology,
            depth,
            layout: layout.clone(),
            groups,
            textures: texture_bindings,
        })
    }

    /// The shader modules and entry points for `shaders` on this backend:
    /// one WGSL or SPIR-V module for both stages, or one GLSL module each.
    fn shader_modules(&self, shaders: &Shaders, layout: &Layout) -> Result<Stages, RuntimeError> {
        let entry = |name: &str| wgpu::PassthroughShaderEntryPoint {
            name: Cow::Owned(name.to_owned()),
            workgroup_size: (0, 0, 0),
        };
        let (vs, fs) = (layout.vertex_entry.clone(), layout.fragment_entry.clone());
        match (shaders, self.backend) {
            (Shaders::Wgsl(source), _) => {
                let module = self
                    .device
                    .create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some("lightc wgsl"),
                        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)),
                    });
                Ok(Stages {
                    vertex: (module.clone(), vs),
                    fragment: (module, fs),
                })
            }
            (Shaders::SpirV(words), Backend::Vulkan) => {
                self.require_passthrough("SPIR-V")?;
                let module = self.passthrough(wgpu::ShaderModuleDescriptorPassthrough {
                    label: Some("lightc spir-v"),
                    entry_points: Cow::Owned(vec![entry(&vs), entry(&fs)]),
                    spirv: Some(Cow::Borrowed(words)),
                    ..Default::default()
                });
                Ok(Stages {
                    vertex: (module.clone(), vs),
                    fragment: (module, fs),
                })
            }
            (Shaders::Glsl { vertex, fragment }, Backend::Gl) => {
                self.require_passthrough("GLSL")?;
                let stage = |label, source: &String| {
                    self.passthrough(wgpu::ShaderModuleDescriptorPassthrough {
                        label: Some(label),
                        entry_points: Cow::Owned(vec![entry(GLSL_ENTRY)]),
                        glsl: Some(Cow::Borrowed(source)),
                        ..Default::default()
                    })
                };
                Ok(Stages {
                    vertex: (stage("lightc glsl vertex", vertex), GLSL_ENTRY.into()),
                    fragment: (stage("lightc glsl fragment", fragment), GLSL_ENTRY.into()),
                })
            }
            (Shaders::SpirV(_), Backend::Gl) => Err(RuntimeError::Mismatch(
                "SPIR-V runs on the Vulkan backend, not GL".into(),
            )),
            (Shaders::Glsl { .. }, Backend::Vulkan) => Err(RuntimeError::Mismatch(
                "GLSL runs on the GL backend, not Vulkan".into(),
            )),
        }
    }

    /// Each group's bind group layout, in group order: its uniform
    /// buffers (dynamic offsets) and, in the textures' group, the samplers
    /// and the textures (`textures`), all entries in binding order (the
    /// order wgpu's GL backend numbers units in).
    fn group_layouts(
        &self,
        layout: &Layout,
        textures: Option<&[Entry]>,
    ) -> Vec<(u32, wgpu::BindGroupLayout)> {
        let mut groups: Vec<u32> = layout.blocks.iter().map(|b| b.slot.group).collect();
        if let (Some(slot), Some(_)) = (layout.textures, textures) {
            groups.push(slot.group);
        }
        groups.sort_unstable();
        groups.dedup();
        groups
            .into_iter()
            .map(|group| {
                let mut entries: Vec<wgpu::BindGroupLayoutEntry> = layout
                    .blocks
                    .iter()
                    .filter(|b| b.slot.group == group)
                    .map(|b| wgpu::BindGroupLayoutEntry {
                        binding: b.slot.binding,
                        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Uniform,
                            has_dynamic_offset: true,
                            // Blocks with runtime parameters are longer than
                            // the transforms; each render binds its own size.
                            min_binding_size: None,
                        },
                        count: None,
                    })
                    .collect();
                if let (Some(slot), Some(textures)) = (layout.textures, textures) {
                    if slot.group == group {
                        entries.extend(textures.iter().map(texture_layout_entry));
                    }
                }
                entries.sort_by_key(|e| e.binding);
                let label = format!("lightc group {group}");
                let bind_group_layout =
                    self.device
                        .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                            label: Some(&label),
                            entries: &entries,
                        });
                (group, bind_group_layout)
            })
            .collect()
    }
}

/// The layout entry of one entry of the textures' group.
fn texture_layout_entry(e: &Entry) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: e.binding(),
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: match *e {
            Entry::Sampler { filtering, .. } => wgpu::BindingType::Sampler(if filtering {
                wgpu::SamplerBindingType::Filtering
            } else {
                wgpu::SamplerBindingType::NonFiltering
            }),
            Entry::Texture {
                cube, filterable, ..
            } => wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable },
                view_dimension: if cube {
                    wgpu::TextureViewDimension::Cube
                } else {
                    wgpu::TextureViewDimension::D2
                },
                multisampled: false,
            },
        },
        count: None,
    }
}

/// One entry of the textures' group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Entry {
    Sampler {
        binding: u32,
        filtering: bool,
    },
    Texture {
        binding: u32,
        cube: bool,
        filterable: bool,
    },
}

impl Entry {
    fn binding(&self) -> u32 {
        match *self {
            Entry::Sampler { binding, .. } | Entry::Texture { binding, .. } => binding,
        }
    }
}

/// wgpu's name for a vertex format.
fn vertex_format(format: lightc::abi::VertexFormat) -> wgpu::VertexFormat {
    use lightc::abi::VertexFormat as F;
    match format {
        F::Float32x2 => wgpu::VertexFormat::Float32x2,
        F::Float32x3 => wgpu::VertexFormat::Float32x3,
        F::Float32x4 => wgpu::VertexFormat::Float32x4,
        F::Float16x2 => wgpu::VertexFormat::Float16x2,
        F::Float16x4 => wgpu::VertexFormat::Float16x4,
    }
}

/// The topology, culling off, front faces counter-clockwise.
fn primitive_state(topology: Topology) -> wgpu::PrimitiveState {
    wgpu::PrimitiveState {
        topology: match topology {
            Topology::Points => wgpu::PrimitiveTopology::PointList,
            Topology::Triangles => wgpu::PrimitiveTopology::TriangleList,
        },
        strip_index_format: None,
        front_face: wgpu::FrontFace::Ccw,
        cull_mode: None,
        unclipped_depth: false,
        polygon_mode: wgpu::PolygonMode::Fill,
        conservative: false,
    }
}

/// No depth buffer, or a [`DEPTH_FORMAT`] one with a `Less` test.
fn depth_stencil_state(depth: Depth) -> Option<wgpu::DepthStencilState> {
    match depth {
        Depth::Off => None,
        Depth::Test => Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
    }
}

/// The textures' group for `set`: its samplers (filtering where their state
/// filters) and textures (filterable where their sampler filters), in
/// binding order; two entries at one binding are refused.
fn texture_entries(set: &TextureSet) -> Result<Vec<Entry>, RuntimeError> {
    let mut entries: Vec<Entry> = set
        .samplers
        .iter()
        .map(|s| Entry::Sampler {
            binding: s.binding,
            filtering: s.sampler.filters(),
        })
        .collect();
    for t in &set.textures {
        let filtering = set.sampler_of(t).is_some_and(|s| s.filters());
        entries.push(Entry::Texture {
            binding: t.binding,
            cube: t.cube,
            filterable: filtering,
        });
    }
    entries.sort_by_key(Entry::binding);
    if entries.windows(2).any(|w| w[0].binding() == w[1].binding()) {
        return Err(RuntimeError::Mismatch(format!(
            "two entries of the textures' group share a binding: {entries:?}"
        )));
    }
    Ok(entries)
}
