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
    let _e12 = (varying1_ * (1f / max(max(max(_e3.x, _e3.y), _e3.z), 0.000000000000000000000000000000000000011754944f)));
    let _e21 = vec3<f16>((_e12 * inverseSqrt(max(dot(_e12, _e12), 0.000000000000000000000000000000000000011754944f))));
    let _e25 = -(varying0_);
    let _e26 = abs(_e25);
    let _e34 = (_e25 * (1f / max(max(max(_e26.x, _e26.y), _e26.z), 0.000000000000000000000000000000000000011754944f)));
    let _e39 = vec3<f16>((_e34 * inverseSqrt(max(dot(_e34, _e34), 0.000000000000000000000000000000000000011754944f))));
    let _e45 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e54 = (_e45 * (1f / max(_e51, 0.000000000000000000000000000000000000011754944f)));
    let _e55 = dot(_e54, _e54);
    let _e57 = inverseSqrt(max(_e55, 0.000000000000000000000000000000000000011754944f));
    let _e64 = vec3<f16>((_e54 * _e57));
    let _e69 = dot(_e64, vec3<f16>(-0h, 0.70703125h, 0.70703125h));
    let _e80 = max(dot(_e21, _e64), 0h);
    let _e89 = (_e64 + _e39);
    let _e96 = max((dot(_e21, _e89) * inverseSqrt(max(dot(_e89, _e89), 0.000061035156h))), 0h);
    let _e111 = vec3<f16>(-0.6665039h, 0.33325195h, 0.6665039h);
    let _e113 = max(dot(_e21, _e111), 0h);
    let _e122 = (_e111 + _e39);
    let _e128 = max((dot(_e21, _e122) * inverseSqrt(max(dot(_e122, _e122), 0.000061035156h))), 0h);
    return vec4<f32>(clamp(((vec3(0.01f) + (((1f / (1f + ((_e51 * (_e55 * _e57)) * 0.1f))) * f32(select(0h, select(0h, pow(_e69, 8h), (_e69 > 0h)), (_e69 >= 0.7661133h)))) * ((f32(_e80) * vec3<f32>(0.6f, 0.4275f, 0.24f)) + (f32(select(0h, select(0h, pow(_e96, 48h), (_e96 > 0h)), (_e80 > 0h))) * vec3(0.9f))))) + ((f32(_e113) * vec3<f32>(0.12f, 0.09f, 0.09f)) + (f32(select(0h, select(0h, pow(_e128, 48h), (_e128 > 0h)), (_e113 > 0h))) * vec3(0.27f)))), vec3(0f), vec3(1f)), 1f);
}
