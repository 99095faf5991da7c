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
    let _e22 = vec3(0.01f);
    let _e23 = -(varying0_);
    let _e24 = abs(_e23);
    let _e29 = max(max(_e24.x, _e24.y), _e24.z);
    let _e30 = (_e29 > 0f);
    let _e42 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e43 = abs(_e42);
    let _e48 = max(max(_e43.x, _e43.y), _e43.z);
    let _e49 = (_e48 > 0f);
    let _e52 = (_e42 / vec3(select(1f, _e48, _e49)));
    let _e53 = length(_e52);
    let _e56 = select(_e16, (_e52 / vec3(_e53)), _e49);
    let _e57 = (_e48 * _e53);
    let _e69 = dot(_e56, vec3<f32>(-0f, 0.70710677f, 0.70710677f));
    let _e77 = max(dot(_e17, _e56), 0f);
    let _e86 = (_e56 + select(_e16, normalize((_e23 / vec3(select(1f, _e29, _e30)))), _e30));
    let _e93 = max(dot(_e17, (_e86 * inverseSqrt(max(dot(_e86, _e86), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp((_e22 + (((1f / (1f + (_e57 * (0.1f + (0.02f * _e57))))) * select(0f, select(0f, pow(_e69, 8f), (_e69 > 0f)), (_e69 >= 0.8660254f))) * ((_e22 + (_e77 * vec3<f32>(0.6f, 0.57f, 0.56f))) + (select(0f, select(0f, pow(_e93, 48f), (_e93 > 0f)), (_e77 > 0f)) * vec3(0.8f))))), _e16, vec3(1f)), 1f);
}
