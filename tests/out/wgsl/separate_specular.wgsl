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
    let _e19 = vec3(0f);
    let _e30 = max(dot(_e13, vec3<f32>(0f, 0.70710677f, 0.70710677f)), 0f);
    let _e37 = vec3(1f);
    return VertexOutput((_e6 * (_e4 * vec4<f32>(position, 1f))), vec4<f32>(clamp((clamp((vec3<f32>(0.16f, 0f, 0f) + (_e30 * vec3<f32>(1.5f, 0.15f, 0.15f))), _e19, _e37) + clamp((select(0f, pow(max((dot(_e13, vec3<f32>(0f, 0.70710677f, 1.7071068f)) * 0.5411961f), 0.000000000000000000000000000000000000011754944f), 50f), (_e30 > 0f)) * vec3(0.8f)), _e19, _e37)), _e19, _e37), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
