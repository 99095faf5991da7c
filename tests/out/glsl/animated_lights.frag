#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
    vec4 lights_0_position;
    vec4 lights_0_diffuse;
    vec4 lights_1_position;
    vec4 lights_1_diffuse;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
    vec3 varying1_;
};
layout(std140) uniform Transforms_block_0Fragment { Transforms _group_0_binding_0_fs; };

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
    vec3 _e21 = vec3(0.6, 0.6, 0.65);
    vec3 _e25 = -(varying0_);
    vec3 _e26 = abs(_e25);
    float _e31 = max(max(_e26.x, _e26.y), _e26.z);
    bool _e32 = (_e31 > 0.0);
    vec3 _e37 = (_e32 ? normalize((_e25 / vec3((_e32 ? _e31 : 1.0)))) : _e16);
    vec4 _e40 = _group_0_binding_0_fs.lights_0_position;
    vec3 _e42 = _e40.xyz;
    bool _e44 = (_e40.w == 0.0);
    vec3 _e48 = ((_e42 / vec3((_e44 ? 1.0 : _e40.w))) - varying0_);
    vec3 _e49 = abs(_e48);
    float _e54 = max(max(_e49.x, _e49.y), _e49.z);
    bool _e55 = (_e54 > 0.0);
    vec3 _e58 = (_e48 / vec3((_e55 ? _e54 : 1.0)));
    float _e59 = length(_e58);
    vec3 _e67 = abs(_e42);
    float _e72 = max(max(_e67.x, _e67.y), _e67.z);
    bool _e73 = (_e72 > 0.0);
    vec3 _e79 = (_e44 ? (_e73 ? normalize((_e42 / vec3((_e73 ? _e72 : 1.0)))) : _e16) : (_e55 ? (_e58 / vec3(_e59)) : _e16));
    float _e82 = max(dot(_e17, _e79), 0.0);
    vec4 _e84 = _group_0_binding_0_fs.lights_0_diffuse;
    vec3 _e92 = (_e79 + _e37);
    float _e99 = max(dot(_e17, (_e92 * inversesqrt(max(dot(_e92, _e92), 1.1754944e-38)))), 0.0);
    vec4 _e110 = _group_0_binding_0_fs.lights_1_position;
    vec3 _e111 = _e110.xyz;
    bool _e113 = (_e110.w == 0.0);
    vec3 _e117 = ((_e111 / vec3((_e113 ? 1.0 : _e110.w))) - varying0_);
    vec3 _e118 = abs(_e117);
    float _e123 = max(max(_e118.x, _e118.y), _e118.z);
    bool _e124 = (_e123 > 0.0);
    vec3 _e127 = (_e117 / vec3((_e124 ? _e123 : 1.0)));
    float _e128 = length(_e127);
    vec3 _e136 = abs(_e111);
    float _e141 = max(max(_e136.x, _e136.y), _e136.z);
    bool _e142 = (_e141 > 0.0);
    vec3 _e148 = (_e113 ? (_e142 ? normalize((_e111 / vec3((_e142 ? _e141 : 1.0)))) : _e16) : (_e124 ? (_e127 / vec3(_e128)) : _e16));
    float _e151 = max(dot(_e17, _e148), 0.0);
    vec4 _e153 = _group_0_binding_0_fs.lights_1_diffuse;
    vec3 _e161 = (_e148 + _e37);
    float _e167 = max(dot(_e17, (_e161 * inversesqrt(max(dot(_e161, _e161), 1.1754944e-38)))), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e44 ? 1.0 : (1.0 / (1.0 + ((_e54 * _e59) * 0.05)))) * ((_e82 * (_e21 * _e84.xyz)) + (((_e82 > 0.0) ? ((_e99 > 0.0) ? pow(_e99, 40.0) : 0.0) : 0.0) * vec3(0.8, 0.64, 0.48))))) + ((_e113 ? 1.0 : (1.0 / (1.0 + ((_e123 * _e128) * 0.05)))) * ((_e151 * (_e21 * _e153.xyz)) + (((_e151 > 0.0) ? ((_e167 > 0.0) ? pow(_e167, 40.0) : 0.0) : 0.0) * vec3(0.48, 0.56, 0.8))))), _e16, vec3(1.0)), 1.0);
    return;
}

