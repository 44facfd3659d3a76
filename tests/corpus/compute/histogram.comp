#version 450
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(set = 0, binding = 1, std430) buffer Hist { uint bins[256]; } hist;
shared uint local_bins[256];
void main() { local_bins[gl_LocalInvocationIndex] = 0u; barrier(); vec3 c = texelFetch(hdr, ivec2(gl_GlobalInvocationID.xy), 0).rgb; float lum = dot(c, vec3(0.2126, 0.7152, 0.0722));
 uint bin = lum < 1e-4 ? 0u : uint(clamp((log2(lum) + 10.0) / 12.0 * 254.0 + 1.0, 1.0, 255.0)); atomicAdd(local_bins[bin], 1u); barrier(); atomicAdd(hist.bins[gl_LocalInvocationIndex], local_bins[gl_LocalInvocationIndex]); }
