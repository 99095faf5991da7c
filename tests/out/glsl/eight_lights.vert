#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
};
layout(std140) uniform Transforms_block_0Vertex { Transforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec4 _vs2fs_location0;

void main() {
    vec3 position = _p2vs_location0;
    vec3 normal = _p2vs_location1;
    mat4x4 _e4 = _group_0_binding_0_vs.model_view;
    mat4x4 _e6 = _group_0_binding_0_vs.projection;
    mat3x3 _e8 = _group_0_binding_0_vs.normal_matrix;
    vec4 _e11 = (_e4 * vec4(position, 1.0));
    vec4 _e12 = (_e6 * _e11);
    vec3 _e13 = _e11.xyz;
    vec3 _e14 = (_e8 * normal);
    vec3 _e21 = -(_e13);
    uvec3 _e25 = (floatBitsToUint(_e21) & uvec3(2139095040u));
    vec3 _e36 = (_e21 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e25.x, _e25.y), _e25.z))))));
    vec3 _e41 = (_e36 * inversesqrt(max(dot(_e36, _e36), 1.1754944e-38)));
    vec3 _e45 = vec3(0.24913643, 0.49827287, 0.8304548);
    float _e47 = max(dot(_e14, _e45), 0.0);
    vec3 _e53 = (_e45 + _e41);
    vec3 _e69 = vec3(-0.9805807, 0.0, 0.19611613);
    float _e71 = max(dot(_e14, _e69), 0.0);
    vec3 _e81 = (_e69 + _e41);
    vec3 _e99 = (vec3(2.0, 1.0, 2.0) - _e13);
    uvec3 _e103 = (floatBitsToUint(_e99) & uvec3(2139095040u));
    float _e109 = uintBitsToFloat(max(max(_e103.x, _e103.y), _e103.z));
    vec3 _e114 = (_e99 * uintBitsToFloat((2130706432u - floatBitsToUint(_e109))));
    float _e115 = dot(_e114, _e114);
    float _e117 = inversesqrt(max(_e115, 1.1754944e-38));
    vec3 _e118 = (_e114 * _e117);
    float _e125 = max(dot(_e14, _e118), 0.0);
    vec3 _e135 = (_e118 + _e41);
    vec3 _e155 = (vec3(-2.0, -1.0, 3.0) - _e13);
    uvec3 _e159 = (floatBitsToUint(_e155) & uvec3(2139095040u));
    float _e165 = uintBitsToFloat(max(max(_e159.x, _e159.y), _e159.z));
    vec3 _e170 = (_e155 * uintBitsToFloat((2130706432u - floatBitsToUint(_e165))));
    float _e171 = dot(_e170, _e170);
    float _e173 = inversesqrt(max(_e171, 1.1754944e-38));
    vec3 _e174 = (_e170 * _e173);
    float _e176 = ((_e171 * _e173) * _e165);
    float _e186 = max(dot(_e14, _e174), 0.0);
    vec3 _e197 = (_e174 + _e41);
    vec3 _e216 = (vec3(0.0, 4.0, 1.0) - _e13);
    uvec3 _e220 = (floatBitsToUint(_e216) & uvec3(2139095040u));
    float _e226 = uintBitsToFloat(max(max(_e220.x, _e220.y), _e220.z));
    vec3 _e231 = (_e216 * uintBitsToFloat((2130706432u - floatBitsToUint(_e226))));
    float _e232 = dot(_e231, _e231);
    float _e234 = inversesqrt(max(_e232, 1.1754944e-38));
    vec3 _e235 = (_e231 * _e234);
    float _e247 = dot(_e235, vec3(-0.0, 0.9701425, 0.24253562));
    float _e254 = max(dot(_e14, _e235), 0.0);
    vec3 _e264 = (_e235 + _e41);
    vec3 _e282 = (vec3(3.0, 0.0, 0.0) - _e13);
    uvec3 _e286 = (floatBitsToUint(_e282) & uvec3(2139095040u));
    vec3 _e297 = (_e282 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e286.x, _e286.y), _e286.z))))));
    vec3 _e301 = (_e297 * inversesqrt(max(dot(_e297, _e297), 1.1754944e-38)));
    float _e314 = max(dot(_e14, _e301), 0.0);
    vec3 _e325 = (_e301 + _e41);
    vec3 _e343 = (vec3(0.0, -3.0, 1.0) - _e13);
    uvec3 _e347 = (floatBitsToUint(_e343) & uvec3(2139095040u));
    float _e353 = uintBitsToFloat(max(max(_e347.x, _e347.y), _e347.z));
    vec3 _e358 = (_e343 * uintBitsToFloat((2130706432u - floatBitsToUint(_e353))));
    float _e359 = dot(_e358, _e358);
    float _e361 = inversesqrt(max(_e359, 1.1754944e-38));
    vec3 _e362 = (_e358 * _e361);
    float _e364 = ((_e359 * _e361) * _e353);
    float _e375 = max(dot(_e14, _e362), 0.0);
    vec3 _e385 = (_e362 + _e41);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((((((((vec3(0.04) + ((_e47 * vec3(0.28)) + (((_e47 > 0.0) ? pow(max((dot(_e14, _e53) * inversesqrt(max(dot(_e53, _e53), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.3)))) + ((_e71 * vec3(0.35, 0.0, 0.0)) + (((_e71 > 0.0) ? pow(max((dot(_e14, _e81) * inversesqrt(max(dot(_e81, _e81), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.18, 0.0, 0.0)))) + ((1.0 / (1.0 + (((_e115 * _e117) * _e109) * 0.25))) * ((_e125 * vec3(0.0, 0.42, 0.0)) + (((_e125 > 0.0) ? pow(max((dot(_e14, _e135) * inversesqrt(max(dot(_e135, _e135), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.3, 0.0))))) + ((1.0 / (0.5 + (_e176 * (0.1 * _e176)))) * ((vec3(0.0, 0.0, 0.02) + (_e186 * vec3(0.0, 0.0, 0.56))) + (((_e186 > 0.0) ? pow(max((dot(_e14, _e197) * inversesqrt(max(dot(_e197, _e197), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.12, 0.12, 0.48))))) + (((1.0 / (1.0 + (((_e232 * _e234) * _e226) * 0.05))) * ((_e247 >= 0.70710677) ? pow(max(_e247, 0.70710677), 4.0) : 0.0)) * ((_e254 * vec3(0.63, 0.49, 0.28)) + (((_e254 > 0.0) ? pow(max((dot(_e14, _e264) * inversesqrt(max(dot(_e264, _e264), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.54, 0.48, 0.36))))) + (((_e301.x >= 0.9659258) ? pow(max(_e301.x, 0.9659258), 32.0) : 0.0) * ((vec3(0.0, 0.01, 0.01) + (_e314 * vec3(0.0, 0.49, 0.49))) + (((_e314 > 0.0) ? pow(max((dot(_e14, _e325) * inversesqrt(max(dot(_e325, _e325), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.6, 0.6))))) + (((1.0 / (1.0 + (_e364 * (0.05 * _e364)))) * ((-(_e362.y) >= 0.0) ? 1.0 : 0.0)) * ((_e375 * vec3(0.28, 0.0, 0.28)) + (((_e375 > 0.0) ? pow(max((dot(_e14, _e385) * inversesqrt(max(dot(_e385, _e385), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.24, 0.0, 0.24))))) + vec3(0.02)), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

