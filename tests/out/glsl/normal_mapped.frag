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
    vec3 _e5 = abs(varying1_);
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e5.x, _e5.y), _e5.z)) & 2139095040u))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e24 = varying2_.xyz;
    vec3 _e25 = abs(_e24);
    vec3 _e37 = (_e24 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e25.x, _e25.y), _e25.z)) & 2139095040u))));
    vec3 _e41 = (_e37 * inversesqrt(max(dot(_e37, _e37), 1.1754944e-38)));
    vec4 _e53 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e57 = vec3(1.0);
    vec3 _e59 = ((_e53.xyz * 2.0) - _e57);
    vec3 _e67 = (((_e41 * _e59.x) + ((((_e22.yzx * _e41.zxy) - (_e22.zxy * _e41.yzx)) * varying2_.w) * _e59.y)) + (_e22 * _e59.z));
    vec3 _e68 = abs(_e67);
    vec3 _e80 = (_e67 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e68.x, _e68.y), _e68.z)) & 2139095040u))));
    vec3 _e84 = (_e80 * inversesqrt(max(dot(_e80, _e80), 1.1754944e-38)));
    vec3 _e96 = -(varying0_);
    vec3 _e97 = abs(_e96);
    vec3 _e109 = (_e96 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e97.x, _e97.y), _e97.z)) & 2139095040u))));
    vec3 _e118 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e119 = abs(_e118);
    vec3 _e131 = (_e118 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e119.x, _e119.y), _e119.z)) & 2139095040u))));
    vec3 _e135 = (_e131 * inversesqrt(max(dot(_e131, _e131), 1.1754944e-38)));
    float _e137 = max(dot(_e84, _e135), 0.0);
    vec3 _e139 = (_e135 + (_e109 * inversesqrt(max(dot(_e109, _e109), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e137 * vec3(0.7, 0.7, 0.75)) + (((_e137 > 0.0) ? pow(max((dot(_e84, _e139) * inversesqrt(max(dot(_e139, _e139), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.6)))) + (max(dot(_e84, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.14, 0.14, 0.225))), vec3(0.0), _e57), 1.0);
    return;
}

