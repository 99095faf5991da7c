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
    let _e12 = (varying1_ * (1f / max(max(max(_e3.x, _e3.y), _e3.z), 0.000000000000000000000000000000000000011754944f)));
    let _e16 = (_e12 * inverseSqrt(max(dot(_e12, _e12), 0.000000000000000000000000000000000000011754944f)));
    let _e33 = -(varying0_);
    let _e34 = abs(_e33);
    let _e42 = (_e33 * (1f / max(max(max(_e34.x, _e34.y), _e34.z), 0.000000000000000000000000000000000000011754944f)));
    let _e51 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e52 = abs(_e51);
    let _e60 = (_e51 * (1f / max(max(max(_e52.x, _e52.y), _e52.z), 0.000000000000000000000000000000000000011754944f)));
    let _e64 = (_e60 * inverseSqrt(max(dot(_e60, _e60), 0.000000000000000000000000000000000000011754944f)));
    let _e66 = max(dot(_e16, _e64), 0f);
    let _e70 = (_e64 + (_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.03825f, 0.0147f, 0.0045f) + ((_e66 * vec3<f32>(0.7038f, 0.27048f, 0.0828f)) + (select(0f, pow(max((dot(_e16, _e70) * inverseSqrt(max(dot(_e70, _e70), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 12.8f), (_e66 > 0f)) * vec3<f32>(0.256777f, 0.137622f, 0.086014f)))), vec3(0f), vec3(1f)), 1f);
}
