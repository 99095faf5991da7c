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
    float _e9 = max(max(_e4.x, _e4.y), _e4.z);
    bool _e11 = (_e9 > 0.0);
    vec3 _e17 = vec3(0.0);
    vec3 _e18 = (_e11 ? normalize((varying1_ / vec3((_e11 ? _e9 : 1.0)))) : _e17);
    vec2 _e32 = vec2(0.5);
    vec4 _e40 = textureLod(_group_1_binding_1_fs, vec2(((floor((varying2_ * vec2(8.0, 4.0))) + _e32) * vec2(0.125, 0.25))), 0.0);
    vec3 _e41 = _e40.xyz;
    vec3 _e44 = (vec3(0.9) * _e41);
    vec4 _e57 = textureLod(_group_1_binding_2_fs, vec2(((floor((varying2_ * vec2(16.0, 1.0))) + _e32) * vec2(0.0625, 1.0))), 0.0);
    vec3 _e62 = -(varying0_);
    vec3 _e63 = abs(_e62);
    float _e68 = max(max(_e63.x, _e63.y), _e63.z);
    bool _e69 = (_e68 > 0.0);
    vec3 _e80 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e81 = abs(_e80);
    float _e86 = max(max(_e81.x, _e81.y), _e81.z);
    bool _e87 = (_e86 > 0.0);
    vec3 _e90 = (_e80 / vec3((_e87 ? _e86 : 1.0)));
    float _e91 = length(_e90);
    vec3 _e94 = (_e87 ? (_e90 / vec3(_e91)) : _e17);
    float _e100 = max(dot(_e18, _e94), 0.0);
    vec3 _e102 = (_e94 + (_e69 ? normalize((_e62 / vec3((_e69 ? _e68 : 1.0)))) : _e17));
    float _e109 = max(dot(_e18, (_e102 * inversesqrt(max(dot(_e102, _e102), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((((vec3(0.3) * _e41) * vec3(0.2)) + ((1.0 / (1.0 + ((_e86 * _e91) * 0.05))) * ((_e100 * _e44) + (((_e100 > 0.0) ? ((_e109 > 0.0) ? pow(_e109, 32.0) : 0.0) : 0.0) * _e57.xyz)))) + (max(dot(_e18, vec3(-0.6666667, 0.33333334, 0.6666667)), 0.0) * (_e44 * vec3(0.3, 0.3, 0.4)))), _e17, vec3(1.0)), _e40.w);
    return;
}

