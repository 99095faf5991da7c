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
    vec3 _e12 = (varying1_ * (1.0 / max(max(max(_e3.x, _e3.y), _e3.z), 1.1754944e-38)));
    vec3 _e16 = (_e12 * inversesqrt(max(dot(_e12, _e12), 1.1754944e-38)));
    vec3 _e17 = abs(varying0_);
    vec3 _e25 = (varying0_ * (1.0 / max(max(max(_e17.x, _e17.y), _e17.z), 1.1754944e-38)));
    vec3 _e29 = (_e25 * inversesqrt(max(dot(_e25, _e25), 1.1754944e-38)));
    vec4 _e37 = texture(_group_1_binding_1_fs, vec3((_e29 - ((2.0 * dot(_e29, _e16)) * _e16))));
    vec3 _e46 = vec3(0.0);
    vec3 _e58 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e59 = abs(_e58);
    vec3 _e67 = (_e58 * (1.0 / max(max(max(_e59.x, _e59.y), _e59.z), 1.1754944e-38)));
    vec3 _e71 = (_e67 * inversesqrt(max(dot(_e67, _e67), 1.1754944e-38)));
    float _e73 = max(dot(_e16, _e71), 0.0);
    vec3 _e75 = vec3(1.0);
    vec3 _e77 = (_e71 + vec3(0.0, 0.0, 1.0));
    vec4 _e91 = vec4(clamp((vec3(0.02) + ((_e73 * vec3(0.35, 0.35, 0.4)) + (((_e73 > 0.0) ? pow(max((dot(_e16, _e77) * inversesqrt(max(dot(_e77, _e77), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.6)))), _e46, _e75), 1.0);
    _fs2p_location0 = vec4(clamp((_e91.xyz + (vec3(0.5) * _e37.xyz)), _e46, _e75), _e91.w);
    return;
}

