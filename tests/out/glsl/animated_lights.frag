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
    vec3 _e12 = (varying1_ * (1.0 / max(max(max(_e3.x, _e3.y), _e3.z), 1.1754944e-38)));
    vec3 _e16 = (_e12 * inversesqrt(max(dot(_e12, _e12), 1.1754944e-38)));
    vec3 _e21 = vec3(0.6, 0.6, 0.65);
    vec3 _e27 = -(varying0_);
    vec3 _e28 = abs(_e27);
    vec3 _e36 = (_e27 * (1.0 / max(max(max(_e28.x, _e28.y), _e28.z), 1.1754944e-38)));
    vec3 _e40 = (_e36 * inversesqrt(max(dot(_e36, _e36), 1.1754944e-38)));
    vec4 _e43 = _group_0_binding_0_fs.lights_0_position;
    vec3 _e45 = _e43.xyz;
    bool _e47 = (_e43.w == 0.0);
    vec3 _e51 = ((_e45 / vec3((_e47 ? 1.0 : _e43.w))) - varying0_);
    vec3 _e52 = abs(_e51);
    float _e57 = max(max(_e52.x, _e52.y), _e52.z);
    vec3 _e60 = (_e51 * (1.0 / max(_e57, 1.1754944e-38)));
    float _e61 = dot(_e60, _e60);
    float _e63 = inversesqrt(max(_e61, 1.1754944e-38));
    vec3 _e70 = abs(_e45);
    vec3 _e78 = (_e45 * (1.0 / max(max(max(_e70.x, _e70.y), _e70.z), 1.1754944e-38)));
    vec3 _e83 = (_e47 ? (_e78 * inversesqrt(max(dot(_e78, _e78), 1.1754944e-38))) : (_e60 * _e63));
    float _e86 = max(dot(_e16, _e83), 0.0);
    vec4 _e88 = _group_0_binding_0_fs.lights_0_diffuse;
    vec3 _e96 = (_e83 + _e40);
    vec4 _e111 = _group_0_binding_0_fs.lights_1_position;
    vec3 _e112 = _e111.xyz;
    bool _e114 = (_e111.w == 0.0);
    vec3 _e118 = ((_e112 / vec3((_e114 ? 1.0 : _e111.w))) - varying0_);
    vec3 _e119 = abs(_e118);
    float _e124 = max(max(_e119.x, _e119.y), _e119.z);
    vec3 _e127 = (_e118 * (1.0 / max(_e124, 1.1754944e-38)));
    float _e128 = dot(_e127, _e127);
    float _e130 = inversesqrt(max(_e128, 1.1754944e-38));
    vec3 _e137 = abs(_e112);
    vec3 _e145 = (_e112 * (1.0 / max(max(max(_e137.x, _e137.y), _e137.z), 1.1754944e-38)));
    vec3 _e150 = (_e114 ? (_e145 * inversesqrt(max(dot(_e145, _e145), 1.1754944e-38))) : (_e127 * _e130));
    float _e153 = max(dot(_e16, _e150), 0.0);
    vec4 _e155 = _group_0_binding_0_fs.lights_1_diffuse;
    vec3 _e163 = (_e150 + _e40);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e47 ? 1.0 : (1.0 / (1.0 + ((_e57 * (_e61 * _e63)) * 0.05)))) * ((_e86 * (_e21 * _e88.xyz)) + (((_e86 > 0.0) ? pow(max((dot(_e16, _e96) * inversesqrt(max(dot(_e96, _e96), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.8, 0.64, 0.48))))) + ((_e114 ? 1.0 : (1.0 / (1.0 + ((_e124 * (_e128 * _e130)) * 0.05)))) * ((_e153 * (_e21 * _e155.xyz)) + (((_e153 > 0.0) ? pow(max((dot(_e16, _e163) * inversesqrt(max(dot(_e163, _e163), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.48, 0.56, 0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

