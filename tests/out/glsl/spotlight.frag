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
    vec3 _e15 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    vec3 _e20 = (_e15 * inversesqrt(max(dot(_e15, _e15), 1.1754944e-38)));
    vec3 _e28 = vec3(0.01);
    vec3 _e29 = -(varying0_);
    vec3 _e30 = abs(_e29);
    vec3 _e42 = (_e29 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e30.x, _e30.y), _e30.z)) & 2139095040u))));
    vec3 _e53 = (vec3(0.0, 3.0, 3.0) - varying0_);
    vec3 _e54 = abs(_e53);
    float _e59 = max(max(_e54.x, _e54.y), _e54.z);
    vec3 _e66 = (_e53 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e59) & 2139095040u))));
    float _e67 = dot(_e66, _e66);
    float _e69 = inversesqrt(max(_e67, 1.1754944e-38));
    vec3 _e70 = (_e66 * _e69);
    float _e76 = ((_e67 * _e69) * uintBitsToFloat((floatBitsToUint(_e59) & 2139095040u)));
    float _e88 = dot(_e70, vec3(-0.0, 0.70710677, 0.70710677));
    float _e95 = max(dot(_e20, _e70), 0.0);
    vec3 _e104 = (_e70 + (_e42 * inversesqrt(max(dot(_e42, _e42), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((_e28 + (((1.0 / (1.0 + (_e76 * (0.1 + (0.02 * _e76))))) * ((_e88 >= 0.8660254) ? pow(max(_e88, 0.8660254), 8.0) : 0.0)) * ((_e28 + (_e95 * vec3(0.6, 0.57, 0.56))) + (((_e95 > 0.0) ? pow(max((dot(_e20, _e104) * inversesqrt(max(dot(_e104, _e104), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

