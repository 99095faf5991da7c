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
    let _e93 = abs(_e92);
    let _e98 = max(max(_e93.x, _e93.y), _e93.z);
    let _e99 = (_e98 > 0f);
    let _e106 = max(dot(_e17, select(_e16, normalize((_e92 / vec3(select(1f, _e98, _e99)))), _e99)), 0f);
    let _e117 = transforms.lights_1_position;
    let _e118 = _e117.xyz;
    let _e120 = (_e117.w == 0f);
    let _e124 = ((_e118 / vec3(select(_e117.w, 1f, _e120))) - varying0_);
    let _e125 = abs(_e124);
    let _e130 = max(max(_e125.x, _e125.y), _e125.z);
    let _e131 = (_e130 > 0f);
    let _e134 = (_e124 / vec3(select(1f, _e130, _e131)));
    let _e135 = length(_e134);
    let _e143 = abs(_e118);
    let _e148 = max(max(_e143.x, _e143.y), _e143.z);
    let _e149 = (_e148 > 0f);
    let _e155 = select(select(_e16, (_e134 / vec3(_e135)), _e131), select(_e16, normalize((_e118 / vec3(select(1f, _e148, _e149)))), _e149), _e120);
    let _e158 = max(dot(_e17, _e155), 0f);
    let _e160 = transforms.lights_1_diffuse;
    let _e168 = (_e155 + _e37);
    let _e169 = abs(_e168);
    let _e174 = max(max(_e169.x, _e169.y), _e169.z);
    let _e175 = (_e174 > 0f);
    let _e182 = max(dot(_e17, select(_e16, normalize((_e168 / vec3(select(1f, _e174, _e175)))), _e175)), 0f);
    return vec4<f32>(clamp(((vec3(0.04f) + (select((1f / (1f + ((_e54 * _e59) * 0.05f))), 1f, _e44) * ((_e82 * (_e21 * _e84.xyz)) + (select(0f, select(0f, pow(_e106, 40f), (_e106 > 0f)), (_e82 > 0f)) * vec3<f32>(0.8f, 0.64f, 0.48f))))) + (select((1f / (1f + ((_e130 * _e135) * 0.05f))), 1f, _e120) * ((_e158 * (_e21 * _e160.xyz)) + (select(0f, select(0f, pow(_e182, 40f), (_e182 > 0f)), (_e158 > 0f)) * vec3<f32>(0.48f, 0.56f, 0.8f))))), _e16, vec3(1f)), 1f);
}
