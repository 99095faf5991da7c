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
    let _e27 = -(_e13);
    let _e28 = abs(_e27);
    let _e37 = (_e27 * (1f / max(max(max(_e28.x, _e28.y), _e28.z), 0.000000000000000000000000000000000000011754944f)));
    let _e49 = (vec3<f32>(1.5f, 2f, 2.5f) - _e13);
    let _e50 = abs(_e49);
    let _e55 = max(max(_e50.x, _e50.y), _e50.z);
    let _e58 = (_e49 * (1f / max(_e55, 0.000000000000000000000000000000000000011754944f)));
    let _e59 = dot(_e58, _e58);
    let _e61 = inverseSqrt(max(_e59, 0.000000000000000000000000000000000000011754944f));
    let _e62 = (_e58 * _e61);
    let _e64 = (_e55 * (_e59 * _e61));
    let _e73 = max(dot(_e14, _e62), 0f);
    let _e78 = (_e62 + (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f))));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((1f / (0.5f + (_e64 * (0.2f + (0.05f * _e64))))) * ((vec3(0.02f) + (_e73 * vec3<f32>(0.7f, 0.5f, 0.3f))) + (select(0f, pow(max((dot(_e14, _e78) * inverseSqrt(max(dot(_e78, _e78), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 64f), (_e73 > 0f)) * vec3(0.9f))))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
