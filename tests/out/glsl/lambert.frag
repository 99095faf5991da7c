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
    vec3 _e39 = (vec3(-2.0, 1.0, 1.0) - varying0_);
    vec3 _e40 = abs(_e39);
    float _e45 = max(max(_e40.x, _e40.y), _e40.z);
    bool _e46 = (_e45 > 0.0);
    vec3 _e49 = (_e39 / vec3((_e46 ? _e45 : 1.0)));
    float _e50 = length(_e49);
    _fs2p_location0 = vec4(clamp(((vec3(0.02, 0.03, 0.02) + (max(dot(_e17, vec3(0.57735026)), 0.0) * vec3(0.3, 0.8, 0.4))) + ((1.0 / (1.0 + ((_e45 * _e50) * 0.1))) * (max(dot(_e17, (_e46 ? (_e49 / vec3(_e50)) : _e16)), 0.0) * vec3(0.15, 0.32, 0.12)))), _e16, vec3(1.0)), 1.0);
    return;
}

