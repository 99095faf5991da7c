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
    let _e10 = max(max(_e5.x, _e5.y), _e5.z);
    let _e12 = (_e10 > 0f);
    let _e18 = vec3(0f);
    let _e19 = select(_e18, normalize((varying1_ / vec3(select(1f, _e10, _e12)))), _e12);
    let _e20 = varying2_.xyz;
    let _e21 = abs(_e20);
    let _e26 = max(max(_e21.x, _e21.y), _e21.z);
    let _e27 = (_e26 > 0f);
    let _e32 = select(_e18, normalize((_e20 / vec3(select(1f, _e26, _e27)))), _e27);
    let _e56 = textureSampleLevel(normal_map, texture_sampler, ((floor((varying3_ * vec2<f32>(16f, 8f))) + vec2(0.5f)) * vec2<f32>(0.0625f, 0.125f)), 0.0);
    let _e60 = vec3(1f);
    let _e62 = ((_e56.xyz * 2f) - _e60);
    let _e70 = (((_e32 * _e62.x) + ((((_e19.yzx * _e32.zxy) - (_e19.zxy * _e32.yzx)) * varying2_.w) * _e62.y)) + (_e19 * _e62.z));
    let _e71 = abs(_e70);
    let _e76 = max(max(_e71.x, _e71.y), _e71.z);
    let _e77 = (_e76 > 0f);
    let _e82 = select(_e18, normalize((_e70 / vec3(select(1f, _e76, _e77)))), _e77);
    let _e92 = -(varying0_);
    let _e93 = abs(_e92);
    let _e98 = max(max(_e93.x, _e93.y), _e93.z);
    let _e99 = (_e98 > 0f);
    let _e109 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e110 = abs(_e109);
    let _e115 = max(max(_e110.x, _e110.y), _e110.z);
    let _e116 = (_e115 > 0f);
    let _e121 = select(_e18, normalize((_e109 / vec3(select(1f, _e115, _e116)))), _e116);
    let _e123 = max(dot(_e82, _e121), 0f);
    let _e125 = (_e121 + select(_e18, normalize((_e92 / vec3(select(1f, _e98, _e99)))), _e99));
    let _e132 = max(dot(_e82, (_e125 * inverseSqrt(max(dot(_e125, _e125), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e123 * vec3<f32>(0.7f, 0.7f, 0.75f)) + (select(0f, select(0f, pow(_e132, 24f), (_e132 > 0f)), (_e123 > 0f)) * vec3(0.6f)))) + (max(dot(_e82, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.14f, 0.14f, 0.225f))), _e18, _e60), 1f);
}
