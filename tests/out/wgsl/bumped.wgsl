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
    let _e38 = floor((varying3_ * vec2<f32>(32f, 16f)));
    let _e45 = vec2<f32>(0.03125f, 0.0625f);
    let _e49 = textureSampleLevel(bump_map, texture_sampler, ((_e38 + vec2<f32>(1.5f, 0.5f)) * _e45), 0.0);
    let _e58 = textureSampleLevel(bump_map, texture_sampler, ((_e38 + vec2<f32>(-0.5f, 0.5f)) * _e45), 0.0);
    let _e67 = textureSampleLevel(bump_map, texture_sampler, ((_e38 + vec2<f32>(0.5f, 1.5f)) * _e45), 0.0);
    let _e76 = textureSampleLevel(bump_map, texture_sampler, ((_e38 + vec2<f32>(0.5f, -0.5f)) * _e45), 0.0);
    let _e82 = _e19.yzx;
    let _e83 = _e32.zxy;
    let _e84 = _e19.zxy;
    let _e85 = _e32.yzx;
    let _e88 = ((_e82 * _e83) - (_e84 * _e85));
    let _e100 = ((_e19 + (((_e82 * _e88.zxy) - (_e84 * _e88.yzx)) * (_e49.x - _e58.x))) + (((_e85 * _e84) - (_e83 * _e82)) * ((_e67.x - _e76.x) * -(varying2_.w))));
    let _e101 = abs(_e100);
    let _e106 = max(max(_e101.x, _e101.y), _e101.z);
    let _e107 = (_e106 > 0f);
    let _e112 = select(_e18, normalize((_e100 / vec3(select(1f, _e106, _e107)))), _e107);
    let _e122 = -(varying0_);
    let _e123 = abs(_e122);
    let _e128 = max(max(_e123.x, _e123.y), _e123.z);
    let _e129 = (_e128 > 0f);
    let _e139 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e140 = abs(_e139);
    let _e145 = max(max(_e140.x, _e140.y), _e140.z);
    let _e146 = (_e145 > 0f);
    let _e151 = select(_e18, normalize((_e139 / vec3(select(1f, _e145, _e146)))), _e146);
    let _e153 = max(dot(_e112, _e151), 0f);
    let _e157 = (_e151 + select(_e18, normalize((_e122 / vec3(select(1f, _e128, _e129)))), _e129));
    let _e164 = max(dot(_e112, (_e157 * inverseSqrt(max(dot(_e157, _e157), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((vec3(0.04f) + ((_e153 * vec3<f32>(0.8f, 0.55f, 0.35f)) + (select(0f, select(0f, pow(_e164, 32f), (_e164 > 0f)), (_e153 > 0f)) * vec3(0.5f)))) + (max(dot(_e112, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * vec3<f32>(0.12f, 0.0825f, 0.0875f))), _e18, vec3(1f)), 1f);
}
