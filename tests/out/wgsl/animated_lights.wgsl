struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
    lights_0_position: vec4<f32>,
    lights_0_diffuse: vec4<f32>,
    lights_1_position: vec4<f32>,
    lights_1_diffuse: vec4<f32>,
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
    let _e21 = vec3<f32>(0.6f, 0.6f, 0.65f);
    let _e27 = -(varying0_);
    let _e28 = abs(_e27);
    let _e36 = (_e27 * (1f / max(max(max(_e28.x, _e28.y), _e28.z), 0.000000000000000000000000000000000000011754944f)));
    let _e40 = (_e36 * inverseSqrt(max(dot(_e36, _e36), 0.000000000000000000000000000000000000011754944f)));
    let _e43 = transforms.lights_0_position;
    let _e45 = _e43.xyz;
    let _e47 = (_e43.w == 0f);
    let _e51 = ((_e45 / vec3(select(_e43.w, 1f, _e47))) - varying0_);
    let _e52 = abs(_e51);
    let _e57 = max(max(_e52.x, _e52.y), _e52.z);
    let _e60 = (_e51 * (1f / max(_e57, 0.000000000000000000000000000000000000011754944f)));
    let _e61 = dot(_e60, _e60);
    let _e63 = inverseSqrt(max(_e61, 0.000000000000000000000000000000000000011754944f));
    let _e70 = abs(_e45);
    let _e78 = (_e45 * (1f / max(max(max(_e70.x, _e70.y), _e70.z), 0.000000000000000000000000000000000000011754944f)));
    let _e83 = select((_e60 * _e63), (_e78 * inverseSqrt(max(dot(_e78, _e78), 0.000000000000000000000000000000000000011754944f))), _e47);
    let _e86 = max(dot(_e16, _e83), 0f);
    let _e88 = transforms.lights_0_diffuse;
    let _e96 = (_e83 + _e40);
    let _e111 = transforms.lights_1_position;
    let _e112 = _e111.xyz;
    let _e114 = (_e111.w == 0f);
    let _e118 = ((_e112 / vec3(select(_e111.w, 1f, _e114))) - varying0_);
    let _e119 = abs(_e118);
    let _e124 = max(max(_e119.x, _e119.y), _e119.z);
    let _e127 = (_e118 * (1f / max(_e124, 0.000000000000000000000000000000000000011754944f)));
    let _e128 = dot(_e127, _e127);
    let _e130 = inverseSqrt(max(_e128, 0.000000000000000000000000000000000000011754944f));
    let _e137 = abs(_e112);
    let _e145 = (_e112 * (1f / max(max(max(_e137.x, _e137.y), _e137.z), 0.000000000000000000000000000000000000011754944f)));
    let _e150 = select((_e127 * _e130), (_e145 * inverseSqrt(max(dot(_e145, _e145), 0.000000000000000000000000000000000000011754944f))), _e114);
    let _e153 = max(dot(_e16, _e150), 0f);
    let _e155 = transforms.lights_1_diffuse;
    let _e163 = (_e150 + _e40);
    return vec4<f32>(clamp(((vec3(0.04f) + (select((1f / (1f + ((_e57 * (_e61 * _e63)) * 0.05f))), 1f, _e47) * ((_e86 * (_e21 * _e88.xyz)) + (select(0f, pow(max((dot(_e16, _e96) * inverseSqrt(max(dot(_e96, _e96), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e86 > 0f)) * vec3<f32>(0.8f, 0.64f, 0.48f))))) + (select((1f / (1f + ((_e124 * (_e128 * _e130)) * 0.05f))), 1f, _e114) * ((_e153 * (_e21 * _e155.xyz)) + (select(0f, pow(max((dot(_e16, _e163) * inverseSqrt(max(dot(_e163, _e163), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e153 > 0f)) * vec3<f32>(0.48f, 0.56f, 0.8f))))), vec3(0f), vec3(1f)), 1f);
}
