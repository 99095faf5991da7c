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
    let _e20 = max(max(_e15.x, _e15.y), _e15.z);
    let _e22 = (_e20 > 0f);
    let _e28 = vec3(0f);
    let _e29 = select(_e28, normalize((_e14 / vec3(select(1f, _e20, _e22)))), _e22);
    let _e48 = max(dot(_e29, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    let _e58 = max(dot(_e29, vec3<f32>(0.18257418f, 0.36514837f, 0.91287094f)), 0f);
    let _e68 = (_e28 - _e11.xyz);
    let _e69 = abs(_e68);
    let _e74 = max(max(_e69.x, _e69.y), _e69.z);
    let _e75 = (_e74 > 0f);
    let _e78 = (_e68 / vec3(select(1f, _e74, _e75)));
    let _e79 = length(_e78);
    let _e82 = select(_e28, (_e78 / vec3(_e79)), _e75);
    let _e88 = max(dot(_e29, _e82), 0f);
    let _e96 = (_e82 + vec3<f32>(0f, 0f, 1f));
    let _e102 = max(dot(_e29, (_e96 * inverseSqrt(max(dot(_e96, _e96), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((_e48 * vec3<f32>(0.8f, 0.6f, 0.2f)) + (select(0f, select(0f, pow(_e58, 30f), (_e58 > 0f)), (_e48 > 0f)) * vec3(0.7f)))) + ((1f / (1f + ((_e74 * _e79) * 0.1f))) * ((_e88 * vec3<f32>(0.32f, 0.24f, 0.08f)) + (select(0f, select(0f, pow(_e102, 30f), (_e102 > 0f)), (_e88 > 0f)) * vec3(0.28f))))), _e28, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
