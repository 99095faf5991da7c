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
var bump_map: texture_2d<f32>;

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
    let _e48 = textureDimensions(bump_map);
    let _e52 = (vec2(1f) / vec2<f32>(_e48));
    let _e54 = vec2<f32>(_e52.x, 0f);
    let _e56 = vec2<f32>(0f, _e52.y);
    let _e60 = textureSample(bump_map, texture_sampler, (varying3_ + _e54));
    let _e65 = textureSample(bump_map, texture_sampler, (varying3_ - _e54));
    let _e70 = textureSample(bump_map, texture_sampler, (varying3_ + _e56));
    let _e75 = textureSample(bump_map, texture_sampler, (varying3_ - _e56));
    let _e81 = _e24.yzx;
    let _e82 = _e45.zxy;
    let _e83 = _e24.zxy;
    let _e84 = _e45.yzx;
    let _e87 = ((_e81 * _e82) - (_e83 * _e84));
    let _e99 = ((_e24 + (((_e81 * _e87.zxy) - (_e83 * _e87.yzx)) * (_e60.x - _e65.x))) + (((_e84 * _e83) - (_e82 * _e81)) * ((_e70.x - _e75.x) * -(varying2_.w))));
    let _e103 = (bitcast<vec3<u32>>(_e99) & vec3(2139095040u));
    let _e114 = (_e99 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e103.x, _e103.y), _e103.z))))));
    let _e118 = (_e114 * inverseSqrt(max(dot(_e114, _e114), 0.000000000000000000000000000000000000011754944f)));
    let _e130 = -(varying0_);
    let _e134 = (bitcast<vec3<u32>>(_e130) & vec3(2139095040u));
    let _e145 = (_e130 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e134.x, _e134.y), _e134.z))))));
    let _e154 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e158 = (bitcast<vec3<u32>>(_e154) & vec3(2139095040u));
    let _e169 = (_e154 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e158.x, _e158.y), _e158.z))))));
    let _e173 = (_e169 * inverseSqrt(max(dot(_e169, _e169), 0.000000000000000000000000000000000000011754944f)));
    let _e175 = max(dot(_e118, _e173), 0f);
    let _e179 = (_e173 + (_e145 * inverseSqrt(max(dot(_e145, _e145), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e175 * vec3<f32>(0.8f, 0.55f, 0.35f)) + (select(0f, pow(max((dot(_e118, _e179) * inverseSqrt(max(dot(_e179, _e179), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e175 > 0f)) * vec3(0.5f)))) + (max(dot(_e118, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.12f, 0.0825f, 0.0875f))), vec3(0f), vec3(1f)), 1f);
}
