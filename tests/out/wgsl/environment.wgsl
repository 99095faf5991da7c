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
    let _e34 = (_e29 - ((2f * dot(_e29, _e17)) * _e17));
    let _e38 = -(_e34);
    let _e42 = abs(_e34.x);
    let _e43 = abs(_e34.y);
    let _e46 = (abs(_e34.z) >= max(_e42, _e43));
    let _e47 = (_e43 >= _e42);
    let _e49 = select(select(_e34.x, _e34.y, _e47), _e34.z, _e46);
    let _e50 = (_e49 >= 0f);
    let _e65 = vec2(1f);
    let _e68 = vec2(0.5f);
    let _e81 = (((clamp(floor(((((vec2<f32>(select(select(select(_e34.z, _e38.z, _e50), _e34.x, _e47), select(_e38.x, _e34.x, _e50), _e46), select(select(_e38.y, select(_e38.z, _e34.z, _e50), _e47), _e38.y, _e46)) / vec2(max(abs(_e49), 0.000000000000000000000000000000000000011754944f))) + _e65) * _e68) * vec2(4f))), vec2(0f), vec2(3f)) + _e68) * _e68) - _e65);
    let _e84 = -(_e81.x);
    let _e85 = -(_e81.y);
    let _e100 = textureSampleLevel(environment_map, texture_sampler, select(select(select(vec3<f32>(-1f, _e85, _e81.x), vec3<f32>(1f, _e85, _e84), _e50), select(vec3<f32>(_e81.x, -1f, _e85), vec3<f32>(_e81.x, 1f, _e81.y), _e50), _e47), select(vec3<f32>(_e84, _e85, -1f), vec3<f32>(_e81.x, _e85, 1f), _e50), _e46), 0.0);
    let _e118 = (vec3<f32>(2f, 2f, 3f) - varying0_);
    let _e119 = abs(_e118);
    let _e124 = max(max(_e119.x, _e119.y), _e119.z);
    let _e125 = (_e124 > 0f);
    let _e130 = select(_e16, normalize((_e118 / vec3(select(1f, _e124, _e125)))), _e125);
    let _e132 = max(dot(_e17, _e130), 0f);
    let _e134 = vec3(1f);
    let _e136 = (_e130 + vec3<f32>(0f, 0f, 1f));
    let _e142 = max(dot(_e17, (_e136 * inverseSqrt(max(dot(_e136, _e136), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e152 = vec4<f32>(clamp((vec3(0.02f) + ((_e132 * vec3<f32>(0.35f, 0.35f, 0.4f)) + (select(0f, select(0f, pow(_e142, 48f), (_e142 > 0f)), (_e132 > 0f)) * vec3(0.6f)))), _e16, _e134), 1f);
    return vec4<f32>(clamp((_e152.xyz + (vec3(0.5f) * _e100.xyz)), _e16, _e134), _e152.w);
}
