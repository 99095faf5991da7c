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
    let _e24 = vec3(0.01f);
    let _e25 = -(varying0_);
    let _e26 = abs(_e25);
    let _e34 = (_e25 * (1f / max(max(max(_e26.x, _e26.y), _e26.z), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e54 = (_e45 * (1f / max(_e51, 0.000000000000000000000000000000000000011754944f)));
    let _e55 = dot(_e54, _e54);
    let _e57 = inverseSqrt(max(_e55, 0.000000000000000000000000000000000000011754944f));
    let _e58 = (_e54 * _e57);
    let _e60 = (_e51 * (_e55 * _e57));
    let _e72 = dot(_e58, vec3<f32>(-0f, 0.70710677f, 0.70710677f));
    let _e79 = max(dot(_e16, _e58), 0f);
    let _e88 = (_e58 + (_e34 * inverseSqrt(max(dot(_e34, _e34), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((_e24 + (((1f / (1f + (_e60 * (0.1f + (0.02f * _e60))))) * select(0f, pow(max(_e72, 0.8660254f), 8f), (_e72 >= 0.8660254f))) * ((_e24 + (_e79 * vec3<f32>(0.6f, 0.57f, 0.56f))) + (select(0f, pow(max((dot(_e16, _e88) * inverseSqrt(max(dot(_e88, _e88), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e79 > 0f)) * vec3(0.8f))))), vec3(0f), vec3(1f)), 1f);
}
