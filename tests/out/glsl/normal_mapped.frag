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
    vec4 _e44 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e48 = vec3(1.0);
    vec3 _e50 = ((_e44.xyz * 2.0) - _e48);
    vec3 _e58 = (((_e32 * _e50.x) + ((((_e19.yzx * _e32.zxy) - (_e19.zxy * _e32.yzx)) * varying2_.w) * _e50.y)) + (_e19 * _e50.z));
    vec3 _e59 = abs(_e58);
    float _e64 = max(max(_e59.x, _e59.y), _e59.z);
    bool _e65 = (_e64 > 0.0);
    vec3 _e70 = (_e65 ? normalize((_e58 / vec3((_e65 ? _e64 : 1.0)))) : _e18);
    vec3 _e80 = -(varying0_);
    vec3 _e81 = abs(_e80);
    float _e86 = max(max(_e81.x, _e81.y), _e81.z);
    bool _e87 = (_e86 > 0.0);
    vec3 _e97 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e98 = abs(_e97);
    float _e103 = max(max(_e98.x, _e98.y), _e98.z);
    bool _e104 = (_e103 > 0.0);
    vec3 _e109 = (_e104 ? normalize((_e97 / vec3((_e104 ? _e103 : 1.0)))) : _e18);
    float _e111 = max(dot(_e70, _e109), 0.0);
    vec3 _e113 = (_e109 + (_e87 ? normalize((_e80 / vec3((_e87 ? _e86 : 1.0)))) : _e18));
    float _e120 = max(dot(_e70, (_e113 * inversesqrt(max(dot(_e113, _e113), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e111 * vec3(0.7, 0.7, 0.75)) + (((_e111 > 0.0) ? ((_e120 > 0.0) ? pow(_e120, 24.0) : 0.0) : 0.0) * vec3(0.6)))) + (max(dot(_e70, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.14, 0.14, 0.225))), _e18, _e48), 1.0);
    return;
}

