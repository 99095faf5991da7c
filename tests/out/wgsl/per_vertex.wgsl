struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    let _e13 = _e11.xyz;
    let _e14 = (_e8 * normal);
    let _e21 = vec3(1f);
    let _e27 = -(_e13);
    let _e28 = abs(_e27);
    let _e37 = (_e27 * (1f / max(max(max(_e28.x, _e28.y), _e28.z), 0.000000000000000000000000000000000000011754944f)));
    let _e41 = (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f)));
    let _e47 = (vec3<f32>(1f, 2f, 3f) - _e13);
    let _e48 = abs(_e47);
    let _e53 = max(max(_e48.x, _e48.y), _e48.z);
    let _e56 = (_e47 * (1f / max(_e53, 0.000000000000000000000000000000000000011754944f)));
    let _e57 = dot(_e56, _e56);
    let _e59 = inverseSqrt(max(_e57, 0.000000000000000000000000000000000000011754944f));
    let _e60 = (_e56 * _e59);
    let _e67 = max(dot(_e14, _e60), 0f);
    let _e69 = (_e60 + _e41);
    let _e86 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e88 = max(dot(_e14, _e86), 0f);
    let _e96 = (_e86 + _e41);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + ((_e53 * (_e57 * _e59)) * 0.05f))) * ((_e67 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, pow(max((dot(_e14, _e69) * inverseSqrt(max(dot(_e69, _e69), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e67 > 0f)) * _e21)))) + ((_e88 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, pow(max((dot(_e14, _e96) * inverseSqrt(max(dot(_e96, _e96), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e88 > 0f)) * vec3(0.3f)))), vec3(0f), _e21), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
