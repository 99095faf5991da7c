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
    vec3 _e22 = abs(_e21);
    vec3 _e34 = (_e21 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e22.x, _e22.y), _e22.z)) & 2139095040u))));
    vec3 _e39 = (_e34 * inversesqrt(max(dot(_e34, _e34), 1.1754944e-38)));
    vec3 _e43 = vec3(0.24913643, 0.49827287, 0.8304548);
    float _e45 = max(dot(_e14, _e43), 0.0);
    vec3 _e51 = (_e43 + _e39);
    vec3 _e67 = vec3(-0.9805807, 0.0, 0.19611613);
    float _e69 = max(dot(_e14, _e67), 0.0);
    vec3 _e79 = (_e67 + _e39);
    vec3 _e97 = (vec3(2.0, 1.0, 2.0) - _e13);
    vec3 _e98 = abs(_e97);
    float _e103 = max(max(_e98.x, _e98.y), _e98.z);
    vec3 _e110 = (_e97 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e103) & 2139095040u))));
    float _e111 = dot(_e110, _e110);
    float _e113 = inversesqrt(max(_e111, 1.1754944e-38));
    vec3 _e114 = (_e110 * _e113);
    float _e125 = max(dot(_e14, _e114), 0.0);
    vec3 _e135 = (_e114 + _e39);
    vec3 _e155 = (vec3(-2.0, -1.0, 3.0) - _e13);
    vec3 _e156 = abs(_e155);
    float _e161 = max(max(_e156.x, _e156.y), _e156.z);
    vec3 _e168 = (_e155 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e161) & 2139095040u))));
    float _e169 = dot(_e168, _e168);
    float _e171 = inversesqrt(max(_e169, 1.1754944e-38));
    vec3 _e172 = (_e168 * _e171);
    float _e178 = ((_e169 * _e171) * uintBitsToFloat((floatBitsToUint(_e161) & 2139095040u)));
    float _e188 = max(dot(_e14, _e172), 0.0);
    vec3 _e199 = (_e172 + _e39);
    vec3 _e218 = (vec3(0.0, 4.0, 1.0) - _e13);
    vec3 _e219 = abs(_e218);
    float _e224 = max(max(_e219.x, _e219.y), _e219.z);
    vec3 _e231 = (_e218 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e224) & 2139095040u))));
    float _e232 = dot(_e231, _e231);
    float _e234 = inversesqrt(max(_e232, 1.1754944e-38));
    vec3 _e235 = (_e231 * _e234);
    float _e251 = dot(_e235, vec3(-0.0, 0.9701425, 0.24253562));
    float _e258 = max(dot(_e14, _e235), 0.0);
    vec3 _e268 = (_e235 + _e39);
    vec3 _e286 = (vec3(3.0, 0.0, 0.0) - _e13);
    vec3 _e287 = abs(_e286);
    vec3 _e299 = (_e286 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e287.x, _e287.y), _e287.z)) & 2139095040u))));
    vec3 _e303 = (_e299 * inversesqrt(max(dot(_e299, _e299), 1.1754944e-38)));
    float _e316 = max(dot(_e14, _e303), 0.0);
    vec3 _e327 = (_e303 + _e39);
    vec3 _e345 = (vec3(0.0, -3.0, 1.0) - _e13);
    vec3 _e346 = abs(_e345);
    float _e351 = max(max(_e346.x, _e346.y), _e346.z);
    vec3 _e358 = (_e345 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e351) & 2139095040u))));
    float _e359 = dot(_e358, _e358);
    float _e361 = inversesqrt(max(_e359, 1.1754944e-38));
    vec3 _e362 = (_e358 * _e361);
    float _e368 = ((_e359 * _e361) * uintBitsToFloat((floatBitsToUint(_e351) & 2139095040u)));
    float _e379 = max(dot(_e14, _e362), 0.0);
    vec3 _e389 = (_e362 + _e39);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((((((((vec3(0.04) + ((_e45 * vec3(0.28)) + (((_e45 > 0.0) ? pow(max((dot(_e14, _e51) * inversesqrt(max(dot(_e51, _e51), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.3)))) + ((_e69 * vec3(0.35, 0.0, 0.0)) + (((_e69 > 0.0) ? pow(max((dot(_e14, _e79) * inversesqrt(max(dot(_e79, _e79), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.18, 0.0, 0.0)))) + ((1.0 / (1.0 + (((_e111 * _e113) * uintBitsToFloat((floatBitsToUint(_e103) & 2139095040u))) * 0.25))) * ((_e125 * vec3(0.0, 0.42, 0.0)) + (((_e125 > 0.0) ? pow(max((dot(_e14, _e135) * inversesqrt(max(dot(_e135, _e135), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.3, 0.0))))) + ((1.0 / (0.5 + (_e178 * (0.1 * _e178)))) * ((vec3(0.0, 0.0, 0.02) + (_e188 * vec3(0.0, 0.0, 0.56))) + (((_e188 > 0.0) ? pow(max((dot(_e14, _e199) * inversesqrt(max(dot(_e199, _e199), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.12, 0.12, 0.48))))) + (((1.0 / (1.0 + (((_e232 * _e234) * uintBitsToFloat((floatBitsToUint(_e224) & 2139095040u))) * 0.05))) * ((_e251 >= 0.70710677) ? pow(max(_e251, 0.70710677), 4.0) : 0.0)) * ((_e258 * vec3(0.63, 0.49, 0.28)) + (((_e258 > 0.0) ? pow(max((dot(_e14, _e268) * inversesqrt(max(dot(_e268, _e268), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.54, 0.48, 0.36))))) + (((_e303.x >= 0.9659258) ? pow(max(_e303.x, 0.9659258), 32.0) : 0.0) * ((vec3(0.0, 0.01, 0.01) + (_e316 * vec3(0.0, 0.49, 0.49))) + (((_e316 > 0.0) ? pow(max((dot(_e14, _e327) * inversesqrt(max(dot(_e327, _e327), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.6, 0.6))))) + (((1.0 / (1.0 + (_e368 * (0.05 * _e368)))) * ((-(_e362.y) >= 0.0) ? 1.0 : 0.0)) * ((_e379 * vec3(0.28, 0.0, 0.28)) + (((_e379 > 0.0) ? pow(max((dot(_e14, _e389) * inversesqrt(max(dot(_e389, _e389), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.24, 0.0, 0.24))))) + vec3(0.02)), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

