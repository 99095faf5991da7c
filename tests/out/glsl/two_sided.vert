#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
    vec4 varying1_;
};
layout(std140) uniform Transforms_block_0Vertex { Transforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec4 _vs2fs_location0;
smooth out vec4 _vs2fs_location1;

void main() {
    vec3 position = _p2vs_location0;
    vec3 normal = _p2vs_location1;
    mat4x4 _e4 = _group_0_binding_0_vs.model_view;
    mat4x4 _e6 = _group_0_binding_0_vs.projection;
    mat3x3 _e8 = _group_0_binding_0_vs.normal_matrix;
    vec4 _e11 = (_e4 * vec4(position, 1.0));
    vec4 _e12 = (_e6 * _e11);
    vec3 _e14 = (_e8 * normal);
    vec3 _e23 = vec3(0.0);
    vec3 _e34 = vec3(1.0);
    vec3 _e37 = vec3(0.57735026);
    float _e39 = max(dot(_e14, _e37), 0.0);
    vec3 _e59 = (vec3(-2.0, 0.0, -2.0) - _e11.xyz);
    uvec3 _e63 = (floatBitsToUint(_e59) & uvec3(2139095040u));
    vec3 _e74 = (_e59 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e63.x, _e63.y), _e63.z))))));
    vec3 _e78 = (_e74 * inversesqrt(max(dot(_e74, _e74), 1.1754944e-38)));
    float _e80 = max(dot(_e14, _e78), 0.0);
    vec3 _e88 = (_e78 + vec3(0.0, 0.0, 1.0));
    vec3 _e108 = -(_e14);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.01, 0.01, 0.04) + ((_e39 * vec3(0.1, 0.2, 0.8)) + (((_e39 > 0.0) ? pow(max((dot(_e14, vec3(0.57735026, 0.57735026, 1.5773503)) * 0.56301624), 1.1754944e-38), 40.0) : 0.0) * vec3(0.8)))) + ((_e80 * vec3(0.05, 0.1, 0.4)) + (((_e80 > 0.0) ? pow(max((dot(_e14, _e88) * inversesqrt(max(dot(_e88, _e88), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.4)))), _e23, _e34), 1.0), vec4(clamp(((vec3(0.04, 0.02, 0.0) + (max(dot(_e108, _e37), 0.0) * vec3(0.8, 0.4, 0.1))) + (max(dot(_e108, _e78), 0.0) * vec3(0.4, 0.2, 0.05))), _e23, _e34), 0.5));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    _vs2fs_location1 = _tmp_return.varying1_;
    return;
}

