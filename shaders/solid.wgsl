// Lit solids for Salto's athlete and scene: one unit mesh (sphere or box) per draw, placed, rotated and scaled per
// instance. Normals go through the inverse scale so ellipsoids light correctly.

struct Camera {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) instance_position: vec3<f32>,
    // [w, x, y, z], unit length.
    @location(3) instance_rotation: vec4<f32>,
    @location(4) instance_scale: vec3<f32>,
    @location(5) instance_color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) world: vec3<f32>,
    @location(2) color: vec4<f32>,
};

fn rotate(q: vec4<f32>, v: vec3<f32>) -> vec3<f32> {
    let u = q.yzw;
    return v + 2.0 * cross(u, cross(u, v) + q.x * v);
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let world = in.instance_position + rotate(in.instance_rotation, in.position * in.instance_scale);
    var out: VertexOut;
    out.clip = camera.view_proj * vec4<f32>(world, 1.0);
    out.normal = rotate(in.instance_rotation, in.normal / in.instance_scale);
    out.world = world;
    out.color = in.instance_color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    let l = normalize(camera.light.xyz);
    let v = normalize(camera.eye.xyz - in.world);
    let diffuse = max(dot(n, l), 0.0);
    // Sky above, floor bounce below.
    let hemisphere = mix(vec3<f32>(0.30, 0.28, 0.26), vec3<f32>(0.55, 0.60, 0.70), 0.5 + 0.5 * n.y);
    let h = normalize(l + v);
    let specular = 0.2 * pow(max(dot(n, h), 0.0), 40.0);
    let rgb = in.color.rgb * (hemisphere + 0.7 * diffuse) + vec3<f32>(specular);
    return vec4<f32>(rgb, in.color.a);
}
