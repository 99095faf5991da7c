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
    vec2 _e52 = (vec2(1.0) / vec2(uvec2(textureSize(_group_1_binding_1_fs, 0).xy)));
    vec2 _e54 = vec2(_e52.x, 0.0);
    vec2 _e56 = vec2(0.0, _e52.y);
    vec4 _e60 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e54)));
    vec4 _e65 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e54)));
    vec4 _e70 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e56)));
    vec4 _e75 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e56)));
    vec3 _e81 = _e24.yzx;
    vec3 _e82 = _e45.zxy;
    vec3 _e83 = _e24.zxy;
    vec3 _e84 = _e45.yzx;
    vec3 _e87 = ((_e81 * _e82) - (_e83 * _e84));
    vec3 _e99 = ((_e24 + (((_e81 * _e87.zxy) - (_e83 * _e87.yzx)) * (_e60.x - _e65.x))) + (((_e84 * _e83) - (_e82 * _e81)) * ((_e70.x - _e75.x) * -(varying2_.w))));
    uvec3 _e103 = (floatBitsToUint(_e99) & uvec3(2139095040u));
    vec3 _e114 = (_e99 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e103.x, _e103.y), _e103.z))))));
    vec3 _e118 = (_e114 * inversesqrt(max(dot(_e114, _e114), 1.1754944e-38)));
    vec3 _e130 = -(varying0_);
    uvec3 _e134 = (floatBitsToUint(_e130) & uvec3(2139095040u));
    vec3 _e145 = (_e130 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e134.x, _e134.y), _e134.z))))));
    vec3 _e154 = (vec3(2.0, 2.0, 3.0) - varying0_);
    uvec3 _e158 = (floatBitsToUint(_e154) & uvec3(2139095040u));
    vec3 _e169 = (_e154 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e158.x, _e158.y), _e158.z))))));
    vec3 _e173 = (_e169 * inversesqrt(max(dot(_e169, _e169), 1.1754944e-38)));
    float _e175 = max(dot(_e118, _e173), 0.0);
    vec3 _e179 = (_e173 + (_e145 * inversesqrt(max(dot(_e145, _e145), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e175 * vec3(0.8, 0.55, 0.35)) + (((_e175 > 0.0) ? pow(max((dot(_e118, _e179) * inversesqrt(max(dot(_e179, _e179), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.5)))) + (max(dot(_e118, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.12, 0.0825, 0.0875))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

