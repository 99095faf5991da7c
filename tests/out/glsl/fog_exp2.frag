#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
    vec3 varying1_;
};
smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec4 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec3 _e4 = abs(varying1_);
    float _e9 = max(max(_e4.x, _e4.y), _e4.z);
    float _e19 = (min((_e9 * length((varying1_ / vec3(((_e9 > 0.0) ? _e9 : 1.0))))), 3.4028235e38) * 0.3);
    vec3 _e26 = vec3(0.9);
    _fs2p_location0 = vec4((_e26 + ((varying0_.xyz - _e26) * clamp(exp2(((_e19 * _e19) * -1.442695)), 0.0, 1.0))), varying0_.w);
    return;
}

