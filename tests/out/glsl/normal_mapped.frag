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
    float _e10 = max(max(_e5.x, _e5.y), _e5.z);
    bool _e12 = (_e10 > 0.0);
    vec3 _e18 = vec3(0.0);
    vec3 _e19 = (_e12 ? normalize((varying1_ / vec3((_e12 ? _e10 : 1.0)))) : _e18);
    vec3 _e20 = varying2_.xyz;
    vec3 _e21 = abs(_e20);
    float _e26 = max(max(_e21.x, _e21.y), _e21.z);
    bool _e27 = (_e26 > 0.0);
    vec3 _e32 = (_e27 ? normalize((_e20 / vec3((_e27 ? _e26 : 1.0)))) : _e18);
    vec4 _e56 = textureLod(_group_1_binding_1_fs, vec2(((floor((varying3_ * vec2(16.0, 8.0))) + vec2(0.5)) * vec2(0.0625, 0.125))), 0.0);
    vec3 _e60 = vec3(1.0);
    vec3 _e62 = ((_e56.xyz * 2.0) - _e60);
    vec3 _e70 = (((_e32 * _e62.x) + ((((_e19.yzx * _e32.zxy) - (_e19.zxy * _e32.yzx)) * varying2_.w) * _e62.y)) + (_e19 * _e62.z));
    vec3 _e71 = abs(_e70);
    float _e76 = max(max(_e71.x, _e71.y), _e71.z);
    bool _e77 = (_e76 > 0.0);
    vec3 _e82 = (_e77 ? normalize((_e70 / vec3((_e77 ? _e76 : 1.0)))) : _e18);
    vec3 _e92 = -(varying0_);
    vec3 _e93 = abs(_e92);
    float _e98 = max(max(_e93.x, _e93.y), _e93.z);
    bool _e99 = (_e98 > 0.0);
    vec3 _e109 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e110 = abs(_e109);
    float _e115 = max(max(_e110.x, _e110.y), _e110.z);
    bool _e116 = (_e115 > 0.0);
    vec3 _e121 = (_e116 ? normalize((_e109 / vec3((_e116 ? _e115 : 1.0)))) : _e18);
    float _e123 = max(dot(_e82, _e121), 0.0);
    vec3 _e125 = (_e121 + (_e99 ? normalize((_e92 / vec3((_e99 ? _e98 : 1.0)))) : _e18));
    float _e132 = max(dot(_e82, (_e125 * inversesqrt(max(dot(_e125, _e125), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e123 * vec3(0.7, 0.7, 0.75)) + (((_e123 > 0.0) ? ((_e132 > 0.0) ? pow(_e132, 24.0) : 0.0) : 0.0) * vec3(0.6)))) + (max(dot(_e82, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.14, 0.14, 0.225))), _e18, _e60), 1.0);
    return;
}

