#version 130
// Relief mapping (Policarpo et al. 2005): linear search then binary refinement.
uniform sampler2D reliefMap;
uniform sampler2D colorMap;
uniform float depthScale;
in vec2 uv;
in vec3 tsView;
out vec4 fragColor;

const int kLinearSteps = 16;
const int kBinarySteps = 6;

float depthAt(vec2 p) { return 1.0 - texture(reliefMap, p).a; }

void refine(inout vec2 lo, inout vec2 hi, inout float depthLo, inout float depthHi, vec2 start, vec2 dir)
{
    for (int i = 0; i < kBinarySteps; i++) {
        float mid = (depthLo + depthHi) * 0.5;
        vec2 p = start + dir * mid;
        if (depthAt(p) <= mid) { depthHi = mid; hi = p; }
        else { depthLo = mid; lo = p; }
    }
}

void main()
{
    vec3 V = normalize(tsView);
    vec2 dir = V.xy * depthScale / -V.z;
    float stepSize = 1.0 / float(kLinearSteps);
    float depth = 0.0, prevDepth = 0.0;
    int i = 0;
    do {
        prevDepth = depth;
        depth += stepSize;
        i++;
    } while (i < kLinearSteps && depthAt(uv + dir * depth) > depth);
    vec2 lo = uv + dir * prevDepth, hi = uv + dir * depth;
    refine(lo, hi, prevDepth, depth, uv, dir);
    fragColor = vec4(texture(colorMap, hi).rgb, 1.0);
}
