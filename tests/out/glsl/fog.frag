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
    vec3 _e35 = -(varying0_);
    uvec3 _e39 = (floatBitsToUint(_e35) & uvec3(2139095040u));
    vec3 _e50 = (_e35 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e39.x, _e39.y), _e39.z))))));
    vec3 _e59 = (vec3(2.0, 2.0, 1.0) - varying0_);
    uvec3 _e63 = (floatBitsToUint(_e59) & uvec3(2139095040u));
    vec3 _e74 = (_e59 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e63.x, _e63.y), _e63.z))))));
    vec3 _e78 = (_e74 * inversesqrt(max(dot(_e74, _e74), 1.1754944e-38)));
    float _e80 = max(dot(_e22, _e78), 0.0);
    vec3 _e84 = (_e78 + (_e50 * inversesqrt(max(dot(_e50, _e50), 1.1754944e-38))));
    vec4 _e98 = vec4(clamp((vec3(0.04) + ((_e80 * vec3(0.8, 0.15, 0.1)) + (((_e80 > 0.0) ? pow(max((dot(_e22, _e84) * inversesqrt(max(dot(_e84, _e84), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.7)))), vec3(0.0), vec3(1.0)), 1.0);
    uvec3 _e102 = (floatBitsToUint(varying0_) & uvec3(2139095040u));
    float _e108 = uintBitsToFloat(max(max(_e102.x, _e102.y), _e102.z));
    vec3 _e113 = (varying0_ * uintBitsToFloat((2130706432u - floatBitsToUint(_e108))));
    float _e114 = dot(_e113, _e113);
    vec3 _e129 = vec3(0.55, 0.6, 0.7);
    _fs2p_location0 = vec4((_e129 + ((_e98.xyz - _e129) * clamp(((4.5 - min(((_e114 * inversesqrt(max(_e114, 1.1754944e-38))) * _e108), 3.4028235e38)) * 0.4), 0.0, 1.0))), _e98.w);
    return;
}

