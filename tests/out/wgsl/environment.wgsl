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
    let _e12 = (varying1_ * (1f / max(max(max(_e3.x, _e3.y), _e3.z), 0.000000000000000000000000000000000000011754944f)));
    let _e16 = (_e12 * inverseSqrt(max(dot(_e12, _e12), 0.000000000000000000000000000000000000011754944f)));
    let _e17 = abs(varying0_);
    let _e25 = (varying0_ * (1f / max(max(max(_e17.x, _e17.y), _e17.z), 0.000000000000000000000000000000000000011754944f)));
    let _e29 = (_e25 * inverseSqrt(max(dot(_e25, _e25), 0.000000000000000000000000000000000000011754944f)));
    let _e37 = textureSample(environment_map, texture_sampler, (_e29 - ((2f * dot(_e29, _e16)) * _e16)));
    let _e46 = vec3(0f);
    let _e58 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e59 = abs(_e58);
    let _e67 = (_e58 * (1f / max(max(max(_e59.x, _e59.y), _e59.z), 0.000000000000000000000000000000000000011754944f)));
    let _e71 = (_e67 * inverseSqrt(max(dot(_e67, _e67), 0.000000000000000000000000000000000000011754944f)));
    let _e73 = max(dot(_e16, _e71), 0f);
    let _e75 = vec3(1f);
    let _e77 = (_e71 + vec3<f32>(0f, 0f, 1f));
    let _e91 = vec4<f32>(clamp((vec3(0.02f) + ((_e73 * vec3<f32>(0.35f, 0.35f, 0.4f)) + (select(0f, pow(max((dot(_e16, _e77) * inverseSqrt(max(dot(_e77, _e77), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e73 > 0f)) * vec3(0.6f)))), _e46, _e75), 1f);
    return vec4<f32>(clamp((_e91.xyz + (vec3(0.5f) * _e37.xyz)), _e46, _e75), _e91.w);
}
