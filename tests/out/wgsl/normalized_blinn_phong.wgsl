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
    let _e29 = -(varying0_);
    let _e30 = abs(_e29);
    let _e35 = max(max(_e30.x, _e30.y), _e30.z);
    let _e36 = (_e35 > 0f);
    let _e46 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e47 = abs(_e46);
    let _e52 = max(max(_e47.x, _e47.y), _e47.z);
    let _e53 = (_e52 > 0f);
    let _e58 = select(_e16, normalize((_e46 / vec3(select(1f, _e52, _e53)))), _e53);
    let _e60 = max(dot(_e17, _e58), 0f);
    let _e64 = (_e58 + select(_e16, normalize((_e29 / vec3(select(1f, _e35, _e36)))), _e36));
    let _e71 = max(dot(_e17, (_e64 * inverseSqrt(max(dot(_e64, _e64), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp((vec3<f32>(0.01f, 0.01f, 0.016f) + ((_e60 * vec3<f32>(0.5f, 0.3f, 0.2f)) + (((_e60 * 6.7708335f) * select(0f, pow(_e71, 48f), (_e71 > 0f))) * vec3(0.5f)))), _e16, vec3(1f)), 1f);
}
