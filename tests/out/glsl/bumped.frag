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
    vec2 _e38 = floor((varying3_ * vec2(32.0, 16.0)));
    vec2 _e45 = vec2(0.03125, 0.0625);
    vec4 _e49 = textureLod(_group_1_binding_1_fs, vec2(((_e38 + vec2(1.5, 0.5)) * _e45)), 0.0);
    vec4 _e58 = textureLod(_group_1_binding_1_fs, vec2(((_e38 + vec2(-0.5, 0.5)) * _e45)), 0.0);
    vec4 _e67 = textureLod(_group_1_binding_1_fs, vec2(((_e38 + vec2(0.5, 1.5)) * _e45)), 0.0);
    vec4 _e76 = textureLod(_group_1_binding_1_fs, vec2(((_e38 + vec2(0.5, -0.5)) * _e45)), 0.0);
    vec3 _e82 = _e19.yzx;
    vec3 _e83 = _e32.zxy;
    vec3 _e84 = _e19.zxy;
    vec3 _e85 = _e32.yzx;
    vec3 _e88 = ((_e82 * _e83) - (_e84 * _e85));
    vec3 _e100 = ((_e19 + (((_e82 * _e88.zxy) - (_e84 * _e88.yzx)) * (_e49.x - _e58.x))) + (((_e85 * _e84) - (_e83 * _e82)) * ((_e67.x - _e76.x) * -(varying2_.w))));
    vec3 _e101 = abs(_e100);
    float _e106 = max(max(_e101.x, _e101.y), _e101.z);
    bool _e107 = (_e106 > 0.0);
    vec3 _e112 = (_e107 ? normalize((_e100 / vec3((_e107 ? _e106 : 1.0)))) : _e18);
    vec3 _e122 = -(varying0_);
    vec3 _e123 = abs(_e122);
    float _e128 = max(max(_e123.x, _e123.y), _e123.z);
    bool _e129 = (_e128 > 0.0);
    vec3 _e139 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e140 = abs(_e139);
    float _e145 = max(max(_e140.x, _e140.y), _e140.z);
    bool _e146 = (_e145 > 0.0);
    vec3 _e151 = (_e146 ? normalize((_e139 / vec3((_e146 ? _e145 : 1.0)))) : _e18);
    float _e153 = max(dot(_e112, _e151), 0.0);
    vec3 _e157 = (_e151 + (_e129 ? normalize((_e122 / vec3((_e129 ? _e128 : 1.0)))) : _e18));
    float _e164 = max(dot(_e112, (_e157 * inversesqrt(max(dot(_e157, _e157), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e153 * vec3(0.8, 0.55, 0.35)) + (((_e153 > 0.0) ? ((_e164 > 0.0) ? pow(_e164, 32.0) : 0.0) : 0.0) * vec3(0.5)))) + (max(dot(_e112, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.12, 0.0825, 0.0875))), _e18, vec3(1.0)), 1.0);
    return;
}

