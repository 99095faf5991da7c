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
    vec3 _e34 = (_e29 - ((2.0 * dot(_e29, _e17)) * _e17));
    vec3 _e38 = -(_e34);
    float _e42 = abs(_e34.x);
    float _e43 = abs(_e34.y);
    bool _e46 = (abs(_e34.z) >= max(_e42, _e43));
    bool _e47 = (_e43 >= _e42);
    float _e49 = (_e46 ? _e34.z : (_e47 ? _e34.y : _e34.x));
    bool _e50 = (_e49 >= 0.0);
    vec2 _e65 = vec2(1.0);
    vec2 _e68 = vec2(0.5);
    vec2 _e81 = (((clamp(floor(((((vec2((_e46 ? (_e50 ? _e34.x : _e38.x) : (_e47 ? _e34.x : (_e50 ? _e38.z : _e34.z))), (_e46 ? _e38.y : (_e47 ? (_e50 ? _e34.z : _e38.z) : _e38.y))) / vec2(max(abs(_e49), 1.1754944e-38))) + _e65) * _e68) * vec2(4.0))), vec2(0.0), vec2(3.0)) + _e68) * _e68) - _e65);
    float _e84 = -(_e81.x);
    float _e85 = -(_e81.y);
    vec4 _e100 = textureLod(_group_1_binding_1_fs, vec3((_e46 ? (_e50 ? vec3(_e81.x, _e85, 1.0) : vec3(_e84, _e85, -1.0)) : (_e47 ? (_e50 ? vec3(_e81.x, 1.0, _e81.y) : vec3(_e81.x, -1.0, _e85)) : (_e50 ? vec3(1.0, _e85, _e84) : vec3(-1.0, _e85, _e81.x))))), 0.0);
    vec3 _e118 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e119 = abs(_e118);
    float _e124 = max(max(_e119.x, _e119.y), _e119.z);
    bool _e125 = (_e124 > 0.0);
    vec3 _e130 = (_e125 ? normalize((_e118 / vec3((_e125 ? _e124 : 1.0)))) : _e16);
    float _e132 = max(dot(_e17, _e130), 0.0);
    vec3 _e134 = vec3(1.0);
    vec3 _e136 = (_e130 + vec3(0.0, 0.0, 1.0));
    float _e142 = max(dot(_e17, (_e136 * inversesqrt(max(dot(_e136, _e136), 1.1754944e-38)))), 0.0);
    vec4 _e152 = vec4(clamp((vec3(0.02) + ((_e132 * vec3(0.35, 0.35, 0.4)) + (((_e132 > 0.0) ? ((_e142 > 0.0) ? pow(_e142, 48.0) : 0.0) : 0.0) * vec3(0.6)))), _e16, _e134), 1.0);
    _fs2p_location0 = vec4(clamp((_e152.xyz + (vec3(0.5) * _e100.xyz)), _e16, _e134), _e152.w);
    return;
}

