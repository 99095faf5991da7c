//! The [`Plan`]: where each sample is drawn (points on their own pixels,
//! triangles with their vertices on pixel corners) and what each checked
//! pixel is expected to hold: the interpreter's value and its bound.
//!
//! A program that samples textures is evaluated, at each pixel of a
//! triangle, with the 2 × 2 quad of fragments the pixel is shaded in (the
//! helpers outside the triangle extrapolated from the same plane): their
//! differences are a sample's derivatives, which choose its level of
//! detail. Its triangles' texture coordinates are laid out with known
//! gradients ([`texcoord_gradient`]), from magnified to minified past the
//! last level, so every level and every blend between two is drawn.

use super::raster::{
    barycentrics_at, covered_pixels, interpolate, on_corner, pixel_ndc, triangle_corners,
};
use super::samples::surfaces;
use super::{runtime_surface, vertex};
use crate::{Size, Topology, Vertex};
use lightc::interp::bounds::{self, Bound, ColorBound, Limits};
use lightc::interp::{self, Env, Textures, Uniforms, Value};
use lightc::ir::{Expr, Handle};
use lightc::{Compiled, Sample, Surface};

/// The width of every render target, in pixels.
pub const TARGET_WIDTH: u32 = 64;
/// The side of one triangle's square tile, in pixels.
pub const TILE: u32 = 16;

/// What a sample is: a point, or a pixel of a triangle.
#[derive(Clone, Debug, PartialEq)]
pub enum Probe {
    /// A point drawn on its own pixel; the fragment sees the sample itself.
    Point {
        /// The sample's index in the plan's samples.
        sample: usize,
    },
    /// A pixel inside a triangle of three samples.
    Fragment {
        /// The samples at the triangle's vertices.
        vertices: [usize; 3],
        /// The pixel.
        pixel: (u32, u32),
        /// The pixel centre's barycentrics.
        barycentrics: [f64; 3],
        /// Whether the triangle faces front.
        front: bool,
        /// Whether the pixel centre lies on an edge (the rasterizer's
        /// tie-breaking rule decides whether it is drawn).
        on_edge: bool,
    },
}

/// One pixel's expectation.
#[derive(Clone, Debug)]
pub(super) struct Expected {
    pub(super) probe: Probe,
    /// The uniform set's index.
    pub(super) uniforms: usize,
    /// Where the pixel is in its render's target.
    pub(super) pixel: usize,
    pub(super) interp: [f32; 4],
    pub(super) bound: ColorBound,
}

/// One render: its draws and target, and the pixels it is checked at.
/// The fields are the plan's; a consumer's runner reads them through the
/// accessors.
#[derive(Clone, Debug)]
pub struct Render {
    pub(super) topology: Topology,
    pub(super) size: Size,
    pub(super) vertices: Vec<Vertex>,
    /// One texture coordinate and tangent per vertex (textured programs only).
    pub(super) surfaces: Vec<crate::Surface>,
    /// Each draw's uniform values and vertices; `run` packs the values
    /// into the blocks of the shaders it draws with.
    pub(super) draws: Vec<(Uniforms<f64>, std::ops::Range<u32>)>,
    /// The same draws packed as the compiled whole shaders read them
    /// (`Compiled::draw_bytes`, under the scene's ABI), for the consumers;
    /// empty for the module form, whose user shader packs its own.
    pub(super) packed: Vec<crate::Draw>,
    pub(super) expected: Vec<Expected>,
}

impl Render {
    /// Points or triangles.
    pub fn topology(&self) -> Topology {
        self.topology
    }

    /// The target's size.
    pub fn size(&self) -> Size {
        self.size
    }

    /// The vertices, position and normal.
    pub fn vertices(&self) -> &[Vertex] {
        &self.vertices
    }

    /// One texture coordinate and tangent per vertex (textured programs
    /// only; empty otherwise).
    pub fn surfaces(&self) -> &[crate::Surface] {
        &self.surfaces
    }

    /// The draws, in order: each one's uniform bytes (as the compiled
    /// whole shaders read them) and vertex range.
    pub fn draws(&self) -> &[crate::Draw] {
        &self.packed
    }
}

/// Everything needed to check one compiled scene on any target: the
/// renders, and each checked pixel's interpreter value and bound.
#[derive(Clone, Debug)]
pub struct Plan {
    pub(super) samples: Vec<Sample>,
    /// Each sample's texture coordinate and tangent ([`surfaces`]).
    pub(super) surfaces: Vec<Surface>,
    pub(super) uniforms: Vec<Uniforms<f64>>,
    pub(super) renders: Vec<Render>,
    /// The textures the expectations were computed with, which a run binds.
    pub(super) textures: Textures,
    /// The sampler precision the bounds allow (`PlanOptions::limits`).
    pub(super) limits: Limits,
    /// Triangles dropped because their vertices could not be placed on
    /// pixel corners within the snapping margin.
    pub skipped_triangles: usize,
}

/// How two reports of one plan compare ([`Plan::agreement`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Agreement {
    /// Pixels both drew.
    pub compared: usize,
    /// Of which, pixels whose two colours one alternative of the bound holds.
    pub agreed: usize,
    /// The largest difference of a component between the two.
    pub max_difference: f64,
    /// The widest bound of an agreeing component.
    pub max_width: f64,
}

impl Agreement {
    /// Whether every pixel compared agreed, and some were.
    pub fn all(&self) -> bool {
        self.compared > 0 && self.agreed == self.compared
    }
}

/// How many samples a plan takes and how.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlanOptions {
    /// Draw every sample as a point.
    pub points: bool,
    /// Draw this many triangles per uniform set (of consecutive samples).
    pub triangles: usize,
    /// The sampler precision texture samples are held to: the adapter's
    /// (`Gpu::texture_limits`) where the plan runs on one adapter.
    pub limits: Limits,
}

impl Default for PlanOptions {
    /// Points, 16 triangles per uniform set, and the precision any
    /// conforming Vulkan or GL adapter may have.
    fn default() -> Self {
        PlanOptions {
            points: true,
            triangles: 16,
            limits: Limits {
                srgb_after_filter: true,
                ..Limits::VULKAN_MINIMUM
            },
        }
    }
}

/// One vertex's varyings, in [`Program::varyings`](lightc::ir::Program::varyings)
/// order: each one's interpreter value and bound.
type Varyings = Vec<(Value<f32>, Bound)>;

/// One lane of a quad: its varyings' interpreter values and bounds.
type QuadLane = (Vec<(Handle, Value<f32>)>, Vec<(Handle, Bound)>);

/// Whether the program samples a texture (its values depend on derivatives).
fn samples_textures(compiled: &Compiled) -> bool {
    let program = compiled.program();
    let live = program.live();
    program
        .nodes
        .iter()
        .zip(live)
        .any(|(node, live)| live && matches!(node.expr, Expr::Sample { .. }))
}

/// One placed triangle: its samples, their pixel corners, its facing and
/// the uniforms of its draw, as the shaders see them.
struct Triangle {
    vertices: [usize; 3],
    corners: [(i64, i64); 3],
    front: bool,
    uniforms: Uniforms<f32>,
    /// Each vertex's texture coordinate and tangent.
    surfaces: [Surface; 3],
}

fn f32_env(
    sample: &Sample,
    surface: &Surface,
    front_facing: bool,
    uniforms: &Uniforms<f32>,
    textures: &Textures,
) -> Env<f32> {
    Env {
        position: sample.position.map(|x| x as f32),
        normal: sample.normal.map(|x| x as f32),
        texcoord: surface.texcoord.map(|x| x as f32),
        tangent: surface.tangent.map(|x| x as f32),
        front_facing,
        uniforms: uniforms.clone(),
        textures: textures.clone(),
    }
}

/// The gradient `∂(u, v)/∂(x, y)` (columns `∂/∂x`, `∂/∂y`) of triangle
/// `t` of `count`, for textures of at most `size` texels a side: a
/// rotation and a stretch, scaled so that the level of detail runs from
/// −1.5 (magnified) to 1.5 past the last level across the triangles.
pub fn texcoord_gradient(t: usize, count: usize, size: u32) -> [[f64; 2]; 2] {
    let levels = f64::from(size.max(1)).log2();
    let f = if count > 1 {
        t as f64 / (count - 1) as f64
    } else {
        0.5
    };
    let lambda = -1.5 + f * (levels + 3.0);
    let scale = lambda.exp2() / f64::from(size.max(1));
    let angle = 0.4 + 1.3 * t as f64;
    let stretch = [1.0, 0.75, 0.5][t % 3];
    let (s, c) = angle.sin_cos();
    [
        [scale * c, scale * s],
        [-scale * s * stretch, scale * c * stretch],
    ]
}

/// The colour and interpreter value the program gives `env`, with varyings.
fn expect(
    compiled: &Compiled,
    env: &Env<f32>,
    interp_varyings: &[(Handle, Value<f32>)],
    bound_varyings: &[(Handle, Bound)],
    limits: &Limits,
) -> ([f32; 4], ColorBound) {
    let program = compiled.program();
    let values = interp::eval_all(program, env, interp_varyings);
    let value = values[program.color.index()].as_vec4();
    (value, bounds::color(program, env, bound_varyings, limits))
}

/// The samples as the vertex buffer holds them: each attribute the
/// shaders read in an `f16` format rounded to `f16` (which the GPU then
/// widens to `f32` exactly), so that the interpreter sees what the GPU sees.
fn quantized_samples(compiled: &Compiled, samples: &[Sample]) -> Vec<Sample> {
    let half = |kind| is_half(compiled, kind);
    let (position, normal) = (
        half(lightc::abi::AttributeKind::Position),
        half(lightc::abi::AttributeKind::Normal),
    );
    samples
        .iter()
        .map(|s| Sample {
            position: if position {
                s.position.map(to_half)
            } else {
                s.position
            },
            normal: if normal {
                s.normal.map(to_half)
            } else {
                s.normal
            },
        })
        .collect()
}

/// The surfaces as the vertex buffer holds them (see [`quantized_samples`]).
fn quantized_surfaces(compiled: &Compiled, surfaces: Vec<Surface>) -> Vec<Surface> {
    surfaces
        .into_iter()
        .map(|s| quantized_surface(compiled, s))
        .collect()
}

/// One surface as the vertex buffer holds it.
fn quantized_surface(compiled: &Compiled, s: Surface) -> Surface {
    let texcoord = is_half(compiled, lightc::abi::AttributeKind::TexCoord);
    let tangent = is_half(compiled, lightc::abi::AttributeKind::Tangent);
    Surface {
        texcoord: if texcoord {
            s.texcoord.map(to_half)
        } else {
            s.texcoord
        },
        tangent: if tangent {
            s.tangent.map(to_half)
        } else {
            s.tangent
        },
    }
}

fn is_half(compiled: &Compiled, kind: lightc::abi::AttributeKind) -> bool {
    compiled
        .interface()
        .attributes
        .iter()
        .any(|&(k, a)| k == kind && a.format.is_half())
}

/// A draw packed for the whole shaders (none for the module form).
fn pack(
    compiled: &Compiled,
    packed: &mut Vec<crate::Draw>,
    uniforms: &Uniforms<f64>,
    range: std::ops::Range<u32>,
) {
    if compiled.interface().module.is_none() {
        packed.push(crate::Draw {
            uniforms: compiled.draw_bytes(uniforms),
            range,
        });
    }
}

/// `x` through `f32` to the nearest `f16`, as the harness writes it.
fn to_half(x: f64) -> f64 {
    f64::from(half::f16::from_f32(x as f32).to_f32())
}

impl Plan {
    /// Plans the checks of `samples` under each uniform set: the points,
    /// then triangles of consecutive samples, with the spec's texels bound.
    /// Samples whose attributes the shaders read in an `f16` format are
    /// rounded to `f16` first.
    pub fn new(
        compiled: &Compiled,
        samples: &[Sample],
        uniforms: &[Uniforms<f64>],
        options: PlanOptions,
    ) -> Plan {
        Plan::with_textures(compiled, compiled.textures(), samples, uniforms, options)
    }

    /// [`Plan::new`] with other textures bound (in the program's texture
    /// order, of any size and contents): what an application binds at
    /// run time, which the same shaders sample.
    pub fn with_textures(
        compiled: &Compiled,
        textures: &Textures,
        samples: &[Sample],
        uniforms: &[Uniforms<f64>],
        options: PlanOptions,
    ) -> Plan {
        let samples = quantized_samples(compiled, samples);
        let mut plan = Plan {
            surfaces: quantized_surfaces(compiled, surfaces(&samples)),
            samples,
            uniforms: uniforms.to_vec(),
            renders: Vec::new(),
            textures: textures.clone(),
            limits: options.limits,
            skipped_triangles: 0,
        };
        for (u, uniforms) in uniforms.iter().enumerate() {
            if options.points && !plan.samples.is_empty() {
                plan.renders.push(plan.points(compiled, u, uniforms));
            }
            if options.triangles > 0 && plan.samples.len() >= 3 {
                let render = plan.triangles(compiled, u, uniforms, options.triangles);
                plan.renders.push(render);
            }
        }
        plan
    }

    fn points(&self, compiled: &Compiled, u: usize, uniforms: &Uniforms<f64>) -> Render {
        let width = TARGET_WIDTH;
        let height = (self.samples.len() as u32).div_ceil(width);
        let size = Size { width, height };
        let mut render = Render {
            topology: Topology::Points,
            size,
            vertices: Vec::new(),
            surfaces: Vec::new(),
            draws: Vec::new(),
            packed: Vec::new(),
            expected: Vec::new(),
        };
        let textured = !compiled.program().textures.is_empty();
        for (i, sample) in self.samples.iter().enumerate() {
            let (x, y) = (i as u32 % width, i as u32 / width);
            let (cx, cy) = pixel_ndc(f64::from(x) + 0.5, f64::from(y) + 0.5, size);
            // Clip = 0 · eye + (cx, cy, ½, 1): exact whatever the eye position.
            let mut draw_uniforms = uniforms.clone();
            draw_uniforms.projection = [[0.0; 4], [0.0; 4], [0.0; 4], [cx, cy, 0.5, 1.0]];
            let f32_uniforms = draw_uniforms.to::<f32>();
            let env = f32_env(
                sample,
                &self.surfaces[i],
                true,
                &f32_uniforms,
                &self.textures,
            );
            let (interp, bound) = expect(compiled, &env, &[], &[], &self.limits);
            render.vertices.push(vertex(sample));
            if textured {
                render.surfaces.push(runtime_surface(&self.surfaces[i]));
            }
            let range = i as u32..i as u32 + 1;
            pack(compiled, &mut render.packed, &draw_uniforms, range.clone());
            render.draws.push((draw_uniforms, range));
            render.expected.push(Expected {
                probe: Probe::Point { sample: i },
                uniforms: u,
                pixel: (y * width + x) as usize,
                interp,
                bound,
            });
        }
        render
    }

    fn triangles(
        &mut self,
        compiled: &Compiled,
        u: usize,
        uniforms: &Uniforms<f64>,
        count: usize,
    ) -> Render {
        let program = compiled.program();
        let varyings = program.varyings();
        let tiles = TARGET_WIDTH / TILE;
        let size = Size {
            width: TARGET_WIDTH,
            height: TILE * (count as u32).div_ceil(tiles),
        };
        let mut render = Render {
            topology: Topology::Triangles,
            size,
            vertices: Vec::new(),
            surfaces: Vec::new(),
            draws: Vec::new(),
            packed: Vec::new(),
            expected: Vec::new(),
        };
        let textured = !program.textures.is_empty();
        let n = self.samples.len();
        for t in 0..count {
            let vertices = [(3 * t) % n, (3 * t + 1) % n, (3 * t + 2) % n];
            let (tx, ty) = ((t as u32 % tiles) * TILE, (t as u32 / tiles) * TILE);
            // Vertices on pixel corners of the tile; odd triangles wind the
            // other way (clockwise on screen: back faces).
            let front = t % 2 == 0;
            let corners = triangle_corners(t, front, tx, ty);
            let Some(projection) = self.projection(uniforms, vertices, corners, size) else {
                self.skipped_triangles += 1;
                continue;
            };
            let mut draw_uniforms = uniforms.clone();
            draw_uniforms.projection = projection;
            let triangle = Triangle {
                vertices,
                corners,
                front,
                uniforms: draw_uniforms.to::<f32>(),
                surfaces: self.triangle_surfaces(compiled, vertices, corners, t, count),
            };
            let Some(at_vertex) = self.at_vertices(compiled, &varyings, &triangle, size) else {
                self.skipped_triangles += 1;
                continue;
            };
            let first = render.vertices.len() as u32;
            render
                .vertices
                .extend(vertices.iter().map(|&s| vertex(&self.samples[s])));
            if textured {
                render
                    .surfaces
                    .extend(triangle.surfaces.iter().map(runtime_surface));
            }
            pack(
                compiled,
                &mut render.packed,
                &draw_uniforms,
                first..first + 3,
            );
            render.draws.push((draw_uniforms, first..first + 3));
            let fragments = self.fragments(compiled, &varyings, &at_vertex, &triangle, u, size);
            render.expected.extend(fragments);
        }
        render
    }

    /// Each vertex's varyings: their values and bounds, in `varyings`'
    /// order. `None` when a vertex's clip position, as a GPU may compute
    /// it, could miss its pixel corner ([`on_corner`]).
    fn at_vertices(
        &self,
        compiled: &Compiled,
        varyings: &[Handle],
        triangle: &Triangle,
        size: Size,
    ) -> Option<Vec<Varyings>> {
        let program = compiled.program();
        let mut at_vertex = Vec::new();
        let mut placed = true;
        for (k, &s) in triangle.vertices.iter().enumerate() {
            let env = f32_env(
                &self.samples[s],
                &triangle.surfaces[k],
                triangle.front,
                &triangle.uniforms,
                &self.textures,
            );
            let values = interp::eval_all(program, &env, &[]);
            let bounds = bounds::eval_all(program, &env, &[], &[], &self.limits).values;
            placed &= on_corner(&bounds[program.position.index()], triangle.corners[k], size);
            let of = |h: Handle| match program.node(h).expr {
                Expr::Varying(inner) => (values[inner.index()], bounds[inner.index()]),
                _ => unreachable!("varyings() returns varyings"),
            };
            at_vertex.push(varyings.iter().map(|&h| of(h)).collect::<Vec<_>>());
        }
        placed.then_some(at_vertex)
    }

    /// The surfaces at a triangle's vertices: each sample's own, or for
    /// a program that samples textures, texture coordinates on a plane
    /// whose gradient is [`texcoord_gradient`] (centred on the first
    /// sample's coordinate), so the levels of detail are known.
    fn triangle_surfaces(
        &self,
        compiled: &Compiled,
        vertices: [usize; 3],
        corners: [(i64, i64); 3],
        t: usize,
        count: usize,
    ) -> [Surface; 3] {
        let mut surfaces = vertices.map(|s| self.surfaces[s]);
        if !samples_textures(compiled) {
            return surfaces;
        }
        let size = self
            .textures
            .iter()
            .map(|image| image.size()[0].max(image.size()[1]))
            .max()
            .unwrap_or(1);
        let [dx, dy] = texcoord_gradient(t, count, size);
        let origin = self.surfaces[vertices[0]].texcoord;
        for (k, surface) in surfaces.iter_mut().enumerate() {
            let (x, y) = (
                (corners[k].0 - corners[0].0) as f64,
                (corners[k].1 - corners[0].1) as f64,
            );
            surface.texcoord = [
                origin[0] + x * dx[0] + y * dy[0],
                origin[1] + x * dx[1] + y * dy[1],
            ];
            // As the vertex buffer holds it, in an `f16` format.
            *surface = quantized_surface(compiled, *surface);
        }
        surfaces
    }

    /// The expectation at every pixel the triangle covers: the varyings
    /// interpolated from `at_vertex` at the pixel centre, the rest of the
    /// inputs the first vertex's. A program that samples textures is
    /// evaluated on the pixel's 2 × 2 quad ([`Plan::quad_expectation`]).
    fn fragments(
        &self,
        compiled: &Compiled,
        varyings: &[Handle],
        at_vertex: &[Varyings],
        triangle: &Triangle,
        u: usize,
        size: Size,
    ) -> Vec<Expected> {
        let Triangle {
            vertices,
            corners,
            front,
            ..
        } = *triangle;
        let first = vertices[0];
        let env = f32_env(
            &self.samples[first],
            &triangle.surfaces[0],
            front,
            &triangle.uniforms,
            &self.textures,
        );
        let quads = samples_textures(compiled);
        let at = |barycentrics: [f64; 3]| {
            let mut interp_varyings = Vec::new();
            let mut bound_varyings = Vec::new();
            for (j, &h) in varyings.iter().enumerate() {
                let per_vertex: [(Value<f32>, Bound); 3] =
                    [at_vertex[0][j], at_vertex[1][j], at_vertex[2][j]];
                let (value, bound) = interpolate(&per_vertex, corners, barycentrics, size);
                interp_varyings.push((h, value));
                bound_varyings.push((h, bound));
            }
            (interp_varyings, bound_varyings)
        };
        let mut expected = Vec::new();
        for (pixel, barycentrics, on_edge) in covered_pixels(corners) {
            let (interp, bound) = if quads {
                let (x, y) = (i64::from(pixel.0), i64::from(pixel.1));
                let lanes: [_; 4] = std::array::from_fn(|k| {
                    let lane = ((x & !1) + (k as i64 & 1), (y & !1) + (k as i64 >> 1));
                    at(barycentrics_at(corners, lane))
                });
                let lane = ((x & 1) + 2 * (y & 1)) as usize;
                self.quad_expectation(compiled, &env, &lanes, lane)
            } else {
                let (interp_varyings, bound_varyings) = at(barycentrics);
                expect(
                    compiled,
                    &env,
                    &interp_varyings,
                    &bound_varyings,
                    &self.limits,
                )
            };
            expected.push(Expected {
                probe: Probe::Fragment {
                    vertices,
                    pixel,
                    barycentrics,
                    front,
                    on_edge,
                },
                uniforms: u,
                pixel: (pixel.1 * size.width + pixel.0) as usize,
                interp,
                bound,
            });
        }
        expected
    }

    /// The interpreter's value and the bound at lane `lane` of a quad
    /// whose lanes have the varyings `lanes` (values and bounds).
    fn quad_expectation(
        &self,
        compiled: &Compiled,
        env: &Env<f32>,
        lanes: &[QuadLane; 4],
        lane: usize,
    ) -> ([f32; 4], ColorBound) {
        let program = compiled.program();
        let envs: [Env<f32>; 4] = std::array::from_fn(|_| env.clone());
        let interp_varyings: [Vec<(Handle, Value<f32>)>; 4] =
            std::array::from_fn(|k| lanes[k].0.clone());
        let values = interp::eval_quad(program, &envs, &interp_varyings);
        let value = values[lane][program.color.index()].as_vec4();
        let bound_lanes: [bounds::Lane<'_>; 4] =
            std::array::from_fn(|k| (env, lanes[k].1.as_slice()));
        let bound = bounds::color_quad(program, &bound_lanes, lane, &self.limits);
        (value, bound)
    }

    /// A projection taking the three samples' eye positions to the window
    /// corners, affinely (w = 1), with depth ½. `None` when the eye-space
    /// triangle is degenerate.
    fn projection(
        &self,
        uniforms: &Uniforms<f64>,
        vertices: [usize; 3],
        corners: [(i64, i64); 3],
        size: Size,
    ) -> Option<[[f64; 4]; 4]> {
        use glam::{DMat4, DVec3, DVec4};
        let mv = DMat4::from_cols_array_2d(&uniforms.model_view);
        let eye: Vec<DVec3> = vertices
            .iter()
            .map(|&s| (mv * DVec3::from(self.samples[s].position).extend(1.0)).truncate())
            .collect();
        let normal = (eye[1] - eye[0]).cross(eye[2] - eye[0]);
        let scale = (eye[1] - eye[0]).length() * (eye[2] - eye[0]).length();
        if normal.length().is_nan() || normal.length() <= 1e-6 * scale {
            return None;
        }
        let n = normal.normalize();
        // Rows: [eᵢ, 1] for each vertex, and [n, 0] (nothing moves off-plane).
        let m = DMat4::from_cols(
            DVec4::new(eye[0].x, eye[1].x, eye[2].x, n.x),
            DVec4::new(eye[0].y, eye[1].y, eye[2].y, n.y),
            DVec4::new(eye[0].z, eye[1].z, eye[2].z, n.z),
            DVec4::new(1.0, 1.0, 1.0, 0.0),
        );
        if m.determinant().abs() < 1e-12 {
            return None;
        }
        let inverse = m.inverse();
        let ndc: Vec<(f64, f64)> = corners
            .iter()
            .map(|&(x, y)| pixel_ndc(x as f64, y as f64, size))
            .collect();
        let row_x = inverse * DVec4::new(ndc[0].0, ndc[1].0, ndc[2].0, 0.0);
        let row_y = inverse * DVec4::new(ndc[0].1, ndc[1].1, ndc[2].1, 0.0);
        let mut p = [[0.0; 4]; 4];
        for c in 0..4 {
            p[c][0] = row_x[c];
            p[c][1] = row_y[c];
        }
        p[3][2] = 0.5;
        p[3][3] = 1.0;
        Some(p)
    }

    /// How two reports of this plan agree, pixel by pixel: a pixel both
    /// drew agrees when one alternative of its bound holds both colours.
    pub fn agreement(&self, a: &super::Report, b: &super::Report) -> Agreement {
        let mut agreement = Agreement::default();
        let mut k = 0;
        for render in &self.renders {
            let mut expected: Vec<&Expected> = render.expected.iter().collect();
            expected.sort_by_key(|e| e.pixel);
            for e in expected {
                let (Some(Some(x)), Some(Some(y))) = (a.values.get(k), b.values.get(k)) else {
                    k += 1;
                    continue;
                };
                k += 1;
                agreement.compared += 1;
                let together = e.bound.alternatives.iter().find(|alt| {
                    alt.iter()
                        .zip(x.iter().zip(y))
                        .all(|(i, (&x, &y))| i.contains(f64::from(x)) && i.contains(f64::from(y)))
                });
                agreement.agreed += usize::from(together.is_some());
                for c in 0..4 {
                    let difference = (f64::from(x[c]) - f64::from(y[c])).abs();
                    agreement.max_difference = agreement.max_difference.max(difference);
                    if let Some(alt) = together {
                        agreement.max_width = agreement.max_width.max(alt[c].hi - alt[c].lo);
                    }
                }
            }
        }
        agreement
    }

    /// The renders, in drawing order.
    pub fn renders(&self) -> &[Render] {
        &self.renders
    }

    /// How many pixels the plan checks (points and fragments).
    pub fn len(&self) -> usize {
        self.renders.iter().map(|r| r.expected.len()).sum()
    }

    /// Whether the plan checks nothing.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// The uniform sets.
    pub fn uniforms(&self) -> &[Uniforms<f64>] {
        &self.uniforms
    }

    /// The textures the plan expects bound.
    pub fn textures(&self) -> &Textures {
        &self.textures
    }

    /// The sampler precision the plan's bounds allow.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }
}
