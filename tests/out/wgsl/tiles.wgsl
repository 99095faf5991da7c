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
var diffuse_map: texture_2d<f32>;
@group(1) @binding(2) 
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
    let _e5 = abs(varying1_);
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e5.x, _e5.y), _e5.z)) & 2139095040u))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e24 = varying2_.xyz;
    let _e25 = abs(_e24);
    let _e37 = (_e24 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e25.x, _e25.y), _e25.z)) & 2139095040u))));
    let _e41 = (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f)));
    let _e53 = textureSample(normal_map, texture_sampler, varying3_);
    let _e57 = vec3(1f);
    let _e59 = ((_e53.xyz * 2f) - _e57);
    let _e67 = (((_e41 * _e59.x) + ((((_e22.yzx * _e41.zxy) - (_e22.zxy * _e41.yzx)) * varying2_.w) * _e59.y)) + (_e22 * _e59.z));
    let _e68 = abs(_e67);
    let _e80 = (_e67 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e68.x, _e68.y), _e68.z)) & 2139095040u))));
    let _e84 = (_e80 * inverseSqrt(max(dot(_e80, _e80), 0.000000000000000000000000000000000000011754944f)));
    let _e96 = textureSample(diffuse_map, texture_sampler, varying3_);
    let _e97 = _e96.xyz;
    let _e103 = -(varying0_);
    let _e104 = abs(_e103);
    let _e116 = (_e103 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e104.x, _e104.y), _e104.z)) & 2139095040u))));
    let _e126 = (vec3<f32>(2f, 2.5f, 3f) - varying0_);
    let _e127 = abs(_e126);
    let _e132 = max(max(_e127.x, _e127.y), _e127.z);
    let _e139 = (_e126 * bitcast<f32>((2130706432u - (bitcast<u32>(_e132) & 2139095040u))));
    let _e140 = dot(_e139, _e139);
    let _e142 = inverseSqrt(max(_e140, 0.000000000000000000000000000000000000011754944f));
    let _e143 = (_e139 * _e142);
    let _e154 = max(dot(_e84, _e143), 0f);
    let _e156 = (_e143 + (_e116 * inverseSqrt(max(dot(_e116, _e116), 0.000000000000000000000000000000000000011754944f))));
    let _e184 = vec4<f32>(clamp(((((vec3(0.35f) * _e97) * vec3(0.2f)) + ((1f / (1f + (((_e140 * _e142) * bitcast<f32>((bitcast<u32>(_e132) & 2139095040u))) * 0.02f))) * ((_e154 * _e97) + (select(0f, pow(max((dot(_e84, _e156) * inverseSqrt(max(dot(_e156, _e156), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e154 > 0f)) * vec3<f32>(0.5f, 0.5f, 0.45f))))) + (max(dot(_e84, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * (_e97 * vec3<f32>(0.25f, 0.25f, 0.3f)))), vec3(0f), _e57), _e96.w);
    return vec4<f32>(select(((pow(max(_e184.x, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e184.x * 12.92f), (_e184.x <= 0.0031308f)), select(((pow(max(_e184.y, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e184.y * 12.92f), (_e184.y <= 0.0031308f)), select(((pow(max(_e184.z, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e184.z * 12.92f), (_e184.z <= 0.0031308f)), _e184.w);
}
