struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
    @location(2) varying2_: vec4<f32>,
    @location(3) varying3_: vec2<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;
@group(1) @binding(0) 
var texture_sampler: sampler;
@group(1) @binding(1) 
var normal_map: texture_2d<f32>;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) texcoord: vec2<f32>, @location(3) tangent: vec4<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal), vec4<f32>((_e4 * vec4<f32>(tangent.xyz, 0f)).xyz, tangent.w), texcoord);
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>, @location(2) varying2_: vec4<f32>, @location(3) varying3_: vec2<f32>) -> @location(0) vec4<f32> {
    let _e8 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e19 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e8.x, _e8.y), _e8.z))))));
    let _e24 = (_e19 * inverseSqrt(max(dot(_e19, _e19), 0.000000000000000000000000000000000000011754944f)));
    let _e26 = varying2_.xyz;
    let _e30 = (bitcast<vec3<u32>>(_e26) & vec3(2139095040u));
    let _e41 = (_e26 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e30.x, _e30.y), _e30.z))))));
    let _e45 = (_e41 * inverseSqrt(max(dot(_e41, _e41), 0.000000000000000000000000000000000000011754944f)));
    let _e57 = textureSample(normal_map, texture_sampler, varying3_);
    let _e61 = vec3(1f);
    let _e63 = ((_e57.xyz * 2f) - _e61);
    let _e71 = (((_e45 * _e63.x) + ((((_e24.yzx * _e45.zxy) - (_e24.zxy * _e45.yzx)) * varying2_.w) * _e63.y)) + (_e24 * _e63.z));
    let _e75 = (bitcast<vec3<u32>>(_e71) & vec3(2139095040u));
    let _e86 = (_e71 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e75.x, _e75.y), _e75.z))))));
    let _e90 = (_e86 * inverseSqrt(max(dot(_e86, _e86), 0.000000000000000000000000000000000000011754944f)));
    let _e102 = -(varying0_);
    let _e106 = (bitcast<vec3<u32>>(_e102) & vec3(2139095040u));
    let _e117 = (_e102 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e106.x, _e106.y), _e106.z))))));
    let _e126 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e130 = (bitcast<vec3<u32>>(_e126) & vec3(2139095040u));
    let _e141 = (_e126 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e130.x, _e130.y), _e130.z))))));
    let _e145 = (_e141 * inverseSqrt(max(dot(_e141, _e141), 0.000000000000000000000000000000000000011754944f)));
    let _e147 = max(dot(_e90, _e145), 0f);
    let _e149 = (_e145 + (_e117 * inverseSqrt(max(dot(_e117, _e117), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e147 * vec3<f32>(0.7f, 0.7f, 0.75f)) + (select(0f, pow(max((dot(_e90, _e149) * inverseSqrt(max(dot(_e149, _e149), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e147 > 0f)) * vec3(0.6f)))) + (max(dot(_e90, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.14f, 0.14f, 0.225f))), vec3(0f), _e61), 1f);
}
