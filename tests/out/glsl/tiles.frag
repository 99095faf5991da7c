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

uniform sampler2D _group_1_binding_2_fs;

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
    vec4 _e57 = texture(_group_1_binding_2_fs, vec2(varying3_));
    vec3 _e61 = vec3(1.0);
    vec3 _e63 = ((_e57.xyz * 2.0) - _e61);
    vec3 _e71 = (((_e45 * _e63.x) + ((((_e24.yzx * _e45.zxy) - (_e24.zxy * _e45.yzx)) * varying2_.w) * _e63.y)) + (_e24 * _e63.z));
    uvec3 _e75 = (floatBitsToUint(_e71) & uvec3(2139095040u));
    vec3 _e86 = (_e71 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e75.x, _e75.y), _e75.z))))));
    vec3 _e90 = (_e86 * inversesqrt(max(dot(_e86, _e86), 1.1754944e-38)));
    vec4 _e102 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e103 = _e102.xyz;
    vec3 _e109 = -(varying0_);
    uvec3 _e113 = (floatBitsToUint(_e109) & uvec3(2139095040u));
    vec3 _e124 = (_e109 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e113.x, _e113.y), _e113.z))))));
    vec3 _e134 = (vec3(2.0, 2.5, 3.0) - varying0_);
    uvec3 _e138 = (floatBitsToUint(_e134) & uvec3(2139095040u));
    float _e144 = uintBitsToFloat(max(max(_e138.x, _e138.y), _e138.z));
    vec3 _e149 = (_e134 * uintBitsToFloat((2130706432u - floatBitsToUint(_e144))));
    float _e150 = dot(_e149, _e149);
    float _e152 = inversesqrt(max(_e150, 1.1754944e-38));
    vec3 _e153 = (_e149 * _e152);
    float _e160 = max(dot(_e90, _e153), 0.0);
    vec3 _e162 = (_e153 + (_e124 * inversesqrt(max(dot(_e124, _e124), 1.1754944e-38))));
    vec4 _e190 = vec4(clamp(((((vec3(0.35) * _e103) * vec3(0.2)) + ((1.0 / (1.0 + (((_e150 * _e152) * _e144) * 0.02))) * ((_e160 * _e103) + (((_e160 > 0.0) ? pow(max((dot(_e90, _e162) * inversesqrt(max(dot(_e162, _e162), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.5, 0.5, 0.45))))) + (max(dot(_e90, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * (_e103 * vec3(0.25, 0.25, 0.3)))), vec3(0.0), _e61), _e102.w);
    _fs2p_location0 = vec4(((_e190.x <= 0.0031308) ? (_e190.x * 12.92) : ((pow(max(_e190.x, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e190.y <= 0.0031308) ? (_e190.y * 12.92) : ((pow(max(_e190.y, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e190.z <= 0.0031308) ? (_e190.z * 12.92) : ((pow(max(_e190.z, 0.0031308), 0.41666666) * 1.055) - 0.055)), _e190.w);
    return;
}

