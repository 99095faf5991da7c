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
    let _e96 = -(varying0_);
    let _e97 = abs(_e96);
    let _e109 = (_e96 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e97.x, _e97.y), _e97.z)) & 2139095040u))));
    let _e118 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e119 = abs(_e118);
    let _e131 = (_e118 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e119.x, _e119.y), _e119.z)) & 2139095040u))));
    let _e135 = (_e131 * inverseSqrt(max(dot(_e131, _e131), 0.000000000000000000000000000000000000011754944f)));
    let _e137 = max(dot(_e84, _e135), 0f);
    let _e139 = (_e135 + (_e109 * inverseSqrt(max(dot(_e109, _e109), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e137 * vec3<f32>(0.7f, 0.7f, 0.75f)) + (select(0f, pow(max((dot(_e84, _e139) * inverseSqrt(max(dot(_e139, _e139), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e137 > 0f)) * vec3(0.6f)))) + (max(dot(_e84, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.14f, 0.14f, 0.225f))), vec3(0f), _e57), 1f);
}
