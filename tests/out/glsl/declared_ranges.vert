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
layout(std140) uniform Transforms_block_0Vertex { Transforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec3 _vs2fs_location0;
smooth out vec3 _vs2fs_location1;

void main() {
    vec3 position = _p2vs_location0;
    vec3 normal = _p2vs_location1;
    mat4x4 _e4 = _group_0_binding_0_vs.model_view;
    mat4x4 _e6 = _group_0_binding_0_vs.projection;
    mat3x3 _e8 = _group_0_binding_0_vs.normal_matrix;
    vec4 _e11 = (_e4 * vec4(position, 1.0));
    vec4 _e12 = (_e6 * _e11);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), _e11.xyz, (_e8 * normal));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    _vs2fs_location1 = _tmp_return.varying1_;
    return;
}

