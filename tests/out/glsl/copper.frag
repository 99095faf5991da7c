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
    vec3 _e12 = (varying1_ * (1.0 / max(max(max(_e3.x, _e3.y), _e3.z), 1.1754944e-38)));
    vec3 _e16 = (_e12 * inversesqrt(max(dot(_e12, _e12), 1.1754944e-38)));
    vec3 _e33 = -(varying0_);
    vec3 _e34 = abs(_e33);
    vec3 _e42 = (_e33 * (1.0 / max(max(max(_e34.x, _e34.y), _e34.z), 1.1754944e-38)));
    vec3 _e51 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e52 = abs(_e51);
    vec3 _e60 = (_e51 * (1.0 / max(max(max(_e52.x, _e52.y), _e52.z), 1.1754944e-38)));
    vec3 _e64 = (_e60 * inversesqrt(max(dot(_e60, _e60), 1.1754944e-38)));
    float _e66 = max(dot(_e16, _e64), 0.0);
    vec3 _e70 = (_e64 + (_e42 * inversesqrt(max(dot(_e42, _e42), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.03825, 0.0147, 0.0045) + ((_e66 * vec3(0.7038, 0.27048, 0.0828)) + (((_e66 > 0.0) ? pow(max((dot(_e16, _e70) * inversesqrt(max(dot(_e70, _e70), 1.1754944e-38))), 1.1754944e-38), 12.8) : 0.0) * vec3(0.256777, 0.137622, 0.086014)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

