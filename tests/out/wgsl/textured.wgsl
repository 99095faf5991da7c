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
    let _e13 = (varying1_ * (1f / max(max(max(_e4.x, _e4.y), _e4.z), 0.000000000000000000000000000000000000011754944f)));
    let _e17 = (_e13 * inverseSqrt(max(dot(_e13, _e13), 0.000000000000000000000000000000000000011754944f)));
    let _e30 = textureSample(diffuse_map, texture_sampler, varying2_);
    let _e31 = _e30.xyz;
    let _e34 = (vec3(0.9f) * _e31);
    let _e37 = textureSample(specular_map, texture_sampler, varying2_);
    let _e42 = -(varying0_);
    let _e43 = abs(_e42);
    let _e51 = (_e42 * (1f / max(max(max(_e43.x, _e43.y), _e43.z), 0.000000000000000000000000000000000000011754944f)));
    let _e61 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e62 = abs(_e61);
    let _e67 = max(max(_e62.x, _e62.y), _e62.z);
    let _e70 = (_e61 * (1f / max(_e67, 0.000000000000000000000000000000000000011754944f)));
    let _e71 = dot(_e70, _e70);
    let _e73 = inverseSqrt(max(_e71, 0.000000000000000000000000000000000000011754944f));
    let _e74 = (_e70 * _e73);
    let _e81 = max(dot(_e17, _e74), 0f);
    let _e83 = (_e74 + (_e51 * inverseSqrt(max(dot(_e51, _e51), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((((vec3(0.3f) * _e31) * vec3(0.2f)) + ((1f / (1f + ((_e67 * (_e71 * _e73)) * 0.05f))) * ((_e81 * _e34) + (select(0f, pow(max((dot(_e17, _e83) * inverseSqrt(max(dot(_e83, _e83), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e81 > 0f)) * _e37.xyz)))) + (max(dot(_e17, vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f)), 0f) * (_e34 * vec3<f32>(0.3f, 0.3f, 0.4f)))), vec3(0f), vec3(1f)), _e30.w);
}
