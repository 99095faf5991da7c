struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    let _e13 = _e11.xyz;
    let _e14 = (_e8 * normal);
    let _e23 = vec3(0f);
    let _e27 = -(_e13);
    let _e28 = abs(_e27);
    let _e33 = max(max(_e28.x, _e28.y), _e28.z);
    let _e34 = (_e33 > 0f);
    let _e47 = (vec3<f32>(1.5f, 2f, 2.5f) - _e13);
    let _e48 = abs(_e47);
    let _e53 = max(max(_e48.x, _e48.y), _e48.z);
    let _e54 = (_e53 > 0f);
    let _e57 = (_e47 / vec3(select(1f, _e53, _e54)));
    let _e58 = length(_e57);
    let _e61 = select(_e23, (_e57 / vec3(_e58)), _e54);
    let _e62 = (_e53 * _e58);
    let _e71 = max(dot(_e14, _e61), 0f);
    let _e76 = (_e61 + select(_e23, normalize((_e27 / vec3(select(1f, _e33, _e34)))), _e34));
    let _e83 = max(dot(_e14, (_e76 * inverseSqrt(max(dot(_e76, _e76), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((1f / (0.5f + (_e62 * (0.2f + (0.05f * _e62))))) * ((vec3(0.02f) + (_e71 * vec3<f32>(0.7f, 0.5f, 0.3f))) + (select(0f, select(0f, pow(_e83, 64f), (_e83 > 0f)), (_e71 > 0f)) * vec3(0.9f))))), _e23, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
