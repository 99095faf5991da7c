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
    let _e25 = (bitcast<vec3<u32>>(_e21) & vec3(2139095040u));
    let _e36 = (_e21 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e25.x, _e25.y), _e25.z))))));
    let _e41 = (_e36 * inverseSqrt(max(dot(_e36, _e36), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = vec3<f32>(0.24913643f, 0.49827287f, 0.8304548f);
    let _e47 = max(dot(_e14, _e45), 0f);
    let _e53 = (_e45 + _e41);
    let _e69 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e71 = max(dot(_e14, _e69), 0f);
    let _e81 = (_e69 + _e41);
    let _e99 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e103 = (bitcast<vec3<u32>>(_e99) & vec3(2139095040u));
    let _e109 = bitcast<f32>(max(max(_e103.x, _e103.y), _e103.z));
    let _e114 = (_e99 * bitcast<f32>((2130706432u - bitcast<u32>(_e109))));
    let _e115 = dot(_e114, _e114);
    let _e117 = inverseSqrt(max(_e115, 0.000000000000000000000000000000000000011754944f));
    let _e118 = (_e114 * _e117);
    let _e125 = max(dot(_e14, _e118), 0f);
    let _e135 = (_e118 + _e41);
    let _e155 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e159 = (bitcast<vec3<u32>>(_e155) & vec3(2139095040u));
    let _e165 = bitcast<f32>(max(max(_e159.x, _e159.y), _e159.z));
    let _e170 = (_e155 * bitcast<f32>((2130706432u - bitcast<u32>(_e165))));
    let _e171 = dot(_e170, _e170);
    let _e173 = inverseSqrt(max(_e171, 0.000000000000000000000000000000000000011754944f));
    let _e174 = (_e170 * _e173);
    let _e176 = ((_e171 * _e173) * _e165);
    let _e186 = max(dot(_e14, _e174), 0f);
    let _e197 = (_e174 + _e41);
    let _e216 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e220 = (bitcast<vec3<u32>>(_e216) & vec3(2139095040u));
    let _e226 = bitcast<f32>(max(max(_e220.x, _e220.y), _e220.z));
    let _e231 = (_e216 * bitcast<f32>((2130706432u - bitcast<u32>(_e226))));
    let _e232 = dot(_e231, _e231);
    let _e234 = inverseSqrt(max(_e232, 0.000000000000000000000000000000000000011754944f));
    let _e235 = (_e231 * _e234);
    let _e247 = dot(_e235, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e254 = max(dot(_e14, _e235), 0f);
    let _e264 = (_e235 + _e41);
    let _e282 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e286 = (bitcast<vec3<u32>>(_e282) & vec3(2139095040u));
    let _e297 = (_e282 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e286.x, _e286.y), _e286.z))))));
    let _e301 = (_e297 * inverseSqrt(max(dot(_e297, _e297), 0.000000000000000000000000000000000000011754944f)));
    let _e314 = max(dot(_e14, _e301), 0f);
    let _e325 = (_e301 + _e41);
    let _e343 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e347 = (bitcast<vec3<u32>>(_e343) & vec3(2139095040u));
    let _e353 = bitcast<f32>(max(max(_e347.x, _e347.y), _e347.z));
    let _e358 = (_e343 * bitcast<f32>((2130706432u - bitcast<u32>(_e353))));
    let _e359 = dot(_e358, _e358);
    let _e361 = inverseSqrt(max(_e359, 0.000000000000000000000000000000000000011754944f));
    let _e362 = (_e358 * _e361);
    let _e364 = ((_e359 * _e361) * _e353);
    let _e375 = max(dot(_e14, _e362), 0f);
    let _e385 = (_e362 + _e41);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e47 * vec3(0.28f)) + (select(0f, pow(max((dot(_e14, _e53) * inverseSqrt(max(dot(_e53, _e53), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e47 > 0f)) * vec3(0.3f)))) + ((_e71 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, pow(max((dot(_e14, _e81) * inverseSqrt(max(dot(_e81, _e81), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e71 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + (((_e115 * _e117) * _e109) * 0.25f))) * ((_e125 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, pow(max((dot(_e14, _e135) * inverseSqrt(max(dot(_e135, _e135), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e125 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e176 * (0.1f * _e176)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e186 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, pow(max((dot(_e14, _e197) * inverseSqrt(max(dot(_e197, _e197), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e186 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + (((_e232 * _e234) * _e226) * 0.05f))) * select(0f, pow(max(_e247, 0.70710677f), 4f), (_e247 >= 0.70710677f))) * ((_e254 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e264) * inverseSqrt(max(dot(_e264, _e264), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e254 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, pow(max(_e301.x, 0.9659258f), 32f), (_e301.x >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e314 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, pow(max((dot(_e14, _e325) * inverseSqrt(max(dot(_e325, _e325), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e314 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e364 * (0.05f * _e364)))) * select(0f, 1f, (-(_e362.y) >= 0f))) * ((_e375 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e385) * inverseSqrt(max(dot(_e385, _e385), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e375 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
