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
    vec3 _e30 = (vec3(2.5, 0.5625, -2.4375) - varying0_);
    vec3 _e31 = abs(_e30);
    vec3 _e43 = (_e30 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e31.x, _e31.y), _e31.z)) & 2139095040u))));
    vec3 _e55 = vec3(0.053125, 0.053125, 0.05);
    vec3 _e62 = (vec3(2.5, 0.5625, -1.8125) - varying0_);
    vec3 _e63 = abs(_e62);
    vec3 _e75 = (_e62 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e63.x, _e63.y), _e63.z)) & 2139095040u))));
    vec3 _e88 = (vec3(2.5, 0.5625, -1.1875) - varying0_);
    vec3 _e89 = abs(_e88);
    vec3 _e101 = (_e88 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e89.x, _e89.y), _e89.z)) & 2139095040u))));
    vec3 _e114 = (vec3(2.5, 0.5625, -0.5625) - varying0_);
    vec3 _e115 = abs(_e114);
    vec3 _e127 = (_e114 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e115.x, _e115.y), _e115.z)) & 2139095040u))));
    vec3 _e140 = (vec3(2.5, 1.1875, -2.4375) - varying0_);
    vec3 _e141 = abs(_e140);
    vec3 _e153 = (_e140 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e141.x, _e141.y), _e141.z)) & 2139095040u))));
    vec3 _e166 = (vec3(2.5, 1.1875, -1.8125) - varying0_);
    vec3 _e167 = abs(_e166);
    vec3 _e179 = (_e166 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e167.x, _e167.y), _e167.z)) & 2139095040u))));
    vec3 _e192 = (vec3(2.5, 1.1875, -1.1875) - varying0_);
    vec3 _e193 = abs(_e192);
    vec3 _e205 = (_e192 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e193.x, _e193.y), _e193.z)) & 2139095040u))));
    vec3 _e218 = (vec3(2.5, 1.1875, -0.5625) - varying0_);
    vec3 _e219 = abs(_e218);
    vec3 _e231 = (_e218 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e219.x, _e219.y), _e219.z)) & 2139095040u))));
    vec3 _e244 = (vec3(2.5, 1.8125, -2.4375) - varying0_);
    vec3 _e245 = abs(_e244);
    vec3 _e257 = (_e244 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e245.x, _e245.y), _e245.z)) & 2139095040u))));
    vec3 _e270 = (vec3(2.5, 1.8125, -1.8125) - varying0_);
    vec3 _e271 = abs(_e270);
    vec3 _e283 = (_e270 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e271.x, _e271.y), _e271.z)) & 2139095040u))));
    vec3 _e296 = (vec3(2.5, 1.8125, -1.1875) - varying0_);
    vec3 _e297 = abs(_e296);
    vec3 _e309 = (_e296 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e297.x, _e297.y), _e297.z)) & 2139095040u))));
    vec3 _e322 = (vec3(2.5, 1.8125, -0.5625) - varying0_);
    vec3 _e323 = abs(_e322);
    vec3 _e335 = (_e322 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e323.x, _e323.y), _e323.z)) & 2139095040u))));
    vec3 _e348 = (vec3(2.5, 2.4375, -2.4375) - varying0_);
    vec3 _e349 = abs(_e348);
    vec3 _e361 = (_e348 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e349.x, _e349.y), _e349.z)) & 2139095040u))));
    vec3 _e374 = (vec3(2.5, 2.4375, -1.8125) - varying0_);
    vec3 _e375 = abs(_e374);
    vec3 _e387 = (_e374 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e375.x, _e375.y), _e375.z)) & 2139095040u))));
    vec3 _e400 = (vec3(2.5, 2.4375, -1.1875) - varying0_);
    vec3 _e401 = abs(_e400);
    vec3 _e413 = (_e400 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e401.x, _e401.y), _e401.z)) & 2139095040u))));
    vec3 _e426 = (vec3(2.5, 2.4375, -0.5625) - varying0_);
    vec3 _e427 = abs(_e426);
    vec3 _e439 = (_e426 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e427.x, _e427.y), _e427.z)) & 2139095040u))));
    _fs2p_location0 = vec4(clamp(((((((((((((((((vec3(0.005) + (max(dot(_e20, (_e43 * inversesqrt(max(dot(_e43, _e43), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e75 * inversesqrt(max(dot(_e75, _e75), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e101 * inversesqrt(max(dot(_e101, _e101), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e127 * inversesqrt(max(dot(_e127, _e127), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e153 * inversesqrt(max(dot(_e153, _e153), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e179 * inversesqrt(max(dot(_e179, _e179), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e205 * inversesqrt(max(dot(_e205, _e205), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e231 * inversesqrt(max(dot(_e231, _e231), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e257 * inversesqrt(max(dot(_e257, _e257), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e283 * inversesqrt(max(dot(_e283, _e283), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e309 * inversesqrt(max(dot(_e309, _e309), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e335 * inversesqrt(max(dot(_e335, _e335), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e361 * inversesqrt(max(dot(_e361, _e361), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e387 * inversesqrt(max(dot(_e387, _e387), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e413 * inversesqrt(max(dot(_e413, _e413), 1.1754944e-38)))), 0.0) * _e55)) + (max(dot(_e20, (_e439 * inversesqrt(max(dot(_e439, _e439), 1.1754944e-38)))), 0.0) * _e55)), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

