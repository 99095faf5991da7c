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
    let _e16 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e4.x, _e4.y), _e4.z)) & 2139095040u))));
    let _e21 = (_e16 * inverseSqrt(max(dot(_e16, _e16), 0.000000000000000000000000000000000000011754944f)));
    let _e34 = textureSample(diffuse_map, texture_sampler, varying2_);
    let _e35 = _e34.xyz;
    let _e38 = (vec3(0.9f) * _e35);
    let _e41 = textureSample(specular_map, texture_sampler, varying2_);
    let _e46 = -(varying0_);
    let _e47 = abs(_e46);
    let _e59 = (_e46 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e47.x, _e47.y), _e47.z)) & 2139095040u))));
    let _e69 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e70 = abs(_e69);
    let _e75 = max(max(_e70.x, _e70.y), _e70.z);
    let _e82 = (_e69 * bitcast<f32>((2130706432u - (bitcast<u32>(_e75) & 2139095040u))));
    let _e83 = dot(_e82, _e82);
    let _e85 = inverseSqrt(max(_e83, 0.000000000000000000000000000000000000011754944f));
    let _e86 = (_e82 * _e85);
    let _e97 = max(dot(_e21, _e86), 0f);
    let _e99 = (_e86 + (_e59 * inverseSqrt(max(dot(_e59, _e59), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp(((((vec3(0.3f) * _e35) * vec3(0.2f)) + ((1f / (1f + (((_e83 * _e85) * bitcast<f32>((bitcast<u32>(_e75) & 2139095040u))) * 0.05f))) * ((_e97 * _e38) + (select(0f, pow(max((dot(_e21, _e99) * inverseSqrt(max(dot(_e99, _e99), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 32f), (_e97 > 0f)) * _e41.xyz)))) + (max(dot(_e21, vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f)), 0f) * (_e38 * vec3<f32>(0.3f, 0.3f, 0.4f)))), vec3(0f), vec3(1f)), _e34.w);
}
