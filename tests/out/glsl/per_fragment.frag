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
    float _e74 = max(dot(_e17, (_e67 * inversesqrt(max(dot(_e67, _e67), 1.1754944e-38)))), 0.0);
    vec3 _e87 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e89 = max(dot(_e17, _e87), 0.0);
    vec3 _e97 = (_e87 + _e39);
    float _e103 = max(dot(_e17, (_e97 * inversesqrt(max(dot(_e97, _e97), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + ((_e51 * _e56) * 0.05))) * ((_e65 * vec3(0.2, 0.5, 0.3)) + (((_e65 > 0.0) ? ((_e74 > 0.0) ? pow(_e74, 96.0) : 0.0) : 0.0) * _e23)))) + ((_e89 * vec3(0.04, 0.1, 0.09)) + (((_e89 > 0.0) ? ((_e103 > 0.0) ? pow(_e103, 96.0) : 0.0) : 0.0) * vec3(0.3)))), _e16, _e23), 1.0);
    return;
}

