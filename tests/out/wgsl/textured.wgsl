struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
    @location(2) varying2_: vec2<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;
@group(1) @binding(0) 
var texture_sampler: sampler;
@group(1) @binding(1) 
var diffuse_map: texture_2d<f32>;
@group(1) @binding(2) 
var specular_map: texture_2d<f32>;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) texcoord: vec2<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal), texcoord);
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>, @location(2) varying2_: vec2<f32>) -> @location(0) vec4<f32> {
    let _e4 = abs(varying1_);
    let _e9 = max(max(_e4.x, _e4.y), _e4.z);
    let _e11 = (_e9 > 0f);
    let _e17 = vec3(0f);
    let _e18 = select(_e17, normalize((varying1_ / vec3(select(1f, _e9, _e11)))), _e11);
    let _e28 = textureSample(diffuse_map, texture_sampler, varying2_);
    let _e29 = _e28.xyz;
    let _e32 = (vec3(0.9f) * _e29);
    let _e35 = textureSample(specular_map, texture_sampler, varying2_);
    let _e40 = -(varying0_);
    let _e41 = abs(_e40);
    let _e46 = max(max(_e41.x, _e41.y), _e41.z);
    let _e47 = (_e46 > 0f);
    let _e58 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e59 = abs(_e58);
    let _e64 = max(max(_e59.x, _e59.y), _e59.z);
    let _e65 = (_e64 > 0f);
    let _e68 = (_e58 / vec3(select(1f, _e64, _e65)));
    let _e69 = length(_e68);
    let _e72 = select(_e17, (_e68 / vec3(_e69)), _e65);
    let _e78 = max(dot(_e18, _e72), 0f);
    let _e80 = (_e72 + select(_e17, normalize((_e40 / vec3(select(1f, _e46, _e47)))), _e47));
    let _e87 = max(dot(_e18, (_e80 * inverseSqrt(max(dot(_e80, _e80), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((((vec3(0.3f) * _e29) * vec3(0.2f)) + ((1f / (1f + ((_e64 * _e69) * 0.05f))) * ((_e78 * _e32) + (select(0f, select(0f, pow(_e87, 32f), (_e87 > 0f)), (_e78 > 0f)) * _e35.xyz)))) + (max(dot(_e18, vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f)), 0f) * (_e32 * vec3<f32>(0.3f, 0.3f, 0.4f)))), _e17, vec3(1f)), _e28.w);
}
