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
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e5.x, _e5.y), _e5.z)) & 2139095040u))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e24 = varying2_.xyz;
    let _e25 = abs(_e24);
    let _e37 = (_e24 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e25.x, _e25.y), _e25.z)) & 2139095040u))));
    let _e41 = (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f)));
    let _e44 = textureDimensions(bump_map);
    let _e48 = (vec2(1f) / vec2<f32>(_e44));
    let _e50 = vec2<f32>(_e48.x, 0f);
    let _e52 = vec2<f32>(0f, _e48.y);
    let _e56 = textureSample(bump_map, texture_sampler, (varying3_ + _e50));
    let _e61 = textureSample(bump_map, texture_sampler, (varying3_ - _e50));
    let _e66 = textureSample(bump_map, texture_sampler, (varying3_ + _e52));
    let _e71 = textureSample(bump_map, texture_sampler, (varying3_ - _e52));
    let _e77 = _e22.yzx;
    let _e78 = _e41.zxy;
    let _e79 = _e22.zxy;
    let _e80 = _e41.yzx;
    let _e83 = ((_e77 * _e78) - (_e79 * _e80));
    let _e95 = ((_e22 + (((_e77 * _e83.zxy) - (_e79 * _e83.yzx)) * (_e56.x - _e61.x))) + (((_e80 * _e79) - (_e78 * _e77)) * ((_e66.x - _e71.x) * -(varying2_.w))));
    let _e96 = abs(_e95);
    let _e108 = (_e95 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e96.x, _e96.y), _e96.z)) & 2139095040u))));
    let _e112 = (_e108 * inverseSqrt(max(dot(_e108, _e108), 0.000000000000000000000000000000000000011754944f)));
    let _e124 = -(varying0_);
    let _e125 = abs(_e124);
    let _e137 = (_e124 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e125.x, _e125.y), _e125.z)) & 2139095040u))));
    let _e146 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e147 = abs(_e146);
    let _e159 = (_e146 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e147.x, _e147.y), _e147.z)) & 2139095040u))));
    let _e163 = (_e159 * inverseSqrt(max(dot(_e159, _e159), 0.000000000000000000000000000000000000011754944f)));
    let _e165 = max(dot(_e112, _e163), 0f);
    let _e169 = (_e163 + (_e137 * inverseSqrt(max(dot(_e137, _e137), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e165 * vec3<f32>(0.8f, 0.55f, 0.35f)) + (select(0f, pow(max((dot(_e112, _e169) * inverseSqrt(max(dot(_e169, _e169), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e165 > 0f)) * vec3(0.5f)))) + (max(dot(_e112, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.12f, 0.0825f, 0.0875f))), vec3(0f), vec3(1f)), 1f);
}
