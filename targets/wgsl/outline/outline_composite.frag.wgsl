struct OutlineUniforms {
    color: vec4<f32>,
}

var<private> out_color: vec4<f32>;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;
var<private> gl_FragCoord_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;

fn main_1() {
    let _e6 = gl_FragCoord_1;
    let _e9 = textureLoad(outline_mask, vec2<i32>(_e6.xy), 0i);
    out_color = _e9;
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_color;
    return _e3;
}
