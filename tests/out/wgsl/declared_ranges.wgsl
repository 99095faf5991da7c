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
    let _e3 = normalize(varying1_);
    let _e22 = (vec3<f32>(1f, 3f, 2f) - varying0_);
    let _e24 = normalize(_e22);
    let _e29 = max(dot(_e3, _e24), 0f);
    let _e33 = (_e24 + normalize(-(varying0_)));
    let _e52 = (vec3<f32>(-2f, 2f, 1f) - varying0_);
    let _e53 = normalize(_e52);
    let _e64 = dot(_e53, vec3<f32>(-0.34815532f, 0.34815532f, 0.87038827f));
    return vec4<f32>(min(((vec3(0.04f) + ((1f / (0.5f + (0.02f * dot(_e22, _e22)))) * ((_e29 * vec3<f32>(0.6f, 0.3f, 0.2f)) + (select(0f, pow(max((dot(_e3, _e33) * inverseSqrt(dot(_e33, _e33))), 0.000000000000000000000000000000000000011754944f), 40f), (_e29 > 0f)) * vec3(0.8f))))) + (((1f / (1f + (length(_e52) * 0.1f))) * select(0f, pow(max(_e64, 0.9063078f), 4f), (_e64 >= 0.9063078f))) * (max(dot(_e3, _e53), 0f) * vec3<f32>(0.24f, 0.12f, 0.1f)))), vec3(1f)), 1f);
}
