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
    let _e27 = -(varying0_);
    let _e28 = abs(_e27);
    let _e33 = max(max(_e28.x, _e28.y), _e28.z);
    let _e34 = (_e33 > 0f);
    let _e44 = (vec3<f32>(2f, 2f, 1f) - varying0_);
    let _e45 = abs(_e44);
    let _e50 = max(max(_e45.x, _e45.y), _e45.z);
    let _e51 = (_e50 > 0f);
    let _e56 = select(_e16, normalize((_e44 / vec3(select(1f, _e50, _e51)))), _e51);
    let _e58 = max(dot(_e17, _e56), 0f);
    let _e62 = (_e56 + select(_e16, normalize((_e27 / vec3(select(1f, _e33, _e34)))), _e34));
    let _e69 = max(dot(_e17, (_e62 * inverseSqrt(max(dot(_e62, _e62), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e79 = vec4<f32>(clamp((vec3(0.04f) + ((_e58 * vec3<f32>(0.8f, 0.15f, 0.1f)) + (select(0f, select(0f, pow(_e69, 32f), (_e69 > 0f)), (_e58 > 0f)) * vec3(0.7f)))), _e16, vec3(1f)), 1f);
    let _e80 = abs(varying0_);
    let _e85 = max(max(_e80.x, _e80.y), _e80.z);
    let _e102 = vec3<f32>(0.55f, 0.6f, 0.7f);
    return vec4<f32>((_e102 + ((_e79.xyz - _e102) * clamp(((4.5f - min((_e85 * length((varying0_ / vec3(select(1f, _e85, (_e85 > 0f)))))), 340282350000000000000000000000000000000f)) * 0.4f), 0f, 1f))), _e79.w);
}
