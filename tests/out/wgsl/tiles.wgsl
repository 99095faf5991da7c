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
    let _e10 = max(max(_e5.x, _e5.y), _e5.z);
    let _e12 = (_e10 > 0f);
    let _e18 = vec3(0f);
    let _e19 = select(_e18, normalize((varying1_ / vec3(select(1f, _e10, _e12)))), _e12);
    let _e20 = varying2_.xyz;
    let _e21 = abs(_e20);
    let _e26 = max(max(_e21.x, _e21.y), _e21.z);
    let _e27 = (_e26 > 0f);
    let _e32 = select(_e18, normalize((_e20 / vec3(select(1f, _e26, _e27)))), _e27);
    let _e44 = textureSample(normal_map, texture_sampler, varying3_);
    let _e48 = vec3(1f);
    let _e50 = ((_e44.xyz * 2f) - _e48);
    let _e58 = (((_e32 * _e50.x) + ((((_e19.yzx * _e32.zxy) - (_e19.zxy * _e32.yzx)) * varying2_.w) * _e50.y)) + (_e19 * _e50.z));
    let _e59 = abs(_e58);
    let _e64 = max(max(_e59.x, _e59.y), _e59.z);
    let _e65 = (_e64 > 0f);
    let _e70 = select(_e18, normalize((_e58 / vec3(select(1f, _e64, _e65)))), _e65);
    let _e80 = textureSample(diffuse_map, texture_sampler, varying3_);
    let _e81 = _e80.xyz;
    let _e87 = -(varying0_);
    let _e88 = abs(_e87);
    let _e93 = max(max(_e88.x, _e88.y), _e88.z);
    let _e94 = (_e93 > 0f);
    let _e105 = (vec3<f32>(2f, 2.5f, 3f) - varying0_);
    let _e106 = abs(_e105);
    let _e111 = max(max(_e106.x, _e106.y), _e106.z);
    let _e112 = (_e111 > 0f);
    let _e115 = (_e105 / vec3(select(1f, _e111, _e112)));
    let _e116 = length(_e115);
    let _e119 = select(_e18, (_e115 / vec3(_e116)), _e112);
    let _e125 = max(dot(_e70, _e119), 0f);
    let _e127 = (_e119 + select(_e18, normalize((_e87 / vec3(select(1f, _e93, _e94)))), _e94));
    let _e134 = max(dot(_e70, (_e127 * inverseSqrt(max(dot(_e127, _e127), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e158 = vec4<f32>(clamp(((((vec3(0.35f) * _e81) * vec3(0.2f)) + ((1f / (1f + ((_e111 * _e116) * 0.02f))) * ((_e125 * _e81) + (select(0f, select(0f, pow(_e134, 40f), (_e134 > 0f)), (_e125 > 0f)) * vec3<f32>(0.5f, 0.5f, 0.45f))))) + (max(dot(_e70, vec3<f32>(-0.6666667f, -0.33333334f, 0.6666667f)), 0f) * (_e81 * vec3<f32>(0.25f, 0.25f, 0.3f)))), _e18, _e48), _e80.w);
    return vec4<f32>(select(((pow(max(_e158.x, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e158.x * 12.92f), (_e158.x <= 0.0031308f)), select(((pow(max(_e158.y, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e158.y * 12.92f), (_e158.y <= 0.0031308f)), select(((pow(max(_e158.z, 0.0031308f), 0.41666666f) * 1.055f) - 0.055f), (_e158.z * 12.92f), (_e158.z <= 0.0031308f)), _e158.w);
}
