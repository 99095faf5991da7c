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
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e18 = abs(varying0_);
    let _e23 = max(max(_e18.x, _e18.y), _e18.z);
    let _e24 = (_e23 > 0f);
    let _e29 = select(_e16, normalize((varying0_ / vec3(select(1f, _e23, _e24)))), _e24);
    let _e37 = textureSample(environment_map, texture_sampler, (_e29 - ((2f * dot(_e29, _e17)) * _e17)));
    let _e55 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e56 = abs(_e55);
    let _e61 = max(max(_e56.x, _e56.y), _e56.z);
    let _e62 = (_e61 > 0f);
    let _e67 = select(_e16, normalize((_e55 / vec3(select(1f, _e61, _e62)))), _e62);
    let _e69 = max(dot(_e17, _e67), 0f);
    let _e71 = vec3(1f);
    let _e73 = (_e67 + vec3<f32>(0f, 0f, 1f));
    let _e80 = max(dot(_e17, (_e73 * inverseSqrt(max(dot(_e73, _e73), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e90 = vec4<f32>(clamp((vec3(0.02f) + ((_e69 * vec3<f32>(0.35f, 0.35f, 0.4f)) + (select(0f, select(0f, pow(_e80, 48f), (_e80 > 0f)), (_e69 > 0f)) * vec3(0.6f)))), _e16, _e71), 1f);
    return vec4<f32>(clamp((_e90.xyz + (vec3(0.5f) * _e37.xyz)), _e16, _e71), _e90.w);
}
