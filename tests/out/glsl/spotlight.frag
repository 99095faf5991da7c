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
    vec3 _e22 = vec3(0.01);
    vec3 _e23 = -(varying0_);
    vec3 _e24 = abs(_e23);
    float _e29 = max(max(_e24.x, _e24.y), _e24.z);
    bool _e30 = (_e29 > 0.0);
    vec3 _e42 = (vec3(0.0, 3.0, 3.0) - varying0_);
    vec3 _e43 = abs(_e42);
    float _e48 = max(max(_e43.x, _e43.y), _e43.z);
    bool _e49 = (_e48 > 0.0);
    vec3 _e52 = (_e42 / vec3((_e49 ? _e48 : 1.0)));
    float _e53 = length(_e52);
    vec3 _e56 = (_e49 ? (_e52 / vec3(_e53)) : _e16);
    float _e57 = (_e48 * _e53);
    float _e69 = dot(_e56, vec3(-0.0, 0.70710677, 0.70710677));
    float _e77 = max(dot(_e17, _e56), 0.0);
    vec3 _e86 = (_e56 + (_e30 ? normalize((_e23 / vec3((_e30 ? _e29 : 1.0)))) : _e16));
    float _e93 = max(dot(_e17, (_e86 * inversesqrt(max(dot(_e86, _e86), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp((_e22 + (((1.0 / (1.0 + (_e57 * (0.1 + (0.02 * _e57))))) * ((_e69 >= 0.8660254) ? ((_e69 > 0.0) ? pow(_e69, 8.0) : 0.0) : 0.0)) * ((_e22 + (_e77 * vec3(0.6, 0.57, 0.56))) + (((_e77 > 0.0) ? ((_e93 > 0.0) ? pow(_e93, 48.0) : 0.0) : 0.0) * vec3(0.8))))), _e16, vec3(1.0)), 1.0);
    return;
}

