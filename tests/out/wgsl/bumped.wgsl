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
    let _e10 = max(max(_e5.x, _e5.y), _e5.z);
    let _e12 = (_e10 > 0f);
    let _e18 = vec3(0f);
    let _e19 = select(_e18, normalize((varying1_ / vec3(select(1f, _e10, _e12)))), _e12);
    let _e20 = varying2_.xyz;
    let _e21 = abs(_e20);
    let _e26 = max(max(_e21.x, _e21.y), _e21.z);
    let _e27 = (_e26 > 0f);
    let _e32 = select(_e18, normalize((_e20 / vec3(select(1f, _e26, _e27)))), _e27);
    let _e35 = textureDimensions(bump_map);
    let _e39 = (vec2(1f) / vec2<f32>(_e35));
    let _e41 = vec2<f32>(_e39.x, 0f);
    let _e43 = vec2<f32>(0f, _e39.y);
    let _e47 = textureSample(bump_map, texture_sampler, (varying3_ + _e41));
    let _e52 = textureSample(bump_map, texture_sampler, (varying3_ - _e41));
    let _e57 = textureSample(bump_map, texture_sampler, (varying3_ + _e43));
    let _e62 = textureSample(bump_map, texture_sampler, (varying3_ - _e43));
    let _e68 = _e19.yzx;
    let _e69 = _e32.zxy;
    let _e70 = _e19.zxy;
    let _e71 = _e32.yzx;
    let _e74 = ((_e68 * _e69) - (_e70 * _e71));
    let _e86 = ((_e19 + (((_e68 * _e74.zxy) - (_e70 * _e74.yzx)) * (_e47.x - _e52.x))) + (((_e71 * _e70) - (_e69 * _e68)) * ((_e57.x - _e62.x) * -(varying2_.w))));
    let _e87 = abs(_e86);
    let _e92 = max(max(_e87.x, _e87.y), _e87.z);
    let _e93 = (_e92 > 0f);
    let _e98 = select(_e18, normalize((_e86 / vec3(select(1f, _e92, _e93)))), _e93);
    let _e108 = -(varying0_);
    let _e109 = abs(_e108);
    let _e114 = max(max(_e109.x, _e109.y), _e109.z);
    let _e115 = (_e114 > 0f);
    let _e125 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e126 = abs(_e125);
    let _e131 = max(max(_e126.x, _e126.y), _e126.z);
    let _e132 = (_e131 > 0f);
    let _e137 = select(_e18, normalize((_e125 / vec3(select(1f, _e131, _e132)))), _e132);
    let _e139 = max(dot(_e98, _e137), 0f);
    let _e143 = (_e137 + select(_e18, normalize((_e108 / vec3(select(1f, _e114, _e115)))), _e115));
    let _e150 = max(dot(_e98, (_e143 * inverseSqrt(max(dot(_e143, _e143), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e139 * vec3<f32>(0.8f, 0.55f, 0.35f)) + (select(0f, select(0f, pow(_e150, 32f), (_e150 > 0f)), (_e139 > 0f)) * vec3(0.5f)))) + (max(dot(_e98, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.12f, 0.0825f, 0.0875f))), _e18, vec3(1f)), 1f);
}
