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
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e21 = vec3<f32>(0.6f, 0.6f, 0.65f);
    let _e25 = -(varying0_);
    let _e26 = abs(_e25);
    let _e31 = max(max(_e26.x, _e26.y), _e26.z);
    let _e32 = (_e31 > 0f);
    let _e37 = select(_e16, normalize((_e25 / vec3(select(1f, _e31, _e32)))), _e32);
    let _e40 = transforms.lights_0_position;
    let _e42 = _e40.xyz;
    let _e44 = (_e40.w == 0f);
    let _e48 = ((_e42 / vec3(select(_e40.w, 1f, _e44))) - varying0_);
    let _e49 = abs(_e48);
    let _e54 = max(max(_e49.x, _e49.y), _e49.z);
    let _e55 = (_e54 > 0f);
    let _e58 = (_e48 / vec3(select(1f, _e54, _e55)));
    let _e59 = length(_e58);
    let _e67 = abs(_e42);
    let _e72 = max(max(_e67.x, _e67.y), _e67.z);
    let _e73 = (_e72 > 0f);
    let _e79 = select(select(_e16, (_e58 / vec3(_e59)), _e55), select(_e16, normalize((_e42 / vec3(select(1f, _e72, _e73)))), _e73), _e44);
    let _e82 = max(dot(_e17, _e79), 0f);
    let _e84 = transforms.lights_0_diffuse;
    let _e92 = (_e79 + _e37);
    let _e99 = max(dot(_e17, (_e92 * inverseSqrt(max(dot(_e92, _e92), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e110 = transforms.lights_1_position;
    let _e111 = _e110.xyz;
    let _e113 = (_e110.w == 0f);
    let _e117 = ((_e111 / vec3(select(_e110.w, 1f, _e113))) - varying0_);
    let _e118 = abs(_e117);
    let _e123 = max(max(_e118.x, _e118.y), _e118.z);
    let _e124 = (_e123 > 0f);
    let _e127 = (_e117 / vec3(select(1f, _e123, _e124)));
    let _e128 = length(_e127);
    let _e136 = abs(_e111);
    let _e141 = max(max(_e136.x, _e136.y), _e136.z);
    let _e142 = (_e141 > 0f);
    let _e148 = select(select(_e16, (_e127 / vec3(_e128)), _e124), select(_e16, normalize((_e111 / vec3(select(1f, _e141, _e142)))), _e142), _e113);
    let _e151 = max(dot(_e17, _e148), 0f);
    let _e153 = transforms.lights_1_diffuse;
    let _e161 = (_e148 + _e37);
    let _e167 = max(dot(_e17, (_e161 * inverseSqrt(max(dot(_e161, _e161), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((vec3(0.04f) + (select((1f / (1f + ((_e54 * _e59) * 0.05f))), 1f, _e44) * ((_e82 * (_e21 * _e84.xyz)) + (select(0f, select(0f, pow(_e99, 40f), (_e99 > 0f)), (_e82 > 0f)) * vec3<f32>(0.8f, 0.64f, 0.48f))))) + (select((1f / (1f + ((_e123 * _e128) * 0.05f))), 1f, _e113) * ((_e151 * (_e21 * _e153.xyz)) + (select(0f, select(0f, pow(_e167, 40f), (_e167 > 0f)), (_e151 > 0f)) * vec3<f32>(0.48f, 0.56f, 0.8f))))), _e16, vec3(1f)), 1f);
}
