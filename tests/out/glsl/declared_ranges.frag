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
    vec3 _e3 = normalize(varying1_);
    vec3 _e22 = (vec3(1.0, 3.0, 2.0) - varying0_);
    vec3 _e24 = normalize(_e22);
    float _e29 = max(dot(_e3, _e24), 0.0);
    vec3 _e33 = (_e24 + normalize(-(varying0_)));
    vec3 _e52 = (vec3(-2.0, 2.0, 1.0) - varying0_);
    vec3 _e53 = normalize(_e52);
    float _e64 = dot(_e53, vec3(-0.34815532, 0.34815532, 0.87038827));
    _fs2p_location0 = vec4(min(((vec3(0.04) + ((1.0 / (0.5 + (0.02 * dot(_e22, _e22)))) * ((_e29 * vec3(0.6, 0.3, 0.2)) + (((_e29 > 0.0) ? pow(max((dot(_e3, _e33) * inversesqrt(dot(_e33, _e33))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.8))))) + (((1.0 / (1.0 + (length(_e52) * 0.1))) * ((_e64 >= 0.9063078) ? pow(max(_e64, 0.9063078), 4.0) : 0.0)) * (max(dot(_e3, _e53), 0.0) * vec3(0.24, 0.12, 0.1)))), vec3(1.0)), 1.0);
    return;
}

