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
    uvec3 _e6 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e6.x, _e6.y), _e6.z))))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e32 = (vec3(2.5, 0.5625, -2.4375) - varying0_);
    uvec3 _e36 = (floatBitsToUint(_e32) & uvec3(2139095040u));
    vec3 _e47 = (_e32 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e36.x, _e36.y), _e36.z))))));
    vec3 _e59 = vec3(0.053125, 0.053125, 0.05);
    vec3 _e66 = (vec3(2.5, 0.5625, -1.8125) - varying0_);
    uvec3 _e70 = (floatBitsToUint(_e66) & uvec3(2139095040u));
    vec3 _e81 = (_e66 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e70.x, _e70.y), _e70.z))))));
    vec3 _e94 = (vec3(2.5, 0.5625, -1.1875) - varying0_);
    uvec3 _e98 = (floatBitsToUint(_e94) & uvec3(2139095040u));
    vec3 _e109 = (_e94 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e98.x, _e98.y), _e98.z))))));
    vec3 _e122 = (vec3(2.5, 0.5625, -0.5625) - varying0_);
    uvec3 _e126 = (floatBitsToUint(_e122) & uvec3(2139095040u));
    vec3 _e137 = (_e122 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e126.x, _e126.y), _e126.z))))));
    vec3 _e150 = (vec3(2.5, 1.1875, -2.4375) - varying0_);
    uvec3 _e154 = (floatBitsToUint(_e150) & uvec3(2139095040u));
    vec3 _e165 = (_e150 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e154.x, _e154.y), _e154.z))))));
    vec3 _e178 = (vec3(2.5, 1.1875, -1.8125) - varying0_);
    uvec3 _e182 = (floatBitsToUint(_e178) & uvec3(2139095040u));
    vec3 _e193 = (_e178 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e182.x, _e182.y), _e182.z))))));
    vec3 _e206 = (vec3(2.5, 1.1875, -1.1875) - varying0_);
    uvec3 _e210 = (floatBitsToUint(_e206) & uvec3(2139095040u));
    vec3 _e221 = (_e206 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e210.x, _e210.y), _e210.z))))));
    vec3 _e234 = (vec3(2.5, 1.1875, -0.5625) - varying0_);
    uvec3 _e238 = (floatBitsToUint(_e234) & uvec3(2139095040u));
    vec3 _e249 = (_e234 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e238.x, _e238.y), _e238.z))))));
    vec3 _e262 = (vec3(2.5, 1.8125, -2.4375) - varying0_);
    uvec3 _e266 = (floatBitsToUint(_e262) & uvec3(2139095040u));
    vec3 _e277 = (_e262 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e266.x, _e266.y), _e266.z))))));
    vec3 _e290 = (vec3(2.5, 1.8125, -1.8125) - varying0_);
    uvec3 _e294 = (floatBitsToUint(_e290) & uvec3(2139095040u));
    vec3 _e305 = (_e290 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e294.x, _e294.y), _e294.z))))));
    vec3 _e318 = (vec3(2.5, 1.8125, -1.1875) - varying0_);
    uvec3 _e322 = (floatBitsToUint(_e318) & uvec3(2139095040u));
    vec3 _e333 = (_e318 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e322.x, _e322.y), _e322.z))))));
    vec3 _e346 = (vec3(2.5, 1.8125, -0.5625) - varying0_);
    uvec3 _e350 = (floatBitsToUint(_e346) & uvec3(2139095040u));
    vec3 _e361 = (_e346 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e350.x, _e350.y), _e350.z))))));
    vec3 _e374 = (vec3(2.5, 2.4375, -2.4375) - varying0_);
    uvec3 _e378 = (floatBitsToUint(_e374) & uvec3(2139095040u));
    vec3 _e389 = (_e374 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e378.x, _e378.y), _e378.z))))));
    vec3 _e402 = (vec3(2.5, 2.4375, -1.8125) - varying0_);
    uvec3 _e406 = (floatBitsToUint(_e402) & uvec3(2139095040u));
    vec3 _e417 = (_e402 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e406.x, _e406.y), _e406.z))))));
    vec3 _e430 = (vec3(2.5, 2.4375, -1.1875) - varying0_);
    uvec3 _e434 = (floatBitsToUint(_e430) & uvec3(2139095040u));
    vec3 _e445 = (_e430 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e434.x, _e434.y), _e434.z))))));
    vec3 _e458 = (vec3(2.5, 2.4375, -0.5625) - varying0_);
    uvec3 _e462 = (floatBitsToUint(_e458) & uvec3(2139095040u));
    vec3 _e473 = (_e458 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e462.x, _e462.y), _e462.z))))));
    _fs2p_location0 = vec4(clamp(((((((((((((((((vec3(0.005) + (max(dot(_e22, (_e47 * inversesqrt(max(dot(_e47, _e47), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e81 * inversesqrt(max(dot(_e81, _e81), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e109 * inversesqrt(max(dot(_e109, _e109), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e137 * inversesqrt(max(dot(_e137, _e137), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e165 * inversesqrt(max(dot(_e165, _e165), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e193 * inversesqrt(max(dot(_e193, _e193), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e221 * inversesqrt(max(dot(_e221, _e221), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e249 * inversesqrt(max(dot(_e249, _e249), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e277 * inversesqrt(max(dot(_e277, _e277), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e305 * inversesqrt(max(dot(_e305, _e305), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e333 * inversesqrt(max(dot(_e333, _e333), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e361 * inversesqrt(max(dot(_e361, _e361), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e389 * inversesqrt(max(dot(_e389, _e389), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e417 * inversesqrt(max(dot(_e417, _e417), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e445 * inversesqrt(max(dot(_e445, _e445), 1.1754944e-38)))), 0.0) * _e59)) + (max(dot(_e22, (_e473 * inversesqrt(max(dot(_e473, _e473), 1.1754944e-38)))), 0.0) * _e59)), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

