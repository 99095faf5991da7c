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
uniform samplerCube _group_1_binding_1_fs;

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
    vec3 _e18 = abs(varying0_);
    float _e23 = max(max(_e18.x, _e18.y), _e18.z);
    bool _e24 = (_e23 > 0.0);
    vec3 _e29 = (_e24 ? normalize((varying0_ / vec3((_e24 ? _e23 : 1.0)))) : _e16);
    vec4 _e37 = texture(_group_1_binding_1_fs, vec3((_e29 - ((2.0 * dot(_e29, _e17)) * _e17))));
    vec3 _e55 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e56 = abs(_e55);
    float _e61 = max(max(_e56.x, _e56.y), _e56.z);
    bool _e62 = (_e61 > 0.0);
    vec3 _e67 = (_e62 ? normalize((_e55 / vec3((_e62 ? _e61 : 1.0)))) : _e16);
    float _e69 = max(dot(_e17, _e67), 0.0);
    vec3 _e71 = vec3(1.0);
    vec3 _e73 = (_e67 + vec3(0.0, 0.0, 1.0));
    float _e80 = max(dot(_e17, (_e73 * inversesqrt(max(dot(_e73, _e73), 1.1754944e-38)))), 0.0);
    vec4 _e90 = vec4(clamp((vec3(0.02) + ((_e69 * vec3(0.35, 0.35, 0.4)) + (((_e69 > 0.0) ? ((_e80 > 0.0) ? pow(_e80, 48.0) : 0.0) : 0.0) * vec3(0.6)))), _e16, _e71), 1.0);
    _fs2p_location0 = vec4(clamp((_e90.xyz + (vec3(0.5) * _e37.xyz)), _e16, _e71), _e90.w);
    return;
}

