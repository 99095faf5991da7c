enable f16;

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
    let _e20 = vec3<f16>(select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10));
    let _e24 = -(varying0_);
    let _e25 = abs(_e24);
    let _e30 = max(max(_e25.x, _e25.y), _e25.z);
    let _e31 = (_e30 > 0f);
    let _e37 = vec3<f16>(select(_e16, normalize((_e24 / vec3(select(1f, _e30, _e31)))), _e31));
    let _e43 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e44 = abs(_e43);
    let _e49 = max(max(_e44.x, _e44.y), _e44.z);
    let _e50 = (_e49 > 0f);
    let _e53 = (_e43 / vec3(select(1f, _e49, _e50)));
    let _e54 = length(_e53);
    let _e62 = vec3<f16>(select(_e16, (_e53 / vec3(_e54)), _e50));
    let _e67 = dot(_e62, vec3<f16>(-0h, 0.70703125h, 0.70703125h));
    let _e78 = max(dot(_e20, _e62), 0h);
    let _e87 = (_e62 + _e37);
    let _e94 = max(dot(_e20, (_e87 * inverseSqrt(max(dot(_e87, _e87), 0.000061035156h)))), 0h);
    let _e109 = vec3<f16>(-0.6665039h, 0.33325195h, 0.6665039h);
    let _e111 = max(dot(_e20, _e109), 0h);
    let _e120 = (_e109 + _e37);
    let _e126 = max(dot(_e20, (_e120 * inverseSqrt(max(dot(_e120, _e120), 0.000061035156h)))), 0h);
    return vec4<f32>(clamp(((vec3(0.01f) + (((1f / (1f + ((_e49 * _e54) * 0.1f))) * f32(select(0h, select(0h, pow(_e67, 8h), (_e67 > 0h)), (_e67 >= 0.7661133h)))) * ((f32(_e78) * vec3<f32>(0.6f, 0.4275f, 0.24f)) + (f32(select(0h, select(0h, pow(_e94, 48h), (_e94 > 0h)), (_e78 > 0h))) * vec3(0.9f))))) + ((f32(_e111) * vec3<f32>(0.12f, 0.09f, 0.09f)) + (f32(select(0h, select(0h, pow(_e126, 48h), (_e126 > 0h)), (_e111 > 0h))) * vec3(0.27f)))), _e16, vec3(1f)), 1f);
}
