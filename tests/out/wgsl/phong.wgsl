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
    let _e39 = select(_e23, normalize((_e27 / vec3(select(1f, _e33, _e34)))), _e34);
    let _e43 = (vec3(2f) - _e13);
    let _e44 = abs(_e43);
    let _e49 = max(max(_e44.x, _e44.y), _e44.z);
    let _e50 = (_e49 > 0f);
    let _e53 = (_e43 / vec3(select(1f, _e49, _e50)));
    let _e54 = length(_e53);
    let _e57 = select(_e23, (_e53 / vec3(_e54)), _e50);
    let _e58 = (_e49 * _e54);
    let _e64 = max(dot(_e14, _e57), 0f);
    let _e71 = max(dot(reflect(-(_e57), _e14), _e39), 0f);
    let _e86 = max(dot(_e14, vec3<f32>(-0.6666667f, 0.6666667f, 0.33333334f)), 0f);
    let _e100 = max(dot(reflect(vec3<f32>(0.6666667f, -0.6666667f, -0.33333334f), _e14), _e39), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (_e58 * (0.02f * _e58)))) * ((_e64 * vec3<f32>(0.6f, 0.3f, 0.6f)) + (select(0f, select(0f, pow(_e71, 20f), (_e71 > 0f)), (_e64 > 0f)) * vec3(0.9f))))) + ((_e86 * vec3<f32>(0.18f, 0.09f, 0.18f)) + (select(0f, select(0f, pow(_e100, 20f), (_e100 > 0f)), (_e86 > 0f)) * vec3(0.54f)))), _e23, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
