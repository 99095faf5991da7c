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
    let _e21 = -(_e13);
    let _e22 = abs(_e21);
    let _e34 = (_e21 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e22.x, _e22.y), _e22.z)) & 2139095040u))));
    let _e39 = (_e34 * inverseSqrt(max(dot(_e34, _e34), 0.000000000000000000000000000000000000011754944f)));
    let _e43 = vec3<f32>(0.24913643f, 0.49827287f, 0.8304548f);
    let _e45 = max(dot(_e14, _e43), 0f);
    let _e51 = (_e43 + _e39);
    let _e67 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e69 = max(dot(_e14, _e67), 0f);
    let _e79 = (_e67 + _e39);
    let _e97 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e98 = abs(_e97);
    let _e103 = max(max(_e98.x, _e98.y), _e98.z);
    let _e110 = (_e97 * bitcast<f32>((2130706432u - (bitcast<u32>(_e103) & 2139095040u))));
    let _e111 = dot(_e110, _e110);
    let _e113 = inverseSqrt(max(_e111, 0.000000000000000000000000000000000000011754944f));
    let _e114 = (_e110 * _e113);
    let _e125 = max(dot(_e14, _e114), 0f);
    let _e135 = (_e114 + _e39);
    let _e155 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e156 = abs(_e155);
    let _e161 = max(max(_e156.x, _e156.y), _e156.z);
    let _e168 = (_e155 * bitcast<f32>((2130706432u - (bitcast<u32>(_e161) & 2139095040u))));
    let _e169 = dot(_e168, _e168);
    let _e171 = inverseSqrt(max(_e169, 0.000000000000000000000000000000000000011754944f));
    let _e172 = (_e168 * _e171);
    let _e178 = ((_e169 * _e171) * bitcast<f32>((bitcast<u32>(_e161) & 2139095040u)));
    let _e188 = max(dot(_e14, _e172), 0f);
    let _e199 = (_e172 + _e39);
    let _e218 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e219 = abs(_e218);
    let _e224 = max(max(_e219.x, _e219.y), _e219.z);
    let _e231 = (_e218 * bitcast<f32>((2130706432u - (bitcast<u32>(_e224) & 2139095040u))));
    let _e232 = dot(_e231, _e231);
    let _e234 = inverseSqrt(max(_e232, 0.000000000000000000000000000000000000011754944f));
    let _e235 = (_e231 * _e234);
    let _e251 = dot(_e235, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e258 = max(dot(_e14, _e235), 0f);
    let _e268 = (_e235 + _e39);
    let _e286 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e287 = abs(_e286);
    let _e299 = (_e286 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e287.x, _e287.y), _e287.z)) & 2139095040u))));
    let _e303 = (_e299 * inverseSqrt(max(dot(_e299, _e299), 0.000000000000000000000000000000000000011754944f)));
    let _e316 = max(dot(_e14, _e303), 0f);
    let _e327 = (_e303 + _e39);
    let _e345 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e346 = abs(_e345);
    let _e351 = max(max(_e346.x, _e346.y), _e346.z);
    let _e358 = (_e345 * bitcast<f32>((2130706432u - (bitcast<u32>(_e351) & 2139095040u))));
    let _e359 = dot(_e358, _e358);
    let _e361 = inverseSqrt(max(_e359, 0.000000000000000000000000000000000000011754944f));
    let _e362 = (_e358 * _e361);
    let _e368 = ((_e359 * _e361) * bitcast<f32>((bitcast<u32>(_e351) & 2139095040u)));
    let _e379 = max(dot(_e14, _e362), 0f);
    let _e389 = (_e362 + _e39);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e45 * vec3(0.28f)) + (select(0f, pow(max((dot(_e14, _e51) * inverseSqrt(max(dot(_e51, _e51), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e45 > 0f)) * vec3(0.3f)))) + ((_e69 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, pow(max((dot(_e14, _e79) * inverseSqrt(max(dot(_e79, _e79), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e69 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + (((_e111 * _e113) * bitcast<f32>((bitcast<u32>(_e103) & 2139095040u))) * 0.25f))) * ((_e125 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, pow(max((dot(_e14, _e135) * inverseSqrt(max(dot(_e135, _e135), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e125 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e178 * (0.1f * _e178)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e188 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, pow(max((dot(_e14, _e199) * inverseSqrt(max(dot(_e199, _e199), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e188 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + (((_e232 * _e234) * bitcast<f32>((bitcast<u32>(_e224) & 2139095040u))) * 0.05f))) * select(0f, pow(max(_e251, 0.70710677f), 4f), (_e251 >= 0.70710677f))) * ((_e258 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e268) * inverseSqrt(max(dot(_e268, _e268), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e258 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, pow(max(_e303.x, 0.9659258f), 32f), (_e303.x >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e316 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, pow(max((dot(_e14, _e327) * inverseSqrt(max(dot(_e327, _e327), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e316 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e368 * (0.05f * _e368)))) * select(0f, 1f, (-(_e362.y) >= 0f))) * ((_e379 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e389) * inverseSqrt(max(dot(_e389, _e389), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e379 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
