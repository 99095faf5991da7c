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
    let _e29 = vec3(1f);
    let _e35 = -(varying0_);
    let _e39 = (bitcast<vec3<u32>>(_e35) & vec3(2139095040u));
    let _e50 = (_e35 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e39.x, _e39.y), _e39.z))))));
    let _e54 = (_e50 * inverseSqrt(max(dot(_e50, _e50), 0.000000000000000000000000000000000000011754944f)));
    let _e60 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e64 = (bitcast<vec3<u32>>(_e60) & vec3(2139095040u));
    let _e70 = bitcast<f32>(max(max(_e64.x, _e64.y), _e64.z));
    let _e75 = (_e60 * bitcast<f32>((2130706432u - bitcast<u32>(_e70))));
    let _e76 = dot(_e75, _e75);
    let _e78 = inverseSqrt(max(_e76, 0.000000000000000000000000000000000000011754944f));
    let _e79 = (_e75 * _e78);
    let _e86 = max(dot(_e22, _e79), 0f);
    let _e88 = (_e79 + _e54);
    let _e105 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e107 = max(dot(_e22, _e105), 0f);
    let _e115 = (_e105 + _e54);
    return vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (((_e76 * _e78) * _e70) * 0.05f))) * ((_e86 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, pow(max((dot(_e22, _e88) * inverseSqrt(max(dot(_e88, _e88), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e86 > 0f)) * _e29)))) + ((_e107 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, pow(max((dot(_e22, _e115) * inverseSqrt(max(dot(_e115, _e115), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e107 > 0f)) * vec3(0.3f)))), vec3(0f), _e29), 1f);
}
