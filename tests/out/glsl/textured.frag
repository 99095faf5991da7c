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
    vec4 _e28 = texture(_group_1_binding_1_fs, vec2(varying2_));
    vec3 _e29 = _e28.xyz;
    vec3 _e32 = (vec3(0.9) * _e29);
    vec4 _e35 = texture(_group_1_binding_2_fs, vec2(varying2_));
    vec3 _e40 = -(varying0_);
    vec3 _e41 = abs(_e40);
    float _e46 = max(max(_e41.x, _e41.y), _e41.z);
    bool _e47 = (_e46 > 0.0);
    vec3 _e58 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e59 = abs(_e58);
    float _e64 = max(max(_e59.x, _e59.y), _e59.z);
    bool _e65 = (_e64 > 0.0);
    vec3 _e68 = (_e58 / vec3((_e65 ? _e64 : 1.0)));
    float _e69 = length(_e68);
    vec3 _e72 = (_e65 ? (_e68 / vec3(_e69)) : _e17);
    float _e78 = max(dot(_e18, _e72), 0.0);
    vec3 _e80 = (_e72 + (_e47 ? normalize((_e40 / vec3((_e47 ? _e46 : 1.0)))) : _e17));
    float _e87 = max(dot(_e18, (_e80 * inversesqrt(max(dot(_e80, _e80), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((((vec3(0.3) * _e29) * vec3(0.2)) + ((1.0 / (1.0 + ((_e64 * _e69) * 0.05))) * ((_e78 * _e32) + (((_e78 > 0.0) ? ((_e87 > 0.0) ? pow(_e87, 32.0) : 0.0) : 0.0) * _e35.xyz)))) + (max(dot(_e18, vec3(-0.6666667, 0.33333334, 0.6666667)), 0.0) * (_e32 * vec3(0.3, 0.3, 0.4)))), _e17, vec3(1.0)), _e28.w);
    return;
}

