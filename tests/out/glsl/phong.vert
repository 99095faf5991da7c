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
    vec3 _e13 = _e11.xyz;
    vec3 _e14 = (_e8 * normal);
    vec3 _e27 = -(_e13);
    uvec3 _e31 = (floatBitsToUint(_e27) & uvec3(2139095040u));
    vec3 _e42 = (_e27 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e31.x, _e31.y), _e31.z))))));
    vec3 _e47 = (_e42 * inversesqrt(max(dot(_e42, _e42), 1.1754944e-38)));
    vec3 _e51 = (vec3(2.0) - _e13);
    uvec3 _e55 = (floatBitsToUint(_e51) & uvec3(2139095040u));
    float _e61 = uintBitsToFloat(max(max(_e55.x, _e55.y), _e55.z));
    vec3 _e66 = (_e51 * uintBitsToFloat((2130706432u - floatBitsToUint(_e61))));
    float _e67 = dot(_e66, _e66);
    float _e69 = inversesqrt(max(_e67, 1.1754944e-38));
    vec3 _e70 = (_e66 * _e69);
    float _e72 = ((_e67 * _e69) * _e61);
    float _e78 = max(dot(_e14, _e70), 0.0);
    float _e98 = max(dot(_e14, vec3(-0.6666667, 0.6666667, 0.33333334)), 0.0);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + (_e72 * (0.02 * _e72)))) * ((_e78 * vec3(0.6, 0.3, 0.6)) + (((_e78 > 0.0) ? pow(max(dot(reflect(-(_e70), _e14), _e47), 1.1754944e-38), 20.0) : 0.0) * vec3(0.9))))) + ((_e98 * vec3(0.18, 0.09, 0.18)) + (((_e98 > 0.0) ? pow(max(dot(reflect(vec3(0.6666667, -0.6666667, -0.33333334), _e14), _e47), 1.1754944e-38), 20.0) : 0.0) * vec3(0.54)))), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

