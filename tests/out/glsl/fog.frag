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
    vec3 _e27 = -(varying0_);
    vec3 _e28 = abs(_e27);
    float _e33 = max(max(_e28.x, _e28.y), _e28.z);
    bool _e34 = (_e33 > 0.0);
    vec3 _e44 = (vec3(2.0, 2.0, 1.0) - varying0_);
    vec3 _e45 = abs(_e44);
    float _e50 = max(max(_e45.x, _e45.y), _e45.z);
    bool _e51 = (_e50 > 0.0);
    vec3 _e56 = (_e51 ? normalize((_e44 / vec3((_e51 ? _e50 : 1.0)))) : _e16);
    float _e58 = max(dot(_e17, _e56), 0.0);
    vec3 _e62 = (_e56 + (_e34 ? normalize((_e27 / vec3((_e34 ? _e33 : 1.0)))) : _e16));
    float _e69 = max(dot(_e17, (_e62 * inversesqrt(max(dot(_e62, _e62), 1.1754944e-38)))), 0.0);
    vec4 _e79 = vec4(clamp((vec3(0.04) + ((_e58 * vec3(0.8, 0.15, 0.1)) + (((_e58 > 0.0) ? ((_e69 > 0.0) ? pow(_e69, 32.0) : 0.0) : 0.0) * vec3(0.7)))), _e16, vec3(1.0)), 1.0);
    vec3 _e80 = abs(varying0_);
    float _e85 = max(max(_e80.x, _e80.y), _e80.z);
    vec3 _e102 = vec3(0.55, 0.6, 0.7);
    _fs2p_location0 = vec4((_e102 + ((_e79.xyz - _e102) * clamp(((4.5 - min((_e85 * length((varying0_ / vec3(((_e85 > 0.0) ? _e85 : 1.0))))), 3.4028235e38)) * 0.4), 0.0, 1.0))), _e79.w);
    return;
}

