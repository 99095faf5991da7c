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
    vec3 _e31 = -(varying0_);
    vec3 _e32 = abs(_e31);
    float _e37 = max(max(_e32.x, _e32.y), _e32.z);
    bool _e38 = (_e37 > 0.0);
    vec3 _e48 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e49 = abs(_e48);
    float _e54 = max(max(_e49.x, _e49.y), _e49.z);
    bool _e55 = (_e54 > 0.0);
    vec3 _e60 = (_e55 ? normalize((_e48 / vec3((_e55 ? _e54 : 1.0)))) : _e16);
    float _e62 = max(dot(_e17, _e60), 0.0);
    vec3 _e66 = (_e60 + (_e38 ? normalize((_e31 / vec3((_e38 ? _e37 : 1.0)))) : _e16));
    float _e73 = max(dot(_e17, (_e66 * inversesqrt(max(dot(_e66, _e66), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp((vec3(0.03825, 0.0147, 0.0045) + ((_e62 * vec3(0.7038, 0.27048, 0.0828)) + (((_e62 > 0.0) ? ((_e73 > 0.0) ? pow(_e73, 12.8) : 0.0) : 0.0) * vec3(0.256777, 0.137622, 0.086014)))), _e16, vec3(1.0)), 1.0);
    return;
}

