struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
    @location(2) varying2_: vec4<f32>,
    @location(3) varying3_: vec2<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;
@group(1) @binding(0) 
var texture_sampler: sampler;
@group(1) @binding(1) 
var diffuse_map: texture_2d<f32>;
@group(1) @binding(2) 
var normal_map: texture_2d<f32>;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) texcoord: vec2<f32>, @location(3) tangent: vec4<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal), vec4<f32>((_e4 * vec4<f32>(tangent.xyz, 0f)).xyz, tangent.w), texcoord);
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>, @location(2) varying2_: vec4<f32>, @location(3) varying3_: vec2<f32>) -> @location(0) vec4<f32> {
    let _e5 = abs(varying1_);
    let _e14 = (varying1_ * (1f / max(max(max(_e5.x, _e5.y), _e5.z), 0.000000000000000000000000000000000000011754944f)));
    let _e18 = (_e14 * inverseSqrt(max(dot(_e14, _e14), 0.000000000000000000000000000000000000011754944f)));
    let _e20 = varying2_.xyz;
    let _e21 = abs(_e20);
    let _e29 = (_e20 * (1f / max(max(max(_e21.x, _e21.y), _e21.z), 0.000000000000000000000000000000000000011754944f)));
    let _e33 = (_e29 * inverseSqrt(max(dot(_e29, _e29), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = textureSample(normal_map, texture_sampler, varying3_);
    let _e49 = vec3(1f);
    let _e51 = ((_e45.xyz * 2f) - _e49);
    let _e59 = (((_e33 * _e51.x) + ((((_e18.yzx * _e33.zxy) - (_e18.zxy * _e33.yzx)) * varying2_.w) * _e51.y)) + (_e18 * _e51.z));
    let _e60 = abs(_e59);
    let _e68 = (_e59 * (1f / max(max(max(_e60.x, _e60.y), _e60.z), 0.000000000000000000000000000000000000011754944f)));
    let _e72 = (_e68 * inverseSqrt(max(dot(_e68, _e68), 0.000000000000000000000000000000000000011754944f)));
    let _e84 = textureSample(diffuse_map, texture_sampler, varying3_);
    let _e85 = _e84.xyz;
    let _e91 = -(varying0_);
    let _e92 = abs(_e91);
    let _e100 = (_e91 * (1f / max(max(max(_e92.x, _e92.y), _e92.z), 0.000000000000000000000000000000000000011754944f)));
    let _e110 = (vec3<f32>(2f, 2.5f, 3f) - varying0_);
    let _e111 = abs(_e110);
    let _e116 = max(max(_e111.x, _e111.y), _e111.z);
    let _e119 = (_e110 * (1f / max(_e116, 0.000000000000000000000000000000000000011754944f)));
    let _e120 = dot(_e119, _e119);
    let _e122 = inverseSqrt(max(_e120, 0.000000000000000000000000000000000000011754944f));
    let _e123 = (_e119 * _e122);
    let _e130 = max(dot(_e72, _e123), 0f);
    let _e132 = (_e123 + (_e100 * inverseSqrt(max(dot(_e100, _e100), 0.000000000000000000000000000000000000011754944f))));
    let _e160 = vec4<f32>(clamp(((((vec3(0.35f) * _e85) * vec3(0.2f)) + ((1f / (1f + ((_e116 * (_e120 * _e122)) * 0.02f))) * ((_e130 * _e85) + (select(0f, pow(max((dot(_e72, _e132) * inverseSqrt(max(dot(_e132, _e132), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e130 > 0f)) * vec3<f32>(0.5f, 0.5f, 0.45f))))) + (max(dot(_e72, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * (_e85 * vec3<f32>(0.25f, 0.25f, 0.3f)))), vec3(0f), _e49), _e84.w);
    return vec4<f32>(select(((pow(max(_e160.x, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e160.x * 12.92f), (_e160.x <= 0.0031308f)), select(((pow(max(_e160.y, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e160.y * 12.92f), (_e160.y <= 0.0031308f)), select(((pow(max(_e160.z, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e160.z * 12.92f), (_e160.z <= 0.0031308f)), _e160.w);
}
