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
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e31 = -(varying0_);
    let _e32 = abs(_e31);
    let _e37 = max(max(_e32.x, _e32.y), _e32.z);
    let _e38 = (_e37 > 0f);
    let _e48 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e49 = abs(_e48);
    let _e54 = max(max(_e49.x, _e49.y), _e49.z);
    let _e55 = (_e54 > 0f);
    let _e60 = select(_e16, normalize((_e48 / vec3(select(1f, _e54, _e55)))), _e55);
    let _e62 = max(dot(_e17, _e60), 0f);
    let _e66 = (_e60 + select(_e16, normalize((_e31 / vec3(select(1f, _e37, _e38)))), _e38));
    let _e73 = max(dot(_e17, (_e66 * inverseSqrt(max(dot(_e66, _e66), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp((vec3<f32>(0.03825f, 0.0147f, 0.0045f) + ((_e62 * vec3<f32>(0.7038f, 0.27048f, 0.0828f)) + (select(0f, select(0f, pow(_e73, 12.8f), (_e73 > 0f)), (_e62 > 0f)) * vec3<f32>(0.256777f, 0.137622f, 0.086014f)))), _e16, vec3(1f)), 1f);
}
