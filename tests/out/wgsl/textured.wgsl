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
    let _e7 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e18 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e7.x, _e7.y), _e7.z))))));
    let _e23 = (_e18 * inverseSqrt(max(dot(_e18, _e18), 0.000000000000000000000000000000000000011754944f)));
    let _e36 = textureSample(diffuse_map, texture_sampler, varying2_);
    let _e37 = _e36.xyz;
    let _e40 = (vec3(0.9f) * _e37);
    let _e43 = textureSample(specular_map, texture_sampler, varying2_);
    let _e48 = -(varying0_);
    let _e52 = (bitcast<vec3<u32>>(_e48) & vec3(2139095040u));
    let _e63 = (_e48 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e52.x, _e52.y), _e52.z))))));
    let _e73 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e77 = (bitcast<vec3<u32>>(_e73) & vec3(2139095040u));
    let _e83 = bitcast<f32>(max(max(_e77.x, _e77.y), _e77.z));
    let _e88 = (_e73 * bitcast<f32>((2130706432u - bitcast<u32>(_e83))));
    let _e89 = dot(_e88, _e88);
    let _e91 = inverseSqrt(max(_e89, 0.000000000000000000000000000000000000011754944f));
    let _e92 = (_e88 * _e91);
    let _e99 = max(dot(_e23, _e92), 0f);
    let _e101 = (_e92 + (_e63 * inverseSqrt(max(dot(_e63, _e63), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((((vec3(0.3f) * _e37) * vec3(0.2f)) + ((1f / (1f + (((_e89 * _e91) * _e83) * 0.05f))) * ((_e99 * _e40) + (select(0f, pow(max((dot(_e23, _e101) * inverseSqrt(max(dot(_e101, _e101), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e99 > 0f)) * _e43.xyz)))) + (max(dot(_e23, vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f)), 0f) * (_e40 * vec3<f32>(0.3f, 0.3f, 0.4f)))), vec3(0f), vec3(1f)), _e36.w);
}
