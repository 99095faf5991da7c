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
    let _e33 = -(varying0_);
    let _e34 = abs(_e33);
    let _e46 = (_e33 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e34.x, _e34.y), _e34.z)) & 2139095040u))));
    let _e55 = (vec3<f32>(2f, 2f, 1f) - varying0_);
    let _e56 = abs(_e55);
    let _e68 = (_e55 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e56.x, _e56.y), _e56.z)) & 2139095040u))));
    let _e72 = (_e68 * inverseSqrt(max(dot(_e68, _e68), 0.000000000000000000000000000000000000011754944f)));
    let _e74 = max(dot(_e20, _e72), 0f);
    let _e78 = (_e72 + (_e46 * inverseSqrt(max(dot(_e46, _e46), 0.000000000000000000000000000000000000011754944f))));
    let _e92 = vec4<f32>(clamp((vec3(0.04f) + ((_e74 * vec3<f32>(0.8f, 0.15f, 0.1f)) + (select(0f, pow(max((dot(_e20, _e78) * inverseSqrt(max(dot(_e78, _e78), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e74 > 0f)) * vec3(0.7f)))), vec3(0f), vec3(1f)), 1f);
    let _e93 = abs(varying0_);
    let _e98 = max(max(_e93.x, _e93.y), _e93.z);
    let _e105 = (varying0_ * bitcast<f32>((2130706432u - (bitcast<u32>(_e98) & 2139095040u))));
    let _e106 = dot(_e105, _e105);
    let _e125 = vec3<f32>(0.55f, 0.6f, 0.7f);
    return vec4<f32>((_e125 + ((_e92.xyz - _e125) * clamp(((4.5f - min(((_e106 * inverseSqrt(max(_e106, 0.000000000000000000000000000000000000011754944f))) * bitcast<f32>((bitcast<u32>(_e98) & 2139095040u))), 340282350000000000000000000000000000000f)) * 0.4f), 0f, 1f))), _e92.w);
}
