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
    let _e6 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e6.x, _e6.y), _e6.z))))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e35 = -(varying0_);
    let _e39 = (bitcast<vec3<u32>>(_e35) & vec3(2139095040u));
    let _e50 = (_e35 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e39.x, _e39.y), _e39.z))))));
    let _e59 = (vec3<f32>(2f, 2f, 1f) - varying0_);
    let _e63 = (bitcast<vec3<u32>>(_e59) & vec3(2139095040u));
    let _e74 = (_e59 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e63.x, _e63.y), _e63.z))))));
    let _e78 = (_e74 * inverseSqrt(max(dot(_e74, _e74), 0.000000000000000000000000000000000000011754944f)));
    let _e80 = max(dot(_e22, _e78), 0f);
    let _e84 = (_e78 + (_e50 * inverseSqrt(max(dot(_e50, _e50), 0.000000000000000000000000000000000000011754944f))));
    let _e98 = vec4<f32>(clamp((vec3(0.04f) + ((_e80 * vec3<f32>(0.8f, 0.15f, 0.1f)) + (select(0f, pow(max((dot(_e22, _e84) * inverseSqrt(max(dot(_e84, _e84), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e80 > 0f)) * vec3(0.7f)))), vec3(0f), vec3(1f)), 1f);
    let _e102 = (bitcast<vec3<u32>>(varying0_) & vec3(2139095040u));
    let _e108 = bitcast<f32>(max(max(_e102.x, _e102.y), _e102.z));
    let _e113 = (varying0_ * bitcast<f32>((2130706432u - bitcast<u32>(_e108))));
    let _e114 = dot(_e113, _e113);
    let _e129 = vec3<f32>(0.55f, 0.6f, 0.7f);
    return vec4<f32>((_e129 + ((_e98.xyz - _e129) * clamp(((4.5f - min(((_e114 * inverseSqrt(max(_e114, 0.000000000000000000000000000000000000011754944f))) * _e108), 340282350000000000000000000000000000000f)) * 0.4f), 0f, 1f))), _e98.w);
}
