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
    let _e5 = abs(varying1_);
    let _e14 = (varying1_ * (1f / max(max(max(_e5.x, _e5.y), _e5.z), 0.000000000000000000000000000000000000011754944f)));
    let _e18 = (_e14 * inverseSqrt(max(dot(_e14, _e14), 0.000000000000000000000000000000000000011754944f)));
    let _e20 = varying2_.xyz;
    let _e21 = abs(_e20);
    let _e29 = (_e20 * (1f / max(max(max(_e21.x, _e21.y), _e21.z), 0.000000000000000000000000000000000000011754944f)));
    let _e33 = (_e29 * inverseSqrt(max(dot(_e29, _e29), 0.000000000000000000000000000000000000011754944f)));
    let _e36 = textureDimensions(bump_map);
    let _e40 = (vec2(1f) / vec2<f32>(_e36));
    let _e42 = vec2<f32>(_e40.x, 0f);
    let _e44 = vec2<f32>(0f, _e40.y);
    let _e48 = textureSample(bump_map, texture_sampler, (varying3_ + _e42));
    let _e53 = textureSample(bump_map, texture_sampler, (varying3_ - _e42));
    let _e58 = textureSample(bump_map, texture_sampler, (varying3_ + _e44));
    let _e63 = textureSample(bump_map, texture_sampler, (varying3_ - _e44));
    let _e69 = _e18.yzx;
    let _e70 = _e33.zxy;
    let _e71 = _e18.zxy;
    let _e72 = _e33.yzx;
    let _e75 = ((_e69 * _e70) - (_e71 * _e72));
    let _e87 = ((_e18 + (((_e69 * _e75.zxy) - (_e71 * _e75.yzx)) * (_e48.x - _e53.x))) + (((_e72 * _e71) - (_e70 * _e69)) * ((_e58.x - _e63.x) * -(varying2_.w))));
    let _e88 = abs(_e87);
    let _e96 = (_e87 * (1f / max(max(max(_e88.x, _e88.y), _e88.z), 0.000000000000000000000000000000000000011754944f)));
    let _e100 = (_e96 * inverseSqrt(max(dot(_e96, _e96), 0.000000000000000000000000000000000000011754944f)));
    let _e112 = -(varying0_);
    let _e113 = abs(_e112);
    let _e121 = (_e112 * (1f / max(max(max(_e113.x, _e113.y), _e113.z), 0.000000000000000000000000000000000000011754944f)));
    let _e130 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e131 = abs(_e130);
    let _e139 = (_e130 * (1f / max(max(max(_e131.x, _e131.y), _e131.z), 0.000000000000000000000000000000000000011754944f)));
    let _e143 = (_e139 * inverseSqrt(max(dot(_e139, _e139), 0.000000000000000000000000000000000000011754944f)));
    let _e145 = max(dot(_e100, _e143), 0f);
    let _e149 = (_e143 + (_e121 * inverseSqrt(max(dot(_e121, _e121), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e145 * vec3<f32>(0.8f, 0.55f, 0.35f)) + (select(0f, pow(max((dot(_e100, _e149) * inverseSqrt(max(dot(_e149, _e149), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e145 > 0f)) * vec3(0.5f)))) + (max(dot(_e100, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.12f, 0.0825f, 0.0875f))), vec3(0f), vec3(1f)), 1f);
}
