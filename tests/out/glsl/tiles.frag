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
    vec3 _e5 = abs(varying1_);
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e5.x, _e5.y), _e5.z)) & 2139095040u))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e24 = varying2_.xyz;
    vec3 _e25 = abs(_e24);
    vec3 _e37 = (_e24 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e25.x, _e25.y), _e25.z)) & 2139095040u))));
    vec3 _e41 = (_e37 * inversesqrt(max(dot(_e37, _e37), 1.1754944e-38)));
    vec4 _e53 = texture(_group_1_binding_2_fs, vec2(varying3_));
    vec3 _e57 = vec3(1.0);
    vec3 _e59 = ((_e53.xyz * 2.0) - _e57);
    vec3 _e67 = (((_e41 * _e59.x) + ((((_e22.yzx * _e41.zxy) - (_e22.zxy * _e41.yzx)) * varying2_.w) * _e59.y)) + (_e22 * _e59.z));
    vec3 _e68 = abs(_e67);
    vec3 _e80 = (_e67 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e68.x, _e68.y), _e68.z)) & 2139095040u))));
    vec3 _e84 = (_e80 * inversesqrt(max(dot(_e80, _e80), 1.1754944e-38)));
    vec4 _e96 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e97 = _e96.xyz;
    vec3 _e103 = -(varying0_);
    vec3 _e104 = abs(_e103);
    vec3 _e116 = (_e103 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e104.x, _e104.y), _e104.z)) & 2139095040u))));
    vec3 _e126 = (vec3(2.0, 2.5, 3.0) - varying0_);
    vec3 _e127 = abs(_e126);
    float _e132 = max(max(_e127.x, _e127.y), _e127.z);
    vec3 _e139 = (_e126 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e132) & 2139095040u))));
    float _e140 = dot(_e139, _e139);
    float _e142 = inversesqrt(max(_e140, 1.1754944e-38));
    vec3 _e143 = (_e139 * _e142);
    float _e154 = max(dot(_e84, _e143), 0.0);
    vec3 _e156 = (_e143 + (_e116 * inversesqrt(max(dot(_e116, _e116), 1.1754944e-38))));
    vec4 _e184 = vec4(clamp(((((vec3(0.35) * _e97) * vec3(0.2)) + ((1.0 / (1.0 + (((_e140 * _e142) * uintBitsToFloat((floatBitsToUint(_e132) & 2139095040u))) * 0.02))) * ((_e154 * _e97) + (((_e154 > 0.0) ? pow(max((dot(_e84, _e156) * inversesqrt(max(dot(_e156, _e156), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.5, 0.5, 0.45))))) + (max(dot(_e84, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * (_e97 * vec3(0.25, 0.25, 0.3)))), vec3(0.0), _e57), _e96.w);
    _fs2p_location0 = vec4(((_e184.x <= 0.0031308) ? (_e184.x * 12.92) : ((pow(max(_e184.x, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e184.y <= 0.0031308) ? (_e184.y * 12.92) : ((pow(max(_e184.y, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e184.z <= 0.0031308) ? (_e184.z * 12.92) : ((pow(max(_e184.z, 0.0031308), 0.41666666) * 1.055) - 0.055)), _e184.w);
    return;
}

