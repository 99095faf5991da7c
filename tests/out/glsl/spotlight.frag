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
    vec3 _e24 = vec3(0.01);
    vec3 _e25 = -(varying0_);
    vec3 _e26 = abs(_e25);
    vec3 _e34 = (_e25 * (1.0 / max(max(max(_e26.x, _e26.y), _e26.z), 1.1754944e-38)));
    vec3 _e45 = (vec3(0.0, 3.0, 3.0) - varying0_);
    vec3 _e46 = abs(_e45);
    float _e51 = max(max(_e46.x, _e46.y), _e46.z);
    vec3 _e54 = (_e45 * (1.0 / max(_e51, 1.1754944e-38)));
    float _e55 = dot(_e54, _e54);
    float _e57 = inversesqrt(max(_e55, 1.1754944e-38));
    vec3 _e58 = (_e54 * _e57);
    float _e60 = (_e51 * (_e55 * _e57));
    float _e72 = dot(_e58, vec3(-0.0, 0.70710677, 0.70710677));
    float _e79 = max(dot(_e16, _e58), 0.0);
    vec3 _e88 = (_e58 + (_e34 * inversesqrt(max(dot(_e34, _e34), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((_e24 + (((1.0 / (1.0 + (_e60 * (0.1 + (0.02 * _e60))))) * ((_e72 >= 0.8660254) ? pow(max(_e72, 0.8660254), 8.0) : 0.0)) * ((_e24 + (_e79 * vec3(0.6, 0.57, 0.56))) + (((_e79 > 0.0) ? pow(max((dot(_e16, _e88) * inversesqrt(max(dot(_e88, _e88), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

