struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;
@group(1) @binding(0) 
var texture_sampler: sampler;
@group(1) @binding(1) 
var environment_map: texture_cube<f32>;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal));
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e6 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e6.x, _e6.y), _e6.z))))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e26 = (bitcast<vec3<u32>>(varying0_) & vec3(2139095040u));
    let _e37 = (varying0_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e26.x, _e26.y), _e26.z))))));
    let _e41 = (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f)));
    let _e49 = textureSample(environment_map, texture_sampler, (_e41 - ((2f * dot(_e41, _e22)) * _e22)));
    let _e58 = vec3(0f);
    let _e70 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e74 = (bitcast<vec3<u32>>(_e70) & vec3(2139095040u));
    let _e85 = (_e70 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e74.x, _e74.y), _e74.z))))));
    let _e89 = (_e85 * inverseSqrt(max(dot(_e85, _e85), 0.000000000000000000000000000000000000011754944f)));
    let _e91 = max(dot(_e22, _e89), 0f);
    let _e93 = vec3(1f);
    let _e95 = (_e89 + vec3<f32>(0f, 0f, 1f));
    let _e109 = vec4<f32>(clamp((vec3(0.02f) + ((_e91 * vec3<f32>(0.35f, 0.35f, 0.4f)) + (select(0f, pow(max((dot(_e22, _e95) * inverseSqrt(max(dot(_e95, _e95), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e91 > 0f)) * vec3(0.6f)))), _e58, _e93), 1f);
    return vec4<f32>(clamp((_e109.xyz + (vec3(0.5f) * _e49.xyz)), _e58, _e93), _e109.w);
}
