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
};
smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec3 _e3 = abs(varying1_);
    float _e8 = max(max(_e3.x, _e3.y), _e3.z);
    bool _e10 = (_e8 > 0.0);
    vec3 _e16 = vec3(0.0);
    vec3 _e17 = (_e10 ? normalize((varying1_ / vec3((_e10 ? _e8 : 1.0)))) : _e16);
    vec3 _e23 = vec3(1.0);
    vec3 _e27 = -(varying0_);
    vec3 _e28 = abs(_e27);
    float _e33 = max(max(_e28.x, _e28.y), _e28.z);
    bool _e34 = (_e33 > 0.0);
    vec3 _e39 = (_e34 ? normalize((_e27 / vec3((_e34 ? _e33 : 1.0)))) : _e16);
    vec3 _e45 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e46 = abs(_e45);
    float _e51 = max(max(_e46.x, _e46.y), _e46.z);
    bool _e52 = (_e51 > 0.0);
    vec3 _e55 = (_e45 / vec3((_e52 ? _e51 : 1.0)));
    float _e56 = length(_e55);
    vec3 _e59 = (_e52 ? (_e55 / vec3(_e56)) : _e16);
    float _e65 = max(dot(_e17, _e59), 0.0);
    vec3 _e67 = (_e59 + _e39);
    vec3 _e68 = abs(_e67);
    float _e73 = max(max(_e68.x, _e68.y), _e68.z);
    bool _e74 = (_e73 > 0.0);
    float _e81 = max(dot(_e17, (_e74 ? normalize((_e67 / vec3((_e74 ? _e73 : 1.0)))) : _e16)), 0.0);
    vec3 _e94 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e96 = max(dot(_e17, _e94), 0.0);
    vec3 _e104 = (_e94 + _e39);
    vec3 _e105 = abs(_e104);
    float _e110 = max(max(_e105.x, _e105.y), _e105.z);
    bool _e111 = (_e110 > 0.0);
    float _e118 = max(dot(_e17, (_e111 ? normalize((_e104 / vec3((_e111 ? _e110 : 1.0)))) : _e16)), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + ((_e51 * _e56) * 0.05))) * ((_e65 * vec3(0.2, 0.5, 0.3)) + (((_e65 > 0.0) ? ((_e81 > 0.0) ? pow(_e81, 96.0) : 0.0) : 0.0) * _e23)))) + ((_e96 * vec3(0.04, 0.1, 0.09)) + (((_e96 > 0.0) ? ((_e118 > 0.0) ? pow(_e118, 96.0) : 0.0) : 0.0) * vec3(0.3)))), _e16, _e23), 1.0);
    return;
}

