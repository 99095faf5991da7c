#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
};
smooth in vec3 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 _e2 = abs(varying0_);
    vec3 _e11 = (varying0_ * (1.0 / max(max(max(_e2.x, _e2.y), _e2.z), 1.1754944e-38)));
    vec3 _e15 = (_e11 * inversesqrt(max(dot(_e11, _e11), 1.1754944e-38)));
    float _e29 = max(dot(_e15, vec3(0.33333334, 0.6666667, 0.6666667)), 0.0);
    _fs2p_location0 = vec4(clamp(((_e29 * vec3(0.01)) + (((_e29 > 0.0) ? pow(max((dot(_e15, vec3(0.33333334, 0.6666667, 1.6666666)) * 0.5477226), 1.1754944e-38), 32.0) : 0.0) * vec3(0.5))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

