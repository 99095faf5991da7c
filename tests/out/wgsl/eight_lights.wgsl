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
    let _e52 = max(dot(_e14, (_e45 * inverseSqrt(max(dot(_e45, _e45), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e64 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e66 = max(dot(_e14, _e64), 0f);
    let _e76 = (_e64 + _e33);
    let _e82 = max(dot(_e14, (_e76 * inverseSqrt(max(dot(_e76, _e76), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e96 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e97 = abs(_e96);
    let _e102 = max(max(_e97.x, _e97.y), _e97.z);
    let _e103 = (_e102 > 0f);
    let _e106 = (_e96 / vec3(select(1f, _e102, _e103)));
    let _e107 = length(_e106);
    let _e110 = select(_e17, (_e106 / vec3(_e107)), _e103);
    let _e116 = max(dot(_e14, _e110), 0f);
    let _e126 = (_e110 + _e33);
    let _e132 = max(dot(_e14, (_e126 * inverseSqrt(max(dot(_e126, _e126), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e148 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e149 = abs(_e148);
    let _e154 = max(max(_e149.x, _e149.y), _e149.z);
    let _e155 = (_e154 > 0f);
    let _e158 = (_e148 / vec3(select(1f, _e154, _e155)));
    let _e159 = length(_e158);
    let _e162 = select(_e17, (_e158 / vec3(_e159)), _e155);
    let _e163 = (_e154 * _e159);
    let _e173 = max(dot(_e14, _e162), 0f);
    let _e184 = (_e162 + _e33);
    let _e190 = max(dot(_e14, (_e184 * inverseSqrt(max(dot(_e184, _e184), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e205 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e206 = abs(_e205);
    let _e211 = max(max(_e206.x, _e206.y), _e206.z);
    let _e212 = (_e211 > 0f);
    let _e215 = (_e205 / vec3(select(1f, _e211, _e212)));
    let _e216 = length(_e215);
    let _e219 = select(_e17, (_e215 / vec3(_e216)), _e212);
    let _e230 = dot(_e219, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e238 = max(dot(_e14, _e219), 0f);
    let _e248 = (_e219 + _e33);
    let _e254 = max(dot(_e14, (_e248 * inverseSqrt(max(dot(_e248, _e248), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e268 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e269 = abs(_e268);
    let _e274 = max(max(_e269.x, _e269.y), _e269.z);
    let _e275 = (_e274 > 0f);
    let _e280 = select(_e17, normalize((_e268 / vec3(select(1f, _e274, _e275)))), _e275);
    let _e294 = max(dot(_e14, _e280), 0f);
    let _e305 = (_e280 + _e33);
    let _e311 = max(dot(_e14, (_e305 * inverseSqrt(max(dot(_e305, _e305), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e325 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e326 = abs(_e325);
    let _e331 = max(max(_e326.x, _e326.y), _e326.z);
    let _e332 = (_e331 > 0f);
    let _e335 = (_e325 / vec3(select(1f, _e331, _e332)));
    let _e336 = length(_e335);
    let _e339 = select(_e17, (_e335 / vec3(_e336)), _e332);
    let _e340 = (_e331 * _e336);
    let _e351 = max(dot(_e14, _e339), 0f);
    let _e361 = (_e339 + _e33);
    let _e367 = max(dot(_e14, (_e361 * inverseSqrt(max(dot(_e361, _e361), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e39 * vec3(0.28f)) + (select(0f, select(0f, pow(_e52, 24f), (_e52 > 0f)), (_e39 > 0f)) * vec3(0.3f)))) + ((_e66 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, select(0f, pow(_e82, 24f), (_e82 > 0f)), (_e66 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + ((_e102 * _e107) * 0.25f))) * ((_e116 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, select(0f, pow(_e132, 24f), (_e132 > 0f)), (_e116 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e163 * (0.1f * _e163)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e173 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, select(0f, pow(_e190, 24f), (_e190 > 0f)), (_e173 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + ((_e211 * _e216) * 0.05f))) * select(0f, select(0f, pow(_e230, 4f), (_e230 > 0f)), (_e230 >= 0.70710677f))) * ((_e238 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, select(0f, pow(_e254, 24f), (_e254 > 0f)), (_e238 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, select(0f, pow(_e280.x, 32f), (_e280.x > 0f)), (_e280.x >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e294 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, select(0f, pow(_e311, 24f), (_e311 > 0f)), (_e294 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e340 * (0.05f * _e340)))) * select(0f, 1f, (-(_e339.y) >= 0f))) * ((_e351 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, select(0f, pow(_e367, 24f), (_e367 > 0f)), (_e351 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), _e17, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
