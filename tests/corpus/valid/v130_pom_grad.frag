// Parallax occlusion mapping (Tatarchuk 2006): dynamic step count, textureGrad with gradients
// taken outside the loop, linear intersection between the last two samples. GLSL 1.30.
#version 130

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform int minSamples;
uniform int maxSamples;

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;

out vec4 fragColor;

void main()
{
    vec3 V = normalize(tsE);
    vec2 dx = dFdx(texCoord);
    vec2 dy = dFdy(texCoord);
    int n = int(mix(float(maxSamples), float(minSamples), V.z));
    float stepHeight = 1.0 / float(n);
    vec2 delta = V.xy * bumpScale * stepHeight / V.z;

    float rayHeight = 1.0;
    float lastRay = 1.0;
    float surface = textureGrad(normalBumpMap, texCoord, dx, dy).a;
    float lastSurface = surface;
    vec2 uv = texCoord;
    for (int i = 0; i < n; ++i) {
        if (surface >= rayHeight)
            break;
        lastRay = rayHeight;
        lastSurface = surface;
        rayHeight -= stepHeight;
        uv -= delta;
        surface = textureGrad(normalBumpMap, uv, dx, dy).a;
    }
    float a = lastRay - lastSurface;
    float b = surface - rayHeight;
    float t = a / max(a + b, 1e-5);
    vec2 hitUV = uv + delta * (1.0 - t);

    vec3 N = normalize(textureGrad(normalBumpMap, hitUV, dx, dy).rgb * 2.0 - 1.0);
    vec3 albedo = textureGrad(colorMap, hitUV, dx, dy).rgb;
    fragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
