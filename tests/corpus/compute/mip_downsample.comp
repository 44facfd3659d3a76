#version 450
// One dispatch writes 4 mip levels of a bloom chain: each level is a storage image of an
// array, each invocation averages its footprint in the source.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D src;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D mips[4];

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = textureSize(src, 0);
    for (int level = 0; level < 4; level++) {
        int step = 2 << level;
        ivec2 q = p * step;
        if (any(greaterThanEqual(q, size))) break;
        vec4 sum = vec4(0.0);
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 2; x++)
                sum += texelFetch(src, min(q + ivec2(x, y) * (step / 2), size - 1), 0);
        imageStore(mips[level], p, sum * 0.25);
    }
}
