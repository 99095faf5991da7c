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
    vec3 _e30 = (vec3(2.5, 1.5, -1.5) - varying0_);
    vec3 _e31 = abs(_e30);
    vec3 _e39 = (_e30 * (1.0 / max(max(max(_e31.x, _e31.y), _e31.z), 1.1754944e-38)));
    _fs2p_location0 = vec4(clamp((vec3(0.005) + (max(dot((_e12 * inversesqrt(max(dot(_e12, _e12), 1.1754944e-38))), (_e39 * inversesqrt(max(dot(_e39, _e39), 1.1754944e-38)))), 0.0) * vec3(0.85, 0.85, 0.8))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

