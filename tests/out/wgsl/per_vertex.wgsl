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
    let _e21 = vec3(1f);
    let _e23 = vec3(0f);
    let _e27 = -(_e13);
    let _e28 = abs(_e27);
    let _e33 = max(max(_e28.x, _e28.y), _e28.z);
    let _e34 = (_e33 > 0f);
    let _e39 = select(_e23, normalize((_e27 / vec3(select(1f, _e33, _e34)))), _e34);
    let _e45 = (vec3<f32>(1f, 2f, 3f) - _e13);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e52 = (_e51 > 0f);
    let _e55 = (_e45 / vec3(select(1f, _e51, _e52)));
    let _e56 = length(_e55);
    let _e59 = select(_e23, (_e55 / vec3(_e56)), _e52);
    let _e65 = max(dot(_e14, _e59), 0f);
    let _e67 = (_e59 + _e39);
    let _e74 = max(dot(_e14, (_e67 * inverseSqrt(max(dot(_e67, _e67), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e87 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e89 = max(dot(_e14, _e87), 0f);
    let _e97 = (_e87 + _e39);
    let _e103 = max(dot(_e14, (_e97 * inverseSqrt(max(dot(_e97, _e97), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + ((_e51 * _e56) * 0.05f))) * ((_e65 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, select(0f, pow(_e74, 96f), (_e74 > 0f)), (_e65 > 0f)) * _e21)))) + ((_e89 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, select(0f, pow(_e103, 96f), (_e103 > 0f)), (_e89 > 0f)) * vec3(0.3f)))), _e23, _e21), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
