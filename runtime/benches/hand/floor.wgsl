// The pipeline floor: the baselines' vertex stage and varyings, and a
// fragment stage that lights nothing (it adds the two interpolated
// varyings and clamps, so that the interpolation is not optimised away).
// Same ABI as the baselines. gpu_throughput times it beside every scene:
// what a scene's shaders cost above it is their lighting, and no shader of
// that scene can run faster than it. Its colours are not compared.

struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

@group(0) @binding(0)
var<uniform> transforms: Transforms;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye_position: vec3<f32>,
    @location(1) eye_normal: vec3<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let eye = transforms.model_view * vec4<f32>(position, 1.0);
    return VertexOutput(transforms.projection * eye, eye.xyz, transforms.normal_matrix * normal);
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4<f32>(clamp(in.eye_position + in.eye_normal, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}
