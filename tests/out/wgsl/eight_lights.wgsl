struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    let _e13 = _e11.xyz;
    let _e14 = (_e8 * normal);
    let _e16 = vec3(0f);
    let _e21 = -(_e13);
    let _e22 = abs(_e21);
    let _e27 = max(max(_e22.x, _e22.y), _e22.z);
    let _e28 = (_e27 > 0f);
    let _e33 = select(_e16, normalize((_e21 / vec3(select(1f, _e27, _e28)))), _e28);
    let _e37 = vec3<f32>(0.24913643f, 0.49827287f, 0.8304548f);
    let _e39 = max(dot(_e14, _e37), 0f);
    let _e45 = (_e37 + _e33);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e52 = (_e51 > 0f);
    let _e59 = max(dot(_e14, select(_e16, normalize((_e45 / vec3(select(1f, _e51, _e52)))), _e52)), 0f);
    let _e71 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e73 = max(dot(_e14, _e71), 0f);
    let _e83 = (_e71 + _e33);
    let _e84 = abs(_e83);
    let _e89 = max(max(_e84.x, _e84.y), _e84.z);
    let _e90 = (_e89 > 0f);
    let _e97 = max(dot(_e14, select(_e16, normalize((_e83 / vec3(select(1f, _e89, _e90)))), _e90)), 0f);
    let _e110 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e111 = abs(_e110);
    let _e116 = max(max(_e111.x, _e111.y), _e111.z);
    let _e117 = (_e116 > 0f);
    let _e120 = (_e110 / vec3(select(1f, _e116, _e117)));
    let _e121 = length(_e120);
    let _e124 = select(_e16, (_e120 / vec3(_e121)), _e117);
    let _e131 = max(dot(_e14, _e124), 0f);
    let _e141 = (_e124 + _e33);
    let _e142 = abs(_e141);
    let _e147 = max(max(_e142.x, _e142.y), _e142.z);
    let _e148 = (_e147 > 0f);
    let _e155 = max(dot(_e14, select(_e16, normalize((_e141 / vec3(select(1f, _e147, _e148)))), _e148)), 0f);
    let _e169 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e170 = abs(_e169);
    let _e175 = max(max(_e170.x, _e170.y), _e170.z);
    let _e176 = (_e175 > 0f);
    let _e179 = (_e169 / vec3(select(1f, _e175, _e176)));
    let _e180 = length(_e179);
    let _e183 = select(_e16, (_e179 / vec3(_e180)), _e176);
    let _e184 = (_e175 * _e180);
    let _e196 = max(dot(_e14, _e183), 0f);
    let _e207 = (_e183 + _e33);
    let _e208 = abs(_e207);
    let _e213 = max(max(_e208.x, _e208.y), _e208.z);
    let _e214 = (_e213 > 0f);
    let _e221 = max(dot(_e14, select(_e16, normalize((_e207 / vec3(select(1f, _e213, _e214)))), _e214)), 0f);
    let _e235 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e236 = abs(_e235);
    let _e241 = max(max(_e236.x, _e236.y), _e236.z);
    let _e242 = (_e241 > 0f);
    let _e245 = (_e235 / vec3(select(1f, _e241, _e242)));
    let _e246 = length(_e245);
    let _e249 = select(_e16, (_e245 / vec3(_e246)), _e242);
    let _e259 = dot(_e249, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e269 = max(dot(_e14, _e249), 0f);
    let _e279 = (_e249 + _e33);
    let _e280 = abs(_e279);
    let _e285 = max(max(_e280.x, _e280.y), _e280.z);
    let _e286 = (_e285 > 0f);
    let _e293 = max(dot(_e14, select(_e16, normalize((_e279 / vec3(select(1f, _e285, _e286)))), _e286)), 0f);
    let _e307 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e308 = abs(_e307);
    let _e313 = max(max(_e308.x, _e308.y), _e308.z);
    let _e314 = (_e313 > 0f);
    let _e319 = select(_e16, normalize((_e307 / vec3(select(1f, _e313, _e314)))), _e314);
    let _e324 = dot(_e319, vec3<f32>(1f, -0f, -0f));
    let _e337 = max(dot(_e14, _e319), 0f);
    let _e348 = (_e319 + _e33);
    let _e349 = abs(_e348);
    let _e354 = max(max(_e349.x, _e349.y), _e349.z);
    let _e355 = (_e354 > 0f);
    let _e362 = max(dot(_e14, select(_e16, normalize((_e348 / vec3(select(1f, _e354, _e355)))), _e355)), 0f);
    let _e376 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e377 = abs(_e376);
    let _e382 = max(max(_e377.x, _e377.y), _e377.z);
    let _e383 = (_e382 > 0f);
    let _e386 = (_e376 / vec3(select(1f, _e382, _e383)));
    let _e387 = length(_e386);
    let _e390 = select(_e16, (_e386 / vec3(_e387)), _e383);
    let _e391 = (_e382 * _e387);
    let _e405 = max(dot(_e14, _e390), 0f);
    let _e415 = (_e390 + _e33);
    let _e416 = abs(_e415);
    let _e421 = max(max(_e416.x, _e416.y), _e416.z);
    let _e422 = (_e421 > 0f);
    let _e429 = max(dot(_e14, select(_e16, normalize((_e415 / vec3(select(1f, _e421, _e422)))), _e422)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e39 * vec3(0.28f)) + (select(0f, select(0f, pow(_e59, 24f), (_e59 > 0f)), (_e39 > 0f)) * vec3(0.3f)))) + ((_e73 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, select(0f, pow(_e97, 24f), (_e97 > 0f)), (_e73 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + ((_e116 * _e121) * 0.25f))) * ((_e131 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, select(0f, pow(_e155, 24f), (_e155 > 0f)), (_e131 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e184 * (0.1f * _e184)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e196 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, select(0f, pow(_e221, 24f), (_e221 > 0f)), (_e196 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + ((_e241 * _e246) * 0.05f))) * select(0f, select(0f, pow(_e259, 4f), (_e259 > 0f)), (_e259 >= 0.70710677f))) * ((_e269 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, select(0f, pow(_e293, 24f), (_e293 > 0f)), (_e269 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, select(0f, pow(_e324, 32f), (_e324 > 0f)), (_e324 >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e337 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, select(0f, pow(_e362, 24f), (_e362 > 0f)), (_e337 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e391 * (0.05f * _e391)))) * select(0f, 1f, (dot(_e390, vec3<f32>(-0f, -1f, -0f)) >= 0f))) * ((_e405 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, select(0f, pow(_e429, 24f), (_e429 > 0f)), (_e405 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), _e16, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
