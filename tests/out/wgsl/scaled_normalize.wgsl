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
    let _e14 = (_e8 * normal);
    let _e15 = abs(_e14);
    let _e24 = (_e14 * (1f / max(max(max(_e15.x, _e15.y), _e15.z), 0.000000000000000000000000000000000000011754944f)));
    let _e28 = (_e24 * inverseSqrt(max(dot(_e24, _e24), 0.000000000000000000000000000000000000011754944f)));
    let _e37 = vec3(0f);
    let _e50 = max(dot(_e28, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    let _e69 = (_e37 - _e11.xyz);
    let _e70 = abs(_e69);
    let _e75 = max(max(_e70.x, _e70.y), _e70.z);
    let _e78 = (_e69 * (1f / max(_e75, 0.000000000000000000000000000000000000011754944f)));
    let _e79 = dot(_e78, _e78);
    let _e81 = inverseSqrt(max(_e79, 0.000000000000000000000000000000000000011754944f));
    let _e82 = (_e78 * _e81);
    let _e89 = max(dot(_e28, _e82), 0f);
    let _e97 = (_e82 + vec3<f32>(0f, 0f, 1f));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((_e50 * vec3<f32>(0.8f, 0.6f, 0.2f)) + (select(0f, pow(max((dot(_e28, vec3<f32>(0.33333334f, 0.6666667f, 1.6666666f)) * 0.5477226f), 0.000000000000000000000000000000000000011754944f), 30f), (_e50 > 0f)) * vec3(0.7f)))) + ((1f / (1f + ((_e75 * (_e79 * _e81)) * 0.1f))) * ((_e89 * vec3<f32>(0.32f, 0.24f, 0.08f)) + (select(0f, pow(max((dot(_e28, _e97) * inverseSqrt(max(dot(_e97, _e97), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 30f), (_e89 > 0f)) * vec3(0.28f))))), _e37, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
