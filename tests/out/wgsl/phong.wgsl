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
    let _e27 = -(_e13);
    let _e28 = abs(_e27);
    let _e37 = (_e27 * (1f / max(max(max(_e28.x, _e28.y), _e28.z), 0.000000000000000000000000000000000000011754944f)));
    let _e41 = (_e37 * inverseSqrt(max(dot(_e37, _e37), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = (vec3(2f) - _e13);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e54 = (_e45 * (1f / max(_e51, 0.000000000000000000000000000000000000011754944f)));
    let _e55 = dot(_e54, _e54);
    let _e57 = inverseSqrt(max(_e55, 0.000000000000000000000000000000000000011754944f));
    let _e58 = (_e54 * _e57);
    let _e60 = (_e51 * (_e55 * _e57));
    let _e66 = max(dot(_e14, _e58), 0f);
    let _e86 = max(dot(_e14, vec3<f32>(-0.6666667f, 0.6666667f, 0.33333334f)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (_e60 * (0.02f * _e60)))) * ((_e66 * vec3<f32>(0.6f, 0.3f, 0.6f)) + (select(0f, pow(max(dot(reflect(-(_e58), _e14), _e41), 0.000000000000000000000000000000000000011754944f), 20f), (_e66 > 0f)) * vec3(0.9f))))) + ((_e86 * vec3<f32>(0.18f, 0.09f, 0.18f)) + (select(0f, pow(max(dot(reflect(vec3<f32>(0.6666667f, -0.6666667f, -0.33333334f), _e14), _e41), 0.000000000000000000000000000000000000011754944f), 20f), (_e86 > 0f)) * vec3(0.54f)))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
