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
    vec2 varying2_;
};
uniform sampler2D _group_1_binding_1_fs;

uniform sampler2D _group_1_binding_2_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec2 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec2 varying2_ = _vs2fs_location2;
    vec3 _e4 = abs(varying1_);
    vec3 _e16 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e4.x, _e4.y), _e4.z)) & 2139095040u))));
    vec3 _e21 = (_e16 * inversesqrt(max(dot(_e16, _e16), 1.1754944e-38)));
    vec4 _e34 = texture(_group_1_binding_1_fs, vec2(varying2_));
    vec3 _e35 = _e34.xyz;
    vec3 _e38 = (vec3(0.9) * _e35);
    vec4 _e41 = texture(_group_1_binding_2_fs, vec2(varying2_));
    vec3 _e46 = -(varying0_);
    vec3 _e47 = abs(_e46);
    vec3 _e59 = (_e46 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e47.x, _e47.y), _e47.z)) & 2139095040u))));
    vec3 _e69 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e70 = abs(_e69);
    float _e75 = max(max(_e70.x, _e70.y), _e70.z);
    vec3 _e82 = (_e69 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e75) & 2139095040u))));
    float _e83 = dot(_e82, _e82);
    float _e85 = inversesqrt(max(_e83, 1.1754944e-38));
    vec3 _e86 = (_e82 * _e85);
    float _e97 = max(dot(_e21, _e86), 0.0);
    vec3 _e99 = (_e86 + (_e59 * inversesqrt(max(dot(_e59, _e59), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((((vec3(0.3) * _e35) * vec3(0.2)) + ((1.0 / (1.0 + (((_e83 * _e85) * uintBitsToFloat((floatBitsToUint(_e75) & 2139095040u))) * 0.05))) * ((_e97 * _e38) + (((_e97 > 0.0) ? pow(max((dot(_e21, _e99) * inversesqrt(max(dot(_e99, _e99), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * _e41.xyz)))) + (max(dot(_e21, vec3(-0.6666667, 0.33333334, 0.6666667)), 0.0) * (_e38 * vec3(0.3, 0.3, 0.4)))), vec3(0.0), vec3(1.0)), _e34.w);
    return;
}

