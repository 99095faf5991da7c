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
    let _e15 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    let _e20 = (_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f)));
    let _e35 = -(varying0_);
    let _e36 = abs(_e35);
    let _e48 = (_e35 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e36.x, _e36.y), _e36.z)) & 2139095040u))));
    let _e57 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e58 = abs(_e57);
    let _e70 = (_e57 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e58.x, _e58.y), _e58.z)) & 2139095040u))));
    let _e74 = (_e70 * inverseSqrt(max(dot(_e70, _e70), 0.000000000000000000000000000000000000011754944f)));
    let _e76 = max(dot(_e20, _e74), 0f);
    let _e80 = (_e74 + (_e48 * inverseSqrt(max(dot(_e48, _e48), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.01f, 0.01f, 0.016f) + ((_e76 * vec3<f32>(0.5f, 0.3f, 0.2f)) + (((_e76 * 6.7708335f) * pow(max((dot(_e20, _e80) * inverseSqrt(max(dot(_e80, _e80), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f)) * vec3(0.5f)))), vec3(0f), vec3(1f)), 1f);
}
