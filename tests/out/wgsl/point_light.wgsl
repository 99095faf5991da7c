struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal));
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e3 = abs(varying1_);
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e28 = (vec3<f32>(2.5f, 1.5f, -1.5f) - varying0_);
    let _e29 = abs(_e28);
    let _e34 = max(max(_e29.x, _e29.y), _e29.z);
    let _e35 = (_e34 > 0f);
    return vec4<f32>(clamp((vec3(0.005f) + (max(dot(select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10), select(_e16, normalize((_e28 / vec3(select(1f, _e34, _e35)))), _e35)), 0f) * vec3<f32>(0.85f, 0.85f, 0.8f))), _e16, vec3(1f)), 1f);
}
