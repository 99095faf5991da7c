//! A pipeline's [`Layout`]: how it reads its inputs. The vertex buffers
//! and each attribute's source, format and location; the uniform blocks a
//! draw fills, each at its group and binding; the textures' group; the
//! entry points.
//!
//! [`Layout::lightc`] is lightc's default ABI, the layout every pipeline
//! had before the ABI could be chosen; [`Layout::of`] reads a compiled
//! scene's [`Interface`]. A shader of the application's own (the module
//! form's user shader) describes its layout the same way.

use lightc::abi::{self, AttributeKind, Interface, ResourceKind, Slot, VertexFormat};

use super::{RuntimeError, Surface, Vertex};

/// Where an attribute's values come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Source {
    /// The [`Vertex`]'s position.
    Position,
    /// The [`Vertex`]'s normal.
    Normal,
    /// The [`Surface`]'s texture coordinate.
    TexCoord,
    /// The [`Surface`]'s tangent.
    Tangent,
    /// The same value for every vertex (or instance): an identity matrix's
    /// column, say.
    Constant([f32; 4]),
}

/// One attribute of a vertex buffer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attribute {
    /// What it holds.
    pub source: Source,
    /// How the buffer stores it; a wider format than the source is padded
    /// with `(…, 0, 1)`-style components: 0 for z, 1 for w.
    pub format: VertexFormat,
    /// Its shader location.
    pub location: u32,
}

/// How often a buffer advances.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Once per vertex.
    Vertex,
    /// Once per instance (every draw draws one instance).
    Instance,
}

/// One vertex buffer: its attributes, packed in order with no gaps.
#[derive(Clone, Debug, PartialEq)]
pub struct Buffer {
    /// Per vertex or per instance.
    pub step: Step,
    /// The attributes in buffer order.
    pub attributes: Vec<Attribute>,
}

impl Buffer {
    /// The byte stride: the attributes' sizes, summed.
    pub fn stride(&self) -> u64 {
        self.attributes
            .iter()
            .map(|a| u64::from(a.format.size()))
            .sum()
    }

    /// Whether the buffer reads the [`Surface`]s.
    pub fn reads_surfaces(&self) -> bool {
        self.attributes
            .iter()
            .any(|a| matches!(a.source, Source::TexCoord | Source::Tangent))
    }

    /// The buffer's bytes for these vertices (one element per instance
    /// buffer), each value converted to its format.
    pub fn bytes(&self, vertices: &[Vertex], surfaces: &[Surface]) -> Vec<u8> {
        let count = match self.step {
            Step::Vertex => vertices.len(),
            Step::Instance => 1,
        };
        let mut out = Vec::with_capacity(count * self.stride() as usize);
        for i in 0..count {
            for a in &self.attributes {
                let value = match a.source {
                    Source::Position => widen(&vertices[i].position),
                    Source::Normal => widen(&vertices[i].normal),
                    Source::TexCoord => widen(&surfaces[i].texcoord),
                    Source::Tangent => widen(&surfaces[i].tangent),
                    Source::Constant(v) => v,
                };
                put(&mut out, a.format, value);
            }
        }
        out
    }
}

/// A value padded to four components: missing z is 0 and missing w 1.
fn widen(v: &[f32]) -> [f32; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    out[..v.len()].copy_from_slice(v);
    out
}

/// Appends `value`'s first components in `format`. An `f16` format rounds
/// to nearest; the validation plan gives it values `f16` holds exactly.
fn put(out: &mut Vec<u8>, format: VertexFormat, value: [f32; 4]) {
    let n = usize::from(format.components());
    for &x in &value[..n] {
        if format.is_half() {
            out.extend_from_slice(&half::f16::from_f32(x).to_le_bytes());
        } else {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
}

/// One uniform buffer a draw fills.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Block {
    /// Its group and binding.
    pub slot: Slot,
    /// Its size in bytes.
    pub size: u32,
}

/// How a pipeline reads its inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The vertex entry point (WGSL and SPIR-V; GLSL's is `main`).
    pub vertex_entry: String,
    /// The fragment entry point.
    pub fragment_entry: String,
    /// The vertex buffers, bound at slots 0, 1, ... in order.
    pub buffers: Vec<Buffer>,
    /// The uniform buffers. A [`Draw`](super::Draw)'s `uniforms` are
    /// their bytes one after another, in this order.
    pub blocks: Vec<Block>,
    /// The textures' group and the first sampler's binding, for a textured
    /// pipeline (the further samplers' and the textures' own bindings come
    /// with the [`TextureSet`](super::TextureSet)).
    pub textures: Option<Slot>,
}

fn attribute(source: Source, format: VertexFormat, location: u32) -> Attribute {
    Attribute {
        source,
        format,
        location,
    }
}

impl Layout {
    /// lightc's default ABI: position and normal `Float32x3` at locations
    /// 0 and 1 in one buffer (stride 24); for a textured pipeline, the
    /// texture coordinate (`Float32x2`, location 2) and the tangent
    /// (`Float32x4`, location 3) in a second; one uniform block of `size`
    /// bytes at group 0, binding 0; the textures in group 1, the sampler
    /// at binding 0.
    pub fn lightc(size: u32, textured: bool) -> Layout {
        let mut buffers = vec![Buffer {
            step: Step::Vertex,
            attributes: vec![
                attribute(
                    Source::Position,
                    VertexFormat::Float32x3,
                    abi::POSITION_LOCATION,
                ),
                attribute(
                    Source::Normal,
                    VertexFormat::Float32x3,
                    abi::NORMAL_LOCATION,
                ),
            ],
        }];
        if textured {
            buffers.push(Buffer {
                step: Step::Vertex,
                attributes: vec![
                    attribute(
                        Source::TexCoord,
                        VertexFormat::Float32x2,
                        abi::TEXCOORD_LOCATION,
                    ),
                    attribute(
                        Source::Tangent,
                        VertexFormat::Float32x4,
                        abi::TANGENT_LOCATION,
                    ),
                ],
            });
        }
        Layout {
            vertex_entry: abi::VERTEX_ENTRY.into(),
            fragment_entry: abi::FRAGMENT_ENTRY.into(),
            buffers,
            blocks: vec![Block {
                slot: Slot {
                    group: abi::TRANSFORMS_GROUP,
                    binding: abi::TRANSFORMS_BINDING,
                },
                size,
            }],
            textures: textured.then_some(Slot {
                group: abi::TEXTURES_GROUP,
                binding: abi::SAMPLER_BINDING,
            }),
        }
    }

    /// The layout of a compiled scene's whole shaders under its ABI: the
    /// position and normal in one buffer, the texture coordinate and the
    /// tangent (those declared) in a second, each at its chosen location
    /// and format; lightc's block (when declared), then the application's
    /// transforms (when the ABI has them); the textures' group.
    pub fn of(interface: &Interface) -> Result<Layout, RuntimeError> {
        let (vertex_entry, fragment_entry) = interface.entry_points.clone().ok_or_else(|| {
            RuntimeError::Mismatch(
                "the module form has no entry points: draw it through a shader of your own".into(),
            )
        })?;
        let mut geometry = Vec::new();
        let mut surface = Vec::new();
        for &(kind, choice) in &interface.attributes {
            let source = match kind {
                AttributeKind::Position => Source::Position,
                AttributeKind::Normal => Source::Normal,
                AttributeKind::TexCoord => Source::TexCoord,
                AttributeKind::Tangent => Source::Tangent,
            };
            let a = attribute(source, choice.format, choice.location);
            match kind {
                AttributeKind::Position | AttributeKind::Normal => geometry.push(a),
                AttributeKind::TexCoord | AttributeKind::Tangent => surface.push(a),
            }
        }
        let mut buffers = vec![Buffer {
            step: Step::Vertex,
            attributes: geometry,
        }];
        if !surface.is_empty() {
            buffers.push(Buffer {
                step: Step::Vertex,
                attributes: surface,
            });
        }
        let block = |kind: ResourceKind| {
            interface.find(|k| k == kind).map(|r| Block {
                slot: r.slot,
                size: match kind {
                    ResourceKind::Uniforms { size } => size,
                    _ => abi::TRANSFORMS_SIZE,
                },
            })
        };
        let mut blocks = Vec::new();
        if let Some(r) = interface.uniforms() {
            blocks.extend(block(r.kind));
        }
        blocks.extend(block(ResourceKind::Transforms));
        Ok(Layout {
            vertex_entry,
            fragment_entry,
            buffers,
            blocks,
            textures: interface.sampler().map(|r| r.slot),
        })
    }

    /// The bind groups the layout uses with these textures, in increasing order.
    pub fn groups(&self, textures: &super::TextureSet) -> Vec<u32> {
        let mut groups: Vec<u32> = self.blocks.iter().map(|b| b.slot.group).collect();
        if let Some(slot) = self.textures.filter(|_| !textures.is_empty()) {
            groups.push(slot.group);
        }
        groups.sort_unstable();
        groups.dedup();
        groups
    }

    /// Whether every group's bindings, the textures' included, are 0, 1,
    /// 2, ... in order, as passthrough SPIR-V on wgpu's Vulkan backend
    /// needs (wgpu numbers a layout's entries densely and cannot rewrite
    /// the SPIR-V's bindings to match).
    pub fn is_dense(&self, textures: &super::TextureSet) -> bool {
        self.groups(textures).into_iter().all(|g| {
            let mut bindings: Vec<u32> = self
                .blocks
                .iter()
                .filter(|b| b.slot.group == g)
                .map(|b| b.slot.binding)
                .collect();
            if self.textures.is_some_and(|s| s.group == g) {
                bindings.extend(textures.samplers.iter().map(|s| s.binding));
                bindings.extend(textures.textures.iter().map(|t| t.binding));
            }
            bindings.sort_unstable();
            bindings.iter().enumerate().all(|(i, &b)| b == i as u32)
        })
    }

    /// The total size of a draw's uniform bytes.
    pub fn uniform_size(&self) -> usize {
        self.blocks.iter().map(|b| b.size as usize).sum()
    }
}
