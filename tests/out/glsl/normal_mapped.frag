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
    vec4 varying2_;
    vec2 varying3_;
};
uniform sampler2D _group_1_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec4 _vs2fs_location2;
smooth in vec2 _vs2fs_location3;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec4 varying2_ = _vs2fs_location2;
    vec2 varying3_ = _vs2fs_location3;
    uvec3 _e8 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e19 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e8.x, _e8.y), _e8.z))))));
    vec3 _e24 = (_e19 * inversesqrt(max(dot(_e19, _e19), 1.1754944e-38)));
    vec3 _e26 = varying2_.xyz;
    uvec3 _e30 = (floatBitsToUint(_e26) & uvec3(2139095040u));
    vec3 _e41 = (_e26 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e30.x, _e30.y), _e30.z))))));
    vec3 _e45 = (_e41 * inversesqrt(max(dot(_e41, _e41), 1.1754944e-38)));
    vec4 _e57 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e61 = vec3(1.0);
    vec3 _e63 = ((_e57.xyz * 2.0) - _e61);
    vec3 _e71 = (((_e45 * _e63.x) + ((((_e24.yzx * _e45.zxy) - (_e24.zxy * _e45.yzx)) * varying2_.w) * _e63.y)) + (_e24 * _e63.z));
    uvec3 _e75 = (floatBitsToUint(_e71) & uvec3(2139095040u));
    vec3 _e86 = (_e71 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e75.x, _e75.y), _e75.z))))));
    vec3 _e90 = (_e86 * inversesqrt(max(dot(_e86, _e86), 1.1754944e-38)));
    vec3 _e102 = -(varying0_);
    uvec3 _e106 = (floatBitsToUint(_e102) & uvec3(2139095040u));
    vec3 _e117 = (_e102 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e106.x, _e106.y), _e106.z))))));
    vec3 _e126 = (vec3(2.0, 2.0, 3.0) - varying0_);
    uvec3 _e130 = (floatBitsToUint(_e126) & uvec3(2139095040u));
    vec3 _e141 = (_e126 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e130.x, _e130.y), _e130.z))))));
    vec3 _e145 = (_e141 * inversesqrt(max(dot(_e141, _e141), 1.1754944e-38)));
    float _e147 = max(dot(_e90, _e145), 0.0);
    vec3 _e149 = (_e145 + (_e117 * inversesqrt(max(dot(_e117, _e117), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e147 * vec3(0.7, 0.7, 0.75)) + (((_e147 > 0.0) ? pow(max((dot(_e90, _e149) * inversesqrt(max(dot(_e149, _e149), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.6)))) + (max(dot(_e90, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.14, 0.14, 0.225))), vec3(0.0), _e61), 1.0);
    return;
}

