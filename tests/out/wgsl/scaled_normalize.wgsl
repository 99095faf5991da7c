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
    let _e57 = max(dot(_e29, vec3<f32>(0.18257418f, 0.36514837f, 0.91287094f)), 0f);
    let _e67 = (_e28 - _e11.xyz);
    let _e68 = abs(_e67);
    let _e73 = max(max(_e68.x, _e68.y), _e68.z);
    let _e74 = (_e73 > 0f);
    let _e77 = (_e67 / vec3(select(1f, _e73, _e74)));
    let _e78 = length(_e77);
    let _e81 = select(_e28, (_e77 / vec3(_e78)), _e74);
    let _e87 = max(dot(_e29, _e81), 0f);
    let _e95 = (_e81 + vec3<f32>(0f, 0f, 1f));
    let _e96 = abs(_e95);
    let _e101 = max(max(_e96.x, _e96.y), _e96.z);
    let _e102 = (_e101 > 0f);
    let _e109 = max(dot(_e29, select(_e28, normalize((_e95 / vec3(select(1f, _e101, _e102)))), _e102)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((_e48 * vec3<f32>(0.8f, 0.6f, 0.2f)) + (select(0f, select(0f, pow(_e57, 30f), (_e57 > 0f)), (_e48 > 0f)) * vec3(0.7f)))) + ((1f / (1f + ((_e73 * _e78) * 0.1f))) * ((_e87 * vec3<f32>(0.32f, 0.24f, 0.08f)) + (select(0f, select(0f, pow(_e109, 30f), (_e109 > 0f)), (_e87 > 0f)) * vec3(0.28f))))), _e28, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
