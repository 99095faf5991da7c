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
    vec2 _e48 = (vec2(1.0) / vec2(uvec2(textureSize(_group_1_binding_1_fs, 0).xy)));
    vec2 _e50 = vec2(_e48.x, 0.0);
    vec2 _e52 = vec2(0.0, _e48.y);
    vec4 _e56 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e50)));
    vec4 _e61 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e50)));
    vec4 _e66 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e52)));
    vec4 _e71 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e52)));
    vec3 _e77 = _e22.yzx;
    vec3 _e78 = _e41.zxy;
    vec3 _e79 = _e22.zxy;
    vec3 _e80 = _e41.yzx;
    vec3 _e83 = ((_e77 * _e78) - (_e79 * _e80));
    vec3 _e95 = ((_e22 + (((_e77 * _e83.zxy) - (_e79 * _e83.yzx)) * (_e56.x - _e61.x))) + (((_e80 * _e79) - (_e78 * _e77)) * ((_e66.x - _e71.x) * -(varying2_.w))));
    vec3 _e96 = abs(_e95);
    vec3 _e108 = (_e95 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e96.x, _e96.y), _e96.z)) & 2139095040u))));
    vec3 _e112 = (_e108 * inversesqrt(max(dot(_e108, _e108), 1.1754944e-38)));
    vec3 _e124 = -(varying0_);
    vec3 _e125 = abs(_e124);
    vec3 _e137 = (_e124 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e125.x, _e125.y), _e125.z)) & 2139095040u))));
    vec3 _e146 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e147 = abs(_e146);
    vec3 _e159 = (_e146 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e147.x, _e147.y), _e147.z)) & 2139095040u))));
    vec3 _e163 = (_e159 * inversesqrt(max(dot(_e159, _e159), 1.1754944e-38)));
    float _e165 = max(dot(_e112, _e163), 0.0);
    vec3 _e169 = (_e163 + (_e137 * inversesqrt(max(dot(_e137, _e137), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e165 * vec3(0.8, 0.55, 0.35)) + (((_e165 > 0.0) ? pow(max((dot(_e112, _e169) * inversesqrt(max(dot(_e169, _e169), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.5)))) + (max(dot(_e112, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.12, 0.0825, 0.0875))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

