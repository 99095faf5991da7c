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
    let _e24 = (vec3<f32>(2.5f, 0.5625f, -2.4375f) - varying0_);
    let _e25 = abs(_e24);
    let _e30 = max(max(_e25.x, _e25.y), _e25.z);
    let _e31 = (_e30 > 0f);
    let _e44 = vec3<f32>(0.053125f, 0.053125f, 0.05f);
    let _e51 = (vec3<f32>(2.5f, 0.5625f, -1.8125f) - varying0_);
    let _e52 = abs(_e51);
    let _e57 = max(max(_e52.x, _e52.y), _e52.z);
    let _e58 = (_e57 > 0f);
    let _e72 = (vec3<f32>(2.5f, 0.5625f, -1.1875f) - varying0_);
    let _e73 = abs(_e72);
    let _e78 = max(max(_e73.x, _e73.y), _e73.z);
    let _e79 = (_e78 > 0f);
    let _e93 = (vec3<f32>(2.5f, 0.5625f, -0.5625f) - varying0_);
    let _e94 = abs(_e93);
    let _e99 = max(max(_e94.x, _e94.y), _e94.z);
    let _e100 = (_e99 > 0f);
    let _e114 = (vec3<f32>(2.5f, 1.1875f, -2.4375f) - varying0_);
    let _e115 = abs(_e114);
    let _e120 = max(max(_e115.x, _e115.y), _e115.z);
    let _e121 = (_e120 > 0f);
    let _e135 = (vec3<f32>(2.5f, 1.1875f, -1.8125f) - varying0_);
    let _e136 = abs(_e135);
    let _e141 = max(max(_e136.x, _e136.y), _e136.z);
    let _e142 = (_e141 > 0f);
    let _e156 = (vec3<f32>(2.5f, 1.1875f, -1.1875f) - varying0_);
    let _e157 = abs(_e156);
    let _e162 = max(max(_e157.x, _e157.y), _e157.z);
    let _e163 = (_e162 > 0f);
    let _e177 = (vec3<f32>(2.5f, 1.1875f, -0.5625f) - varying0_);
    let _e178 = abs(_e177);
    let _e183 = max(max(_e178.x, _e178.y), _e178.z);
    let _e184 = (_e183 > 0f);
    let _e198 = (vec3<f32>(2.5f, 1.8125f, -2.4375f) - varying0_);
    let _e199 = abs(_e198);
    let _e204 = max(max(_e199.x, _e199.y), _e199.z);
    let _e205 = (_e204 > 0f);
    let _e219 = (vec3<f32>(2.5f, 1.8125f, -1.8125f) - varying0_);
    let _e220 = abs(_e219);
    let _e225 = max(max(_e220.x, _e220.y), _e220.z);
    let _e226 = (_e225 > 0f);
    let _e240 = (vec3<f32>(2.5f, 1.8125f, -1.1875f) - varying0_);
    let _e241 = abs(_e240);
    let _e246 = max(max(_e241.x, _e241.y), _e241.z);
    let _e247 = (_e246 > 0f);
    let _e261 = (vec3<f32>(2.5f, 1.8125f, -0.5625f) - varying0_);
    let _e262 = abs(_e261);
    let _e267 = max(max(_e262.x, _e262.y), _e262.z);
    let _e268 = (_e267 > 0f);
    let _e282 = (vec3<f32>(2.5f, 2.4375f, -2.4375f) - varying0_);
    let _e283 = abs(_e282);
    let _e288 = max(max(_e283.x, _e283.y), _e283.z);
    let _e289 = (_e288 > 0f);
    let _e303 = (vec3<f32>(2.5f, 2.4375f, -1.8125f) - varying0_);
    let _e304 = abs(_e303);
    let _e309 = max(max(_e304.x, _e304.y), _e304.z);
    let _e310 = (_e309 > 0f);
    let _e324 = (vec3<f32>(2.5f, 2.4375f, -1.1875f) - varying0_);
    let _e325 = abs(_e324);
    let _e330 = max(max(_e325.x, _e325.y), _e325.z);
    let _e331 = (_e330 > 0f);
    let _e345 = (vec3<f32>(2.5f, 2.4375f, -0.5625f) - varying0_);
    let _e346 = abs(_e345);
    let _e351 = max(max(_e346.x, _e346.y), _e346.z);
    let _e352 = (_e351 > 0f);
    return vec4<f32>(clamp(((((((((((((((((vec3(0.005f) + (max(dot(_e17, select(_e16, normalize((_e24 / vec3(select(1f, _e30, _e31)))), _e31)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e51 / vec3(select(1f, _e57, _e58)))), _e58)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e72 / vec3(select(1f, _e78, _e79)))), _e79)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e93 / vec3(select(1f, _e99, _e100)))), _e100)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e114 / vec3(select(1f, _e120, _e121)))), _e121)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e135 / vec3(select(1f, _e141, _e142)))), _e142)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e156 / vec3(select(1f, _e162, _e163)))), _e163)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e177 / vec3(select(1f, _e183, _e184)))), _e184)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e198 / vec3(select(1f, _e204, _e205)))), _e205)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e219 / vec3(select(1f, _e225, _e226)))), _e226)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e240 / vec3(select(1f, _e246, _e247)))), _e247)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e261 / vec3(select(1f, _e267, _e268)))), _e268)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e282 / vec3(select(1f, _e288, _e289)))), _e289)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e303 / vec3(select(1f, _e309, _e310)))), _e310)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e324 / vec3(select(1f, _e330, _e331)))), _e331)), 0f) * _e44)) + (max(dot(_e17, select(_e16, normalize((_e345 / vec3(select(1f, _e351, _e352)))), _e352)), 0f) * _e44)), _e16, vec3(1f)), 1f);
}
