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
    vec3 _e28 = (vec3(2.5, 1.5, -1.5) - varying0_);
    vec3 _e29 = abs(_e28);
    float _e34 = max(max(_e29.x, _e29.y), _e29.z);
    bool _e35 = (_e34 > 0.0);
    _fs2p_location0 = vec4(clamp((vec3(0.005) + (max(dot((_e10 ? normalize((varying1_ / vec3((_e10 ? _e8 : 1.0)))) : _e16), (_e35 ? normalize((_e28 / vec3((_e35 ? _e34 : 1.0)))) : _e16)), 0.0) * vec3(0.85, 0.85, 0.8))), _e16, vec3(1.0)), 1.0);
    return;
}

