#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
    vec3 varying1_;
};
smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    uvec3 _e6 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e6.x, _e6.y), _e6.z))))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e29 = vec3(1.0);
    vec3 _e35 = -(varying0_);
    uvec3 _e39 = (floatBitsToUint(_e35) & uvec3(2139095040u));
    vec3 _e50 = (_e35 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e39.x, _e39.y), _e39.z))))));
    vec3 _e54 = (_e50 * inversesqrt(max(dot(_e50, _e50), 1.1754944e-38)));
    vec3 _e60 = (vec3(1.0, 2.0, 3.0) - varying0_);
    uvec3 _e64 = (floatBitsToUint(_e60) & uvec3(2139095040u));
    float _e70 = uintBitsToFloat(max(max(_e64.x, _e64.y), _e64.z));
    vec3 _e75 = (_e60 * uintBitsToFloat((2130706432u - floatBitsToUint(_e70))));
    float _e76 = dot(_e75, _e75);
    float _e78 = inversesqrt(max(_e76, 1.1754944e-38));
    vec3 _e79 = (_e75 * _e78);
    float _e86 = max(dot(_e22, _e79), 0.0);
    vec3 _e88 = (_e79 + _e54);
    vec3 _e105 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e107 = max(dot(_e22, _e105), 0.0);
    vec3 _e115 = (_e105 + _e54);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + (((_e76 * _e78) * _e70) * 0.05))) * ((_e86 * vec3(0.2, 0.5, 0.3)) + (((_e86 > 0.0) ? pow(max((dot(_e22, _e88) * inversesqrt(max(dot(_e88, _e88), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * _e29)))) + ((_e107 * vec3(0.04, 0.1, 0.09)) + (((_e107 > 0.0) ? pow(max((dot(_e22, _e115) * inversesqrt(max(dot(_e115, _e115), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * vec3(0.3)))), vec3(0.0), _e29), 1.0);
    return;
}

