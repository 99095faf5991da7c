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
uniform samplerCube _group_1_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec3 _e3 = abs(varying1_);
    vec3 _e15 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    vec3 _e20 = (_e15 * inversesqrt(max(dot(_e15, _e15), 1.1754944e-38)));
    vec3 _e21 = abs(varying0_);
    vec3 _e33 = (varying0_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e21.x, _e21.y), _e21.z)) & 2139095040u))));
    vec3 _e37 = (_e33 * inversesqrt(max(dot(_e33, _e33), 1.1754944e-38)));
    vec4 _e45 = texture(_group_1_binding_1_fs, vec3((_e37 - ((2.0 * dot(_e37, _e20)) * _e20))));
    vec3 _e54 = vec3(0.0);
    vec3 _e66 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e67 = abs(_e66);
    vec3 _e79 = (_e66 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e67.x, _e67.y), _e67.z)) & 2139095040u))));
    vec3 _e83 = (_e79 * inversesqrt(max(dot(_e79, _e79), 1.1754944e-38)));
    float _e85 = max(dot(_e20, _e83), 0.0);
    vec3 _e87 = vec3(1.0);
    vec3 _e89 = (_e83 + vec3(0.0, 0.0, 1.0));
    vec4 _e103 = vec4(clamp((vec3(0.02) + ((_e85 * vec3(0.35, 0.35, 0.4)) + (((_e85 > 0.0) ? pow(max((dot(_e20, _e89) * inversesqrt(max(dot(_e89, _e89), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.6)))), _e54, _e87), 1.0);
    _fs2p_location0 = vec4(clamp((_e103.xyz + (vec3(0.5) * _e45.xyz)), _e54, _e87), _e103.w);
    return;
}

