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
    let _e41 = (vec3<f32>(-2f, 1f, 1f) - varying0_);
    let _e42 = abs(_e41);
    let _e47 = max(max(_e42.x, _e42.y), _e42.z);
    let _e50 = (_e41 * (1f / max(_e47, 0.000000000000000000000000000000000000011754944f)));
    let _e51 = dot(_e50, _e50);
    let _e53 = inverseSqrt(max(_e51, 0.000000000000000000000000000000000000011754944f));
    return vec4<f32>(clamp(((vec3<f32>(0.02f, 0.03f, 0.02f) + (max(dot(_e16, vec3(0.57735026f)), 0f) * vec3<f32>(0.3f, 0.8f, 0.4f))) + ((1f / (1f + ((_e47 * (_e51 * _e53)) * 0.1f))) * (max(dot(_e16, (_e50 * _e53)), 0f) * vec3<f32>(0.15f, 0.32f, 0.12f)))), vec3(0f), vec3(1f)), 1f);
}
