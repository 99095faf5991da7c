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
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e39 = (vec3<f32>(-2f, 1f, 1f) - varying0_);
    let _e40 = abs(_e39);
    let _e45 = max(max(_e40.x, _e40.y), _e40.z);
    let _e46 = (_e45 > 0f);
    let _e49 = (_e39 / vec3(select(1f, _e45, _e46)));
    let _e50 = length(_e49);
    return vec4<f32>(clamp(((vec3<f32>(0.02f, 0.03f, 0.02f) + (max(dot(_e17, vec3(0.57735026f)), 0f) * vec3<f32>(0.3f, 0.8f, 0.4f))) + ((1f / (1f + ((_e45 * _e50) * 0.1f))) * (max(dot(_e17, select(_e16, (_e49 / vec3(_e50)), _e46)), 0f) * vec3<f32>(0.15f, 0.32f, 0.12f)))), _e16, vec3(1f)), 1f);
}
