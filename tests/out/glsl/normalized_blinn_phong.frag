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
    vec3 _e29 = -(varying0_);
    vec3 _e30 = abs(_e29);
    float _e35 = max(max(_e30.x, _e30.y), _e30.z);
    bool _e36 = (_e35 > 0.0);
    vec3 _e46 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e47 = abs(_e46);
    float _e52 = max(max(_e47.x, _e47.y), _e47.z);
    bool _e53 = (_e52 > 0.0);
    vec3 _e58 = (_e53 ? normalize((_e46 / vec3((_e53 ? _e52 : 1.0)))) : _e16);
    float _e60 = max(dot(_e17, _e58), 0.0);
    vec3 _e64 = (_e58 + (_e36 ? normalize((_e29 / vec3((_e36 ? _e35 : 1.0)))) : _e16));
    float _e71 = max(dot(_e17, (_e64 * inversesqrt(max(dot(_e64, _e64), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp((vec3(0.01, 0.01, 0.016) + ((_e60 * vec3(0.5, 0.3, 0.2)) + (((_e60 * 6.7708335) * ((_e71 > 0.0) ? pow(_e71, 48.0) : 0.0)) * vec3(0.5)))), _e16, vec3(1.0)), 1.0);
    return;
}

