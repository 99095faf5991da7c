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
    vec2 _e39 = (vec2(1.0) / vec2(uvec2(textureSize(_group_1_binding_1_fs, 0).xy)));
    vec2 _e41 = vec2(_e39.x, 0.0);
    vec2 _e43 = vec2(0.0, _e39.y);
    vec4 _e47 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e41)));
    vec4 _e52 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e41)));
    vec4 _e57 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e43)));
    vec4 _e62 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e43)));
    vec3 _e68 = _e19.yzx;
    vec3 _e69 = _e32.zxy;
    vec3 _e70 = _e19.zxy;
    vec3 _e71 = _e32.yzx;
    vec3 _e74 = ((_e68 * _e69) - (_e70 * _e71));
    vec3 _e86 = ((_e19 + (((_e68 * _e74.zxy) - (_e70 * _e74.yzx)) * (_e47.x - _e52.x))) + (((_e71 * _e70) - (_e69 * _e68)) * ((_e57.x - _e62.x) * -(varying2_.w))));
    vec3 _e87 = abs(_e86);
    float _e92 = max(max(_e87.x, _e87.y), _e87.z);
    bool _e93 = (_e92 > 0.0);
    vec3 _e98 = (_e93 ? normalize((_e86 / vec3((_e93 ? _e92 : 1.0)))) : _e18);
    vec3 _e108 = -(varying0_);
    vec3 _e109 = abs(_e108);
    float _e114 = max(max(_e109.x, _e109.y), _e109.z);
    bool _e115 = (_e114 > 0.0);
    vec3 _e125 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e126 = abs(_e125);
    float _e131 = max(max(_e126.x, _e126.y), _e126.z);
    bool _e132 = (_e131 > 0.0);
    vec3 _e137 = (_e132 ? normalize((_e125 / vec3((_e132 ? _e131 : 1.0)))) : _e18);
    float _e139 = max(dot(_e98, _e137), 0.0);
    vec3 _e143 = (_e137 + (_e115 ? normalize((_e108 / vec3((_e115 ? _e114 : 1.0)))) : _e18));
    float _e150 = max(dot(_e98, (_e143 * inversesqrt(max(dot(_e143, _e143), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e139 * vec3(0.8, 0.55, 0.35)) + (((_e139 > 0.0) ? ((_e150 > 0.0) ? pow(_e150, 32.0) : 0.0) : 0.0) * vec3(0.5)))) + (max(dot(_e98, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.12, 0.0825, 0.0875))), _e18, vec3(1.0)), 1.0);
    return;
}

