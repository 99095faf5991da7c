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
    vec3 _e40 = (vec3(0.0, 3.0, 3.0) - varying0_);
    vec3 _e41 = abs(_e40);
    float _e46 = max(max(_e41.x, _e41.y), _e41.z);
    bool _e47 = (_e46 > 0.0);
    vec3 _e50 = (_e40 / vec3((_e47 ? _e46 : 1.0)));
    float _e51 = length(_e50);
    vec3 _e54 = (_e47 ? (_e50 / vec3(_e51)) : _e16);
    float _e55 = (_e46 * _e51);
    float _e67 = dot(_e54, vec3(-0.0, 0.70710677, 0.70710677));
    float _e77 = max(dot(_e17, _e54), 0.0);
    vec3 _e86 = (_e54 + (_e30 ? normalize((_e23 / vec3((_e30 ? _e29 : 1.0)))) : _e16));
    vec3 _e87 = abs(_e86);
    float _e92 = max(max(_e87.x, _e87.y), _e87.z);
    bool _e93 = (_e92 > 0.0);
    float _e100 = max(dot(_e17, (_e93 ? normalize((_e86 / vec3((_e93 ? _e92 : 1.0)))) : _e16)), 0.0);
    _fs2p_location0 = vec4(clamp((_e22 + (((1.0 / (1.0 + (_e55 * (0.1 + (0.02 * _e55))))) * ((_e67 >= 0.8660254) ? ((_e67 > 0.0) ? pow(_e67, 8.0) : 0.0) : 0.0)) * ((_e22 + (_e77 * vec3(0.6, 0.57, 0.56))) + (((_e77 > 0.0) ? ((_e100 > 0.0) ? pow(_e100, 48.0) : 0.0) : 0.0) * vec3(0.8))))), _e16, vec3(1.0)), 1.0);
    return;
}

