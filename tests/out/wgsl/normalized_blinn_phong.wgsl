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
    let _e31 = -(varying0_);
    let _e32 = abs(_e31);
    let _e40 = (_e31 * (1f / max(max(max(_e32.x, _e32.y), _e32.z), 0.000000000000000000000000000000000000011754944f)));
    let _e49 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e50 = abs(_e49);
    let _e58 = (_e49 * (1f / max(max(max(_e50.x, _e50.y), _e50.z), 0.000000000000000000000000000000000000011754944f)));
    let _e62 = (_e58 * inverseSqrt(max(dot(_e58, _e58), 0.000000000000000000000000000000000000011754944f)));
    let _e64 = max(dot(_e16, _e62), 0f);
    let _e68 = (_e62 + (_e40 * inverseSqrt(max(dot(_e40, _e40), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.01f, 0.01f, 0.016f) + ((_e64 * vec3<f32>(0.5f, 0.3f, 0.2f)) + (((_e64 * 6.7708335f) * pow(max((dot(_e16, _e68) * inverseSqrt(max(dot(_e68, _e68), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f)) * vec3(0.5f)))), vec3(0f), vec3(1f)), 1f);
}
