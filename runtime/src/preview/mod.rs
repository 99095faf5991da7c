//! Previews: a lit, tessellated unit sphere rendered on a real driver with a
//! scene's own shaders, as an 8-bit image, a PNG, or a sheet of several
//! scenes side by side with a label under each (`lightc preview`).
//!
//! ```text
//!  Compiled ─target.shaders─▶ Shaders ─┐
//!  sphere(stacks, slices) ─────────────┼─Gpu::render (depth test)─▶ Rgba32Float ─to_8bit─▶ Image ─▶ PNG
//!  uniforms(view): translate(0,0,−3), ─┘                                      (clear → BACKGROUND)
//!    perspective (WebGPU depth 0..1)
//! ```
//!
//! **The camera.** A spec's lights are in eye space, as GL's are (GL
//! transforms a light's position by the model-view current when it is
//! set, and the specs give the result). The preview therefore keeps the
//! eye where GL's is, at the origin looking down −z with y up, and moves
//! the object instead: [`View::Standard`] replaces the spec's `model_view`
//! with a translation to z = −3 ([`DISTANCE`]), which is what a GL
//! program drawing these eye-space lights would do. A light at +y then
//! lights the top of the sphere, a light at +x its right, and GL's default
//! light (+z, towards the viewer) its centre. Composing the spec's own
//! `model_view` with the translation would let a spec's rotation or
//! translation move the sphere out of view (`scaled_normalize.ron` already
//! moves its object to z = −5); [`View::Spec`] uses the spec's matrix as
//! it is, for specs that place their object themselves. The projection is
//! a 50° perspective with WebGPU's depth range, 0 to 1.
//!
//! **Depth.** The harness culls nothing, so the sphere is drawn with a
//! depth test ([`crate::Depth::Test`]): without one, the far
//! hemisphere's triangles, drawn after the near ones, would cover them.
//! With it, two-sided scenes show their front material, as they should.
//!
//! **Colour.** The shaders' outputs are clamped to [0, 1] and rounded to
//! 8 bits as they are, with no sRGB encoding of the preview's own: GL's
//! fixed-function colours go to a linear framebuffer, and that is how GL
//! would have shown them (a spec with `output: Srgb` encodes in its
//! shader, as for any UNORM framebuffer shown as sRGB). Texture maps are
//! the spec's default texels, with their mip chains, sampled as declared.
//! Alpha is dropped (the images are opaque RGB); pixels no fragment
//! reached get [`BACKGROUND`].
//!
//! This file is the camera, the sphere and the render; `image.rs` is the
//! [`Image`] and its sheets, [`font`] the labels' bitmap font.

pub mod font;
mod image;

pub use image::{Image, sheet, sheet_in_rows};

use crate::{Gpu, RuntimeError, Size, Target, Vertex};
use lightc::interp::Uniforms;
use lightc::{Compiled, EmitError};

/// The distance from the eye to the sphere's centre in [`View::Standard`].
pub const DISTANCE: f64 = 3.0;
/// The vertical field of view, in degrees.
pub const FOV_Y_DEGREES: f64 = 50.0;
/// The near plane's distance.
pub const NEAR: f64 = 0.5;
/// The far plane's distance.
pub const FAR: f64 = 20.0;
/// The colour behind the sphere: a neutral dark grey (0.15 of full scale),
/// light enough that a near-black material (ebony) stands out from it.
pub const BACKGROUND: [u8; 3] = [38, 38, 38];
/// The colour of a sheet's labels.
pub const LABEL_COLOR: [u8; 3] = [220, 220, 220];
/// The largest image side a preview renders.
pub const MAX_SIZE: u32 = 4096;
/// The smallest.
pub const MIN_SIZE: u32 = 16;

/// A preview failure.
#[derive(Debug, thiserror::Error)]
pub enum PreviewError {
    /// The harness or driver failed.
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// A backend failed to emit the shaders.
    #[error(transparent)]
    Emit(#[from] EmitError),
    /// The options cannot be rendered.
    #[error("{0}")]
    Options(String),
}

/// Where the sphere is, relative to the eye at the origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum View {
    /// The spec's `model_view` replaced by a translation to z = −3: the
    /// unit sphere centred in view, with the eye-space lights where the
    /// spec puts them.
    #[default]
    Standard,
    /// The spec's own `model_view`, unchanged (the sphere may be out of view).
    Spec,
}

/// What to render.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreviewOptions {
    /// The image's side, in pixels ([`MIN_SIZE`] to [`MAX_SIZE`]).
    pub size: u32,
    /// Where the sphere is.
    pub view: View,
    /// Which shaders to run (WGSL and SPIR-V on Vulkan, GLSL on GL). The
    /// `gpu` passed to [`render`] must be on this target's backend.
    pub target: Target,
    /// The sphere's bands of latitude.
    pub stacks: u32,
    /// The sphere's bands of longitude.
    pub slices: u32,
}

impl Default for PreviewOptions {
    fn default() -> Self {
        PreviewOptions {
            size: 256,
            view: View::Standard,
            target: Target::Wgsl,
            stacks: 48,
            slices: 96,
        }
    }
}

/// An indexed triangle mesh in the harness's vertex format.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// Position and normal per vertex.
    pub vertices: Vec<Vertex>,
    /// The texture coordinate and tangent per vertex: `u` along the
    /// longitude, `v` from the north pole (0) to the south pole (1); the
    /// tangent along `+u` with `w = 1`, so that `B = N × T` points north
    /// (towards `−v`, up the texture image: glTF's `+y`).
    pub surfaces: Vec<crate::Surface>,
    /// Three indices per triangle.
    pub indices: Vec<u32>,
}

/// A unit sphere at the origin: `stacks` bands of latitude from the north
/// pole (+y) down, `slices` of longitude, normals equal to positions, every
/// triangle counter-clockwise seen from outside (the harness's front faces).
/// The poles' degenerate triangles are left out. Texture coordinates are
/// `(j / slices, i / stacks)`: `u` turns once round the equator (the seam
/// at φ = 0 has a vertex for each end), `v` runs from pole to pole; the
/// tangents point east.
pub fn sphere(stacks: u32, slices: u32) -> Mesh {
    use std::f64::consts::{PI, TAU};
    let (stacks, slices) = (stacks.max(2), slices.max(3));
    let mut vertices = Vec::with_capacity(((stacks + 1) * (slices + 1)) as usize);
    let mut surfaces = Vec::with_capacity(vertices.capacity());
    for i in 0..=stacks {
        let theta = PI * f64::from(i) / f64::from(stacks);
        for j in 0..=slices {
            let phi = TAU * f64::from(j) / f64::from(slices);
            // φ = 0 at +x, turning towards −z: seen from +z (the eye), j
            // grows to the right and i downwards.
            let p = [
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            ]
            .map(|x| x as f32);
            vertices.push(Vertex {
                position: p,
                normal: p,
            });
            // ∂p/∂φ is along (−sin φ, 0, −cos φ): east, the way u grows.
            surfaces.push(crate::Surface {
                texcoord: [
                    (f64::from(j) / f64::from(slices)) as f32,
                    (f64::from(i) / f64::from(stacks)) as f32,
                ],
                tangent: [-phi.sin() as f32, 0.0, -phi.cos() as f32, 1.0],
            });
        }
    }
    let at = |i: u32, j: u32| i * (slices + 1) + j;
    let mut indices = Vec::with_capacity((6 * stacks * slices) as usize);
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if i != 0 {
                indices.extend([a, b, d]);
            }
            if i + 1 != stacks {
                indices.extend([b, c, d]);
            }
        }
    }
    Mesh {
        vertices,
        surfaces,
        indices,
    }
}

/// The preview's projection: a perspective of [`FOV_Y_DEGREES`] for a square
/// image, right-handed eye space (looking down −z), WebGPU's clip space
/// (y up, depth 0 to 1). glam 0.34 names it `dcamera::rh::proj::directx`
/// (DirectX and WebGPU share the convention); it is the former
/// `Mat4::perspective_rh`.
pub fn projection() -> [[f64; 4]; 4] {
    glam::dcamera::rh::proj::directx::perspective(FOV_Y_DEGREES.to_radians(), 1.0, NEAR, FAR)
        .to_cols_array_2d()
}

/// The model-view of [`View::Standard`]: the unit sphere moved to z = −3.
pub fn standard_model_view() -> [[f64; 4]; 4] {
    glam::DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -DISTANCE)).to_cols_array_2d()
}

/// The uniforms a preview renders with: the spec's runtime parameters, the
/// view's model-view (with its normal matrix) and [`projection`].
pub fn uniforms(compiled: &Compiled, view: View) -> Uniforms<f64> {
    let mut uniforms = compiled.default_uniforms();
    if view == View::Standard {
        uniforms.set_model_view(standard_model_view());
    }
    uniforms.projection = projection();
    uniforms
}

/// The radius in pixels of the sphere's silhouette in a `size` image in
/// [`View::Standard`]: the cone from the eye that touches a unit sphere at
/// distance d has half-angle asin(1/d), so the disc's radius in NDC is
/// tan(asin(1/d)) / tan(fov/2) = 1 / (√(d² − 1) · tan(fov/2)).
pub fn disc_radius(size: u32) -> f64 {
    let ndc = 1.0 / ((DISTANCE * DISTANCE - 1.0).sqrt() * (FOV_Y_DEGREES.to_radians() / 2.0).tan());
    ndc * f64::from(size) / 2.0
}

/// One colour component to 8 bits: clamped to [0, 1] and rounded, with no
/// sRGB encoding (NaN gives 0).
pub fn to_8bit(c: f32) -> u8 {
    if c.is_nan() {
        return 0;
    }
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// Renders a compiled scene's preview on `gpu`, which must be on
/// `options.target`'s backend.
pub fn render(
    compiled: &Compiled,
    gpu: &Gpu,
    options: &PreviewOptions,
) -> Result<Image, PreviewError> {
    if !(MIN_SIZE..=MAX_SIZE).contains(&options.size) {
        return Err(PreviewError::Options(format!(
            "the preview size must be {MIN_SIZE} to {MAX_SIZE} pixels, not {}",
            options.size
        )));
    }
    if options.target == Target::SpirV && compiled.options().spirv.flip_y {
        return Err(PreviewError::Options(
            "SPIR-V emitted with --spirv-flip-y is for a positive viewport height; wgpu flips with a negative one".into(),
        ));
    }
    let shaders = options.target.shaders(compiled)?;
    let mesh = sphere(options.stacks, options.slices);
    let size = Size {
        width: options.size,
        height: options.size,
    };
    // The scene's own ABI: its locations, formats, bindings and names.
    let layout = crate::Layout::of(compiled.interface())?;
    let textures = super::runtime_textures(compiled);
    let pipeline = gpu.pipeline_for(
        &shaders,
        &layout,
        crate::Topology::Triangles,
        crate::Depth::Test,
        &textures,
        &[],
    )?;
    let surfaces = if layout.buffers.iter().any(|b| b.reads_surfaces()) {
        &mesh.surfaces[..]
    } else {
        &[]
    };
    let draw = crate::Draw {
        uniforms: compiled.draw_bytes(&uniforms(compiled, options.view)),
        range: 0..mesh.indices.len() as u32,
    };
    let frame = gpu.textured_frame(
        &pipeline,
        size,
        &mesh.vertices,
        surfaces,
        Some(&mesh.indices),
        &[draw],
        (!textures.is_empty()).then_some(&textures),
    )?;
    gpu.draw(&frame, 1)?;
    let pixels = gpu.read(&frame)?;
    let mut image = Image::new(size.width, size.height, BACKGROUND);
    for (i, rgba) in pixels.iter().enumerate() {
        if *rgba != crate::CLEAR {
            let rgb = [rgba[0], rgba[1], rgba[2]].map(to_8bit);
            image.rgb[3 * i..3 * i + 3].copy_from_slice(&rgb);
        }
    }
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_triangles_wind_counter_clockwise_from_outside() {
        let mesh = sphere(12, 24);
        assert_eq!(mesh.indices.len() % 3, 0);
        for t in mesh.indices.chunks_exact(3) {
            let p =
                [t[0], t[1], t[2]].map(|i| glam::Vec3::from(mesh.vertices[i as usize].position));
            let normal = (p[1] - p[0]).cross(p[2] - p[0]);
            let centroid = (p[0] + p[1] + p[2]) / 3.0;
            assert!(normal.length() > 0.0, "degenerate triangle {t:?}");
            assert!(normal.dot(centroid) > 0.0, "triangle {t:?} winds clockwise");
        }
        for v in &mesh.vertices {
            let n = glam::Vec3::from(v.normal);
            assert!((n.length() - 1.0).abs() < 1e-6);
            assert_eq!(v.position, v.normal);
        }
    }

    #[test]
    fn sphere_covers_the_surface() {
        // The triangles' areas add up to nearly the sphere's 4π.
        let mesh = sphere(48, 96);
        let area: f32 = mesh
            .indices
            .chunks_exact(3)
            .map(|t| {
                let p = [t[0], t[1], t[2]]
                    .map(|i| glam::Vec3::from(mesh.vertices[i as usize].position));
                (p[1] - p[0]).cross(p[2] - p[0]).length() / 2.0
            })
            .sum();
        let sphere = 4.0 * std::f32::consts::PI;
        assert!((area - sphere).abs() / sphere < 0.01, "area {area}");
    }

    #[test]
    fn projection_has_webgpu_depth_and_y_up() {
        let p = glam::DMat4::from_cols_array_2d(&projection());
        let clip = |z: f64, y: f64| {
            let c = p * glam::DVec4::new(0.0, y, z, 1.0);
            (c.y / c.w, c.z / c.w)
        };
        assert!((clip(-NEAR, 0.0).1 - 0.0).abs() < 1e-12);
        assert!((clip(-FAR, 0.0).1 - 1.0).abs() < 1e-12);
        assert!(clip(-DISTANCE, 0.5).0 > 0.0, "y up");
    }

    #[test]
    fn disc_radius_matches_the_tangent_cone() {
        // A point on the silhouette: at angle asin(1/d) off the axis.
        let d = DISTANCE;
        let s = 1.0 / d;
        let (x, z) = (s * (1.0 - s * s).sqrt(), 1.0 - s * s);
        let eye = glam::DVec4::new(x * d, 0.0, -z * d, 1.0);
        let c = glam::DMat4::from_cols_array_2d(&projection()) * eye;
        let ndc = c.x / c.w;
        assert!((ndc * 128.0 - disc_radius(256)).abs() < 1e-9);
    }

    #[test]
    fn to_8bit_clamps_and_rounds_without_srgb() {
        assert_eq!(to_8bit(-0.5), 0);
        assert_eq!(to_8bit(0.5), 128);
        assert_eq!(to_8bit(0.2), 51);
        assert_eq!(to_8bit(2.0), 255);
        assert_eq!(to_8bit(f32::NAN), 0);
    }
}
