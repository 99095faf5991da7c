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
    vec4 _e11 = (_e4 * vec4(position, 1.0));
    vec4 _e12 = (_e6 * _e11);
    vec3 _e14 = (_e8 * normal);
    vec3 _e31 = -(_e11.xyz);
    uvec3 _e35 = (floatBitsToUint(_e31) & uvec3(2139095040u));
    vec3 _e46 = (_e31 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e35.x, _e35.y), _e35.z))))));
    vec3 _e55 = vec3(-0.26726124, 0.5345225, 0.80178374);
    float _e57 = max(dot(_e14, _e55), 0.0);
    vec3 _e61 = (_e55 + (_e46 * inversesqrt(max(dot(_e46, _e46), 1.1754944e-38))));
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp((vec3(0.0658824, 0.0447058, 0.0054902) + ((_e57 * vec3(0.780392, 0.568627, 0.113725)) + (((_e57 > 0.0) ? pow(max((dot(_e14, _e61) * inversesqrt(max(dot(_e61, _e61), 1.1754944e-38))), 1.1754944e-38), 27.8974) : 0.0) * vec3(0.992157, 0.941176, 0.807843)))), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

