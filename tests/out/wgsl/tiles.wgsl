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
    let _e102 = textureSample(diffuse_map, texture_sampler, varying3_);
    let _e103 = _e102.xyz;
    let _e109 = -(varying0_);
    let _e113 = (bitcast<vec3<u32>>(_e109) & vec3(2139095040u));
    let _e124 = (_e109 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e113.x, _e113.y), _e113.z))))));
    let _e134 = (vec3<f32>(2f, 2.5f, 3f) - varying0_);
    let _e138 = (bitcast<vec3<u32>>(_e134) & vec3(2139095040u));
    let _e144 = bitcast<f32>(max(max(_e138.x, _e138.y), _e138.z));
    let _e149 = (_e134 * bitcast<f32>((2130706432u - bitcast<u32>(_e144))));
    let _e150 = dot(_e149, _e149);
    let _e152 = inverseSqrt(max(_e150, 0.000000000000000000000000000000000000011754944f));
    let _e153 = (_e149 * _e152);
    let _e160 = max(dot(_e90, _e153), 0f);
    let _e162 = (_e153 + (_e124 * inverseSqrt(max(dot(_e124, _e124), 0.000000000000000000000000000000000000011754944f))));
    let _e190 = vec4<f32>(clamp(((((vec3(0.35f) * _e103) * vec3(0.2f)) + ((1f / (1f + (((_e150 * _e152) * _e144) * 0.02f))) * ((_e160 * _e103) + (select(0f, pow(max((dot(_e90, _e162) * inverseSqrt(max(dot(_e162, _e162), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e160 > 0f)) * vec3<f32>(0.5f, 0.5f, 0.45f))))) + (max(dot(_e90, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * (_e103 * vec3<f32>(0.25f, 0.25f, 0.3f)))), vec3(0f), _e61), _e102.w);
    return vec4<f32>(select(((pow(max(_e190.x, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e190.x * 12.92f), (_e190.x <= 0.0031308f)), select(((pow(max(_e190.y, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e190.y * 12.92f), (_e190.y <= 0.0031308f)), select(((pow(max(_e190.z, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e190.z * 12.92f), (_e190.z <= 0.0031308f)), _e190.w);
}
