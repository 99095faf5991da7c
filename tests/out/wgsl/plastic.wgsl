struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e13 = (_e8 * normal);
    let _e32 = max(dot(_e13, vec3<f32>(0.4082483f, 0.4082483f, 0.8164966f)), 0f);
    return VertexOutput((_e6 * (_e4 * vec4<f32>(position, 1f))), vec4<f32>(clamp(((_e32 * vec3<f32>(0.5f, 0f, 0f)) + (select(0f, pow(max((dot(_e13, vec3<f32>(0.4082483f, 0.4082483f, 1.8164966f)) * 0.5246476f), 0.000000000000000000000000000000000000011754944f), 32f), (_e32 > 0f)) * vec3<f32>(0.7f, 0.6f, 0.6f))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
