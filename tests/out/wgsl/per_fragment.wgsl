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
    let _e23 = vec3(1f);
    let _e29 = -(varying0_);
    let _e30 = abs(_e29);
    let _e38 = (_e29 * (1f / max(max(max(_e30.x, _e30.y), _e30.z), 0.000000000000000000000000000000000000011754944f)));
    let _e42 = (_e38 * inverseSqrt(max(dot(_e38, _e38), 0.000000000000000000000000000000000000011754944f)));
    let _e48 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e49 = abs(_e48);
    let _e54 = max(max(_e49.x, _e49.y), _e49.z);
    let _e57 = (_e48 * (1f / max(_e54, 0.000000000000000000000000000000000000011754944f)));
    let _e58 = dot(_e57, _e57);
    let _e60 = inverseSqrt(max(_e58, 0.000000000000000000000000000000000000011754944f));
    let _e61 = (_e57 * _e60);
    let _e68 = max(dot(_e16, _e61), 0f);
    let _e70 = (_e61 + _e42);
    let _e87 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e89 = max(dot(_e16, _e87), 0f);
    let _e97 = (_e87 + _e42);
    return vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + ((_e54 * (_e58 * _e60)) * 0.05f))) * ((_e68 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, pow(max((dot(_e16, _e70) * inverseSqrt(max(dot(_e70, _e70), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e68 > 0f)) * _e23)))) + ((_e89 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, pow(max((dot(_e16, _e97) * inverseSqrt(max(dot(_e97, _e97), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e89 > 0f)) * vec3(0.3f)))), vec3(0f), _e23), 1f);
}
