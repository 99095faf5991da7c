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
    uvec3 _e18 = (floatBitsToUint(_e14) & uvec3(2139095040u));
    vec3 _e29 = (_e14 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e18.x, _e18.y), _e18.z))))));
    vec3 _e34 = (_e29 * inversesqrt(max(dot(_e29, _e29), 1.1754944e-38)));
    vec3 _e43 = vec3(0.0);
    float _e56 = max(dot(_e34, vec3(0.33333334, 0.6666667, 0.6666667)), 0.0);
    vec3 _e75 = (_e43 - _e11.xyz);
    uvec3 _e79 = (floatBitsToUint(_e75) & uvec3(2139095040u));
    float _e85 = uintBitsToFloat(max(max(_e79.x, _e79.y), _e79.z));
    vec3 _e90 = (_e75 * uintBitsToFloat((2130706432u - floatBitsToUint(_e85))));
    float _e91 = dot(_e90, _e90);
    float _e93 = inversesqrt(max(_e91, 1.1754944e-38));
    vec3 _e94 = (_e90 * _e93);
    float _e101 = max(dot(_e34, _e94), 0.0);
    vec3 _e109 = (_e94 + vec3(0.0, 0.0, 1.0));
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((_e56 * vec3(0.8, 0.6, 0.2)) + (((_e56 > 0.0) ? pow(max((dot(_e34, vec3(0.33333334, 0.6666667, 1.6666666)) * 0.5477226), 1.1754944e-38), 30.0) : 0.0) * vec3(0.7)))) + ((1.0 / (1.0 + (((_e91 * _e93) * _e85) * 0.1))) * ((_e101 * vec3(0.32, 0.24, 0.08)) + (((_e101 > 0.0) ? pow(max((dot(_e34, _e109) * inversesqrt(max(dot(_e109, _e109), 1.1754944e-38))), 1.1754944e-38), 30.0) : 0.0) * vec3(0.28))))), _e43, vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

