// Relief mapping (Policarpo et al. 2005), linear search with an early exit and a binary
// refinement, explicit gradients, GLSL 3.30.
#version 330

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;

layout(location = 0) out vec4 fragColor;

const int LINEAR_STEPS = 20;
const int BINARY_STEPS = 8;

float surfaceHeight(vec2 uv, vec2 dx, vec2 dy)
{
    return textureGrad(normalBumpMap, uv, dx, dy).a;
}

void main()
{
    vec3 V = normalize(tsE);
    vec2 dx = dFdx(texCoord);
    vec2 dy = dFdy(texCoord);
    vec2 maxOffset = V.xy * bumpScale / V.z;
    float layer = 1.0 / float(LINEAR_STEPS);

    float height = 1.0;
    for (int i = 0; i < LINEAR_STEPS; ++i) {
        if (surfaceHeight(texCoord - maxOffset * (1.0 - height), dx, dy) >= height)
            break;
        height -= layer;
    }
    float low = height;
    float high = min(height + layer, 1.0);
    for (int i = 0; i < BINARY_STEPS; ++i) {
        float mid = 0.5 * (low + high);
        if (surfaceHeight(texCoord - maxOffset * (1.0 - mid), dx, dy) >= mid)
            low = mid;
        else
            high = mid;
    }
    vec2 uv = texCoord - maxOffset * (1.0 - low);
    vec3 N = normalize(textureGrad(normalBumpMap, uv, dx, dy).rgb * 2.0 - 1.0);
    vec3 albedo = textureGrad(colorMap, uv, dx, dy).rgb;
    fragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
