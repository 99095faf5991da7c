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
    let _e12 = (varying1_ * (1f / max(max(max(_e3.x, _e3.y), _e3.z), 0.000000000000000000000000000000000000011754944f)));
    let _e16 = (_e12 * inverseSqrt(max(dot(_e12, _e12), 0.000000000000000000000000000000000000011754944f)));
    let _e29 = -(varying0_);
    let _e30 = abs(_e29);
    let _e38 = (_e29 * (1f / max(max(max(_e30.x, _e30.y), _e30.z), 0.000000000000000000000000000000000000011754944f)));
    let _e47 = (vec3<f32>(2f, 2f, 1f) - varying0_);
    let _e48 = abs(_e47);
    let _e56 = (_e47 * (1f / max(max(max(_e48.x, _e48.y), _e48.z), 0.000000000000000000000000000000000000011754944f)));
    let _e60 = (_e56 * inverseSqrt(max(dot(_e56, _e56), 0.000000000000000000000000000000000000011754944f)));
    let _e62 = max(dot(_e16, _e60), 0f);
    let _e66 = (_e60 + (_e38 * inverseSqrt(max(dot(_e38, _e38), 0.000000000000000000000000000000000000011754944f))));
    let _e80 = vec4<f32>(clamp((vec3(0.04f) + ((_e62 * vec3<f32>(0.8f, 0.15f, 0.1f)) + (select(0f, pow(max((dot(_e16, _e66) * inverseSqrt(max(dot(_e66, _e66), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e62 > 0f)) * vec3(0.7f)))), vec3(0f), vec3(1f)), 1f);
    let _e81 = abs(varying0_);
    let _e86 = max(max(_e81.x, _e81.y), _e81.z);
    let _e89 = (varying0_ * (1f / max(_e86, 0.000000000000000000000000000000000000011754944f)));
    let _e90 = dot(_e89, _e89);
    let _e105 = vec3<f32>(0.55f, 0.6f, 0.7f);
    return vec4<f32>((_e105 + ((_e80.xyz - _e105) * clamp(((4.5f - min((_e86 * (_e90 * inverseSqrt(max(_e90, 0.000000000000000000000000000000000000011754944f)))), 340282350000000000000000000000000000000f)) * 0.4f), 0f, 1f))), _e80.w);
}
