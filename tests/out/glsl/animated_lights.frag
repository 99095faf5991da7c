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
    vec3 _e93 = abs(_e92);
    float _e98 = max(max(_e93.x, _e93.y), _e93.z);
    bool _e99 = (_e98 > 0.0);
    float _e106 = max(dot(_e17, (_e99 ? normalize((_e92 / vec3((_e99 ? _e98 : 1.0)))) : _e16)), 0.0);
    vec4 _e117 = _group_0_binding_0_fs.lights_1_position;
    vec3 _e118 = _e117.xyz;
    bool _e120 = (_e117.w == 0.0);
    vec3 _e124 = ((_e118 / vec3((_e120 ? 1.0 : _e117.w))) - varying0_);
    vec3 _e125 = abs(_e124);
    float _e130 = max(max(_e125.x, _e125.y), _e125.z);
    bool _e131 = (_e130 > 0.0);
    vec3 _e134 = (_e124 / vec3((_e131 ? _e130 : 1.0)));
    float _e135 = length(_e134);
    vec3 _e143 = abs(_e118);
    float _e148 = max(max(_e143.x, _e143.y), _e143.z);
    bool _e149 = (_e148 > 0.0);
    vec3 _e155 = (_e120 ? (_e149 ? normalize((_e118 / vec3((_e149 ? _e148 : 1.0)))) : _e16) : (_e131 ? (_e134 / vec3(_e135)) : _e16));
    float _e158 = max(dot(_e17, _e155), 0.0);
    vec4 _e160 = _group_0_binding_0_fs.lights_1_diffuse;
    vec3 _e168 = (_e155 + _e37);
    vec3 _e169 = abs(_e168);
    float _e174 = max(max(_e169.x, _e169.y), _e169.z);
    bool _e175 = (_e174 > 0.0);
    float _e182 = max(dot(_e17, (_e175 ? normalize((_e168 / vec3((_e175 ? _e174 : 1.0)))) : _e16)), 0.0);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e44 ? 1.0 : (1.0 / (1.0 + ((_e54 * _e59) * 0.05)))) * ((_e82 * (_e21 * _e84.xyz)) + (((_e82 > 0.0) ? ((_e106 > 0.0) ? pow(_e106, 40.0) : 0.0) : 0.0) * vec3(0.8, 0.64, 0.48))))) + ((_e120 ? 1.0 : (1.0 / (1.0 + ((_e130 * _e135) * 0.05)))) * ((_e158 * (_e21 * _e160.xyz)) + (((_e158 > 0.0) ? ((_e182 > 0.0) ? pow(_e182, 40.0) : 0.0) : 0.0) * vec3(0.48, 0.56, 0.8))))), _e16, vec3(1.0)), 1.0);
    return;
}

