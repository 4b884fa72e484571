#version 120
// Parallax mapping with offset limiting (Welsh 2004) and the N.V-scaled variant.
uniform sampler2D colorMap;
uniform sampler2D bumpMap;   // rgb = normal, a = height
uniform float scale;
uniform float bias;
uniform bool scaleByNdotV;
varying vec2 uv;
varying vec3 tsEye;
varying vec3 tsLight;

const float kAmbient = 0.15f;

void main()
{
    vec3 E = normalize(tsEye);
    float height = texture2D(bumpMap, uv).a * scale + bias;
    vec2 offset = height * E.xy;          // offset limiting: no division by E.z
    if (scaleByNdotV)
        offset *= E.z;
    vec2 shifted = uv + offset;
    vec3 N = normalize(texture2D(bumpMap, shifted).rgb * 2.0 - 1.0);
    float lit = clamp(dot(N, normalize(tsLight)), 0.0, 1.0);
    gl_FragColor = texture2D(colorMap, shifted) * (kAmbient + (1.0 - kAmbient) * lit);
}
