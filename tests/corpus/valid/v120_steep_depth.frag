// Steep parallax writing corrected depth (McGuire 2005: depth of the point the ray found).
#version 120
#extension GL_ARB_shader_texture_lod : require

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform float worldUnitsPerUV;
uniform vec2 depthRange;          // (near, far) of the perspective projection

varying vec2 texCoord;
varying vec3 tsE;
varying float eyeDepth;

const int MAX_STEPS = 40;

void main()
{
    vec3 V = normalize(tsE);
    float stepHeight = 1.0 / float(MAX_STEPS);
    vec2 delta = V.xy * bumpScale / (V.z * float(MAX_STEPS));
    vec2 uv = texCoord;
    float height = 1.0;
    for (int i = 0; i < MAX_STEPS; ++i) {
        if (texture2DLod(normalBumpMap, uv, 0.0).a >= height)
            break;
        height -= stepHeight;
        uv -= delta;
    }
    float rayDistance = (1.0 - height) * bumpScale * worldUnitsPerUV / V.z;
    float z = eyeDepth * (1.0 + rayDistance / length(tsE));
    float n = depthRange.x;
    float f = depthRange.y;
    gl_FragDepth = (f / (f - n)) * (1.0 - n / z);
    gl_FragColor = texture2DLod(colorMap, uv, 0.0);
}
