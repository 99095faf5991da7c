#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
};
layout(std140) uniform Transforms_block_0Vertex { Transforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec4 _vs2fs_location0;

void main() {
    vec3 position = _p2vs_location0;
    vec3 normal = _p2vs_location1;
    mat4x4 _e4 = _group_0_binding_0_vs.model_view;
    mat4x4 _e6 = _group_0_binding_0_vs.projection;
    mat3x3 _e8 = _group_0_binding_0_vs.normal_matrix;
    vec4 _e12 = (_e6 * (_e4 * vec4(position, 1.0)));
    vec3 _e13 = (_e8 * normal);
    vec3 _e19 = vec3(0.0);
    float _e30 = max(dot(_e13, vec3(0.0, 0.70710677, 0.70710677)), 0.0);
    vec3 _e37 = vec3(1.0);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp((clamp((vec3(0.16, 0.0, 0.0) + (_e30 * vec3(1.5, 0.15, 0.15))), _e19, _e37) + clamp((((_e30 > 0.0) ? pow(max((dot(_e13, vec3(0.0, 0.70710677, 1.7071068)) * 0.5411961), 1.1754944e-38), 50.0) : 0.0) * vec3(0.8)), _e19, _e37)), _e19, _e37), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

