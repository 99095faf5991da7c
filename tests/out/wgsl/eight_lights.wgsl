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
    let _e17 = vec3(0f);
    let _e21 = -(_e13);
    let _e22 = abs(_e21);
    let _e27 = max(max(_e22.x, _e22.y), _e22.z);
    let _e28 = (_e27 > 0f);
    let _e33 = select(_e17, normalize((_e21 / vec3(select(1f, _e27, _e28)))), _e28);
    let _e37 = vec3<f32>(0.24913643f, 0.49827287f, 0.8304548f);
    let _e39 = max(dot(_e14, _e37), 0f);
    let _e45 = (_e37 + _e33);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e52 = (_e51 > 0f);
    let _e59 = max(dot(_e14, select(_e17, normalize((_e45 / vec3(select(1f, _e51, _e52)))), _e52)), 0f);
    let _e71 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e73 = max(dot(_e14, _e71), 0f);
    let _e83 = (_e71 + _e33);
    let _e84 = abs(_e83);
    let _e89 = max(max(_e84.x, _e84.y), _e84.z);
    let _e90 = (_e89 > 0f);
    let _e97 = max(dot(_e14, select(_e17, normalize((_e83 / vec3(select(1f, _e89, _e90)))), _e90)), 0f);
    let _e111 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e112 = abs(_e111);
    let _e117 = max(max(_e112.x, _e112.y), _e112.z);
    let _e118 = (_e117 > 0f);
    let _e121 = (_e111 / vec3(select(1f, _e117, _e118)));
    let _e122 = length(_e121);
    let _e125 = select(_e17, (_e121 / vec3(_e122)), _e118);
    let _e131 = max(dot(_e14, _e125), 0f);
    let _e141 = (_e125 + _e33);
    let _e142 = abs(_e141);
    let _e147 = max(max(_e142.x, _e142.y), _e142.z);
    let _e148 = (_e147 > 0f);
    let _e155 = max(dot(_e14, select(_e17, normalize((_e141 / vec3(select(1f, _e147, _e148)))), _e148)), 0f);
    let _e171 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e172 = abs(_e171);
    let _e177 = max(max(_e172.x, _e172.y), _e172.z);
    let _e178 = (_e177 > 0f);
    let _e181 = (_e171 / vec3(select(1f, _e177, _e178)));
    let _e182 = length(_e181);
    let _e185 = select(_e17, (_e181 / vec3(_e182)), _e178);
    let _e186 = (_e177 * _e182);
    let _e196 = max(dot(_e14, _e185), 0f);
    let _e207 = (_e185 + _e33);
    let _e208 = abs(_e207);
    let _e213 = max(max(_e208.x, _e208.y), _e208.z);
    let _e214 = (_e213 > 0f);
    let _e221 = max(dot(_e14, select(_e17, normalize((_e207 / vec3(select(1f, _e213, _e214)))), _e214)), 0f);
    let _e236 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e237 = abs(_e236);
    let _e242 = max(max(_e237.x, _e237.y), _e237.z);
    let _e243 = (_e242 > 0f);
    let _e246 = (_e236 / vec3(select(1f, _e242, _e243)));
    let _e247 = length(_e246);
    let _e250 = select(_e17, (_e246 / vec3(_e247)), _e243);
    let _e261 = dot(_e250, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e269 = max(dot(_e14, _e250), 0f);
    let _e279 = (_e250 + _e33);
    let _e280 = abs(_e279);
    let _e285 = max(max(_e280.x, _e280.y), _e280.z);
    let _e286 = (_e285 > 0f);
    let _e293 = max(dot(_e14, select(_e17, normalize((_e279 / vec3(select(1f, _e285, _e286)))), _e286)), 0f);
    let _e307 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e308 = abs(_e307);
    let _e313 = max(max(_e308.x, _e308.y), _e308.z);
    let _e314 = (_e313 > 0f);
    let _e319 = select(_e17, normalize((_e307 / vec3(select(1f, _e313, _e314)))), _e314);
    let _e333 = max(dot(_e14, _e319), 0f);
    let _e344 = (_e319 + _e33);
    let _e345 = abs(_e344);
    let _e350 = max(max(_e345.x, _e345.y), _e345.z);
    let _e351 = (_e350 > 0f);
    let _e358 = max(dot(_e14, select(_e17, normalize((_e344 / vec3(select(1f, _e350, _e351)))), _e351)), 0f);
    let _e372 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e373 = abs(_e372);
    let _e378 = max(max(_e373.x, _e373.y), _e373.z);
    let _e379 = (_e378 > 0f);
    let _e382 = (_e372 / vec3(select(1f, _e378, _e379)));
    let _e383 = length(_e382);
    let _e386 = select(_e17, (_e382 / vec3(_e383)), _e379);
    let _e387 = (_e378 * _e383);
    let _e398 = max(dot(_e14, _e386), 0f);
    let _e408 = (_e386 + _e33);
    let _e409 = abs(_e408);
    let _e414 = max(max(_e409.x, _e409.y), _e409.z);
    let _e415 = (_e414 > 0f);
    let _e422 = max(dot(_e14, select(_e17, normalize((_e408 / vec3(select(1f, _e414, _e415)))), _e415)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e39 * vec3(0.28f)) + (select(0f, select(0f, pow(_e59, 24f), (_e59 > 0f)), (_e39 > 0f)) * vec3(0.3f)))) + ((_e73 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, select(0f, pow(_e97, 24f), (_e97 > 0f)), (_e73 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + ((_e117 * _e122) * 0.25f))) * ((_e131 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, select(0f, pow(_e155, 24f), (_e155 > 0f)), (_e131 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e186 * (0.1f * _e186)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e196 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, select(0f, pow(_e221, 24f), (_e221 > 0f)), (_e196 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + ((_e242 * _e247) * 0.05f))) * select(0f, select(0f, pow(_e261, 4f), (_e261 > 0f)), (_e261 >= 0.70710677f))) * ((_e269 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, select(0f, pow(_e293, 24f), (_e293 > 0f)), (_e269 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, select(0f, pow(_e319.x, 32f), (_e319.x > 0f)), (_e319.x >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e333 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, select(0f, pow(_e358, 24f), (_e358 > 0f)), (_e333 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e387 * (0.05f * _e387)))) * select(0f, 1f, (-(_e386.y) >= 0f))) * ((_e398 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, select(0f, pow(_e422, 24f), (_e422 > 0f)), (_e398 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), _e17, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
