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
    let _e3 = abs(varying1_);
    let _e15 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    let _e20 = (_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f)));
    let _e21 = abs(varying0_);
    let _e33 = (varying0_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e21.x, _e21.y), _e21.z)) & 2139095040u))));
    let _e37 = (_e33 * inverseSqrt(max(dot(_e33, _e33), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = textureSample(environment_map, texture_sampler, (_e37 - ((2f * dot(_e37, _e20)) * _e20)));
    let _e54 = vec3(0f);
    let _e66 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e67 = abs(_e66);
    let _e79 = (_e66 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e67.x, _e67.y), _e67.z)) & 2139095040u))));
    let _e83 = (_e79 * inverseSqrt(max(dot(_e79, _e79), 0.000000000000000000000000000000000000011754944f)));
    let _e85 = max(dot(_e20, _e83), 0f);
    let _e87 = vec3(1f);
    let _e89 = (_e83 + vec3<f32>(0f, 0f, 1f));
    let _e103 = vec4<f32>(clamp((vec3(0.02f) + ((_e85 * vec3<f32>(0.35f, 0.35f, 0.4f)) + (select(0f, pow(max((dot(_e20, _e89) * inverseSqrt(max(dot(_e89, _e89), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e85 > 0f)) * vec3(0.6f)))), _e54, _e87), 1f);
    return vec4<f32>(clamp((_e103.xyz + (vec3(0.5f) * _e45.xyz)), _e54, _e87), _e103.w);
}
