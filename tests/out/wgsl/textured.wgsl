struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
    @location(2) varying2_: vec2<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;
@group(1) @binding(0) 
var texture_sampler: sampler;
@group(1) @binding(1) 
var diffuse_map: texture_2d<f32>;
@group(1) @binding(2) 
var specular_map: texture_2d<f32>;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) texcoord: vec2<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal), texcoord);
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>, @location(2) varying2_: vec2<f32>) -> @location(0) vec4<f32> {
    let _e4 = abs(varying1_);
    let _e9 = max(max(_e4.x, _e4.y), _e4.z);
    let _e11 = (_e9 > 0f);
    let _e17 = vec3(0f);
    let _e18 = select(_e17, normalize((varying1_ / vec3(select(1f, _e9, _e11)))), _e11);
    let _e32 = vec2(0.5f);
    let _e40 = textureSampleLevel(diffuse_map, texture_sampler, ((floor((varying2_ * vec2<f32>(8f, 4f))) + _e32) * vec2<f32>(0.125f, 0.25f)), 0.0);
    let _e41 = _e40.xyz;
    let _e44 = (vec3(0.9f) * _e41);
    let _e57 = textureSampleLevel(specular_map, texture_sampler, ((floor((varying2_ * vec2<f32>(16f, 1f))) + _e32) * vec2<f32>(0.0625f, 1f)), 0.0);
    let _e62 = -(varying0_);
    let _e63 = abs(_e62);
    let _e68 = max(max(_e63.x, _e63.y), _e63.z);
    let _e69 = (_e68 > 0f);
    let _e80 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e81 = abs(_e80);
    let _e86 = max(max(_e81.x, _e81.y), _e81.z);
    let _e87 = (_e86 > 0f);
    let _e90 = (_e80 / vec3(select(1f, _e86, _e87)));
    let _e91 = length(_e90);
    let _e94 = select(_e17, (_e90 / vec3(_e91)), _e87);
    let _e100 = max(dot(_e18, _e94), 0f);
    let _e102 = (_e94 + select(_e17, normalize((_e62 / vec3(select(1f, _e68, _e69)))), _e69));
    let _e109 = max(dot(_e18, (_e102 * inverseSqrt(max(dot(_e102, _e102), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((((vec3(0.3f) * _e41) * vec3(0.2f)) + ((1f / (1f + ((_e86 * _e91) * 0.05f))) * ((_e100 * _e44) + (select(0f, select(0f, pow(_e109, 32f), (_e109 > 0f)), (_e100 > 0f)) * _e57.xyz)))) + (max(dot(_e18, vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f)), 0f) * (_e44 * vec3<f32>(0.3f, 0.3f, 0.4f)))), _e17, vec3(1f)), _e40.w);
}
