// Distance fog with a compile-time switch between linear and exp2 fog, GLSL ES 1.00.
#version 100
precision highp float;

uniform sampler2D colorMap;
uniform vec3 fogColor;
uniform float fogDensity;
uniform float fogStart;
uniform float fogEnd;

varying vec2 texCoord;
varying float eyeDepth;

#define FOG_EXP2 1

float fogFactor(float z)
{
#ifdef FOG_LINEAR
    return clamp((fogEnd - z) / (fogEnd - fogStart), 0.0, 1.0);
#elif defined(FOG_EXP2)
    const float LOG2E = 1.442695;
    float d = fogDensity * z;
    return clamp(exp2(-d * d * LOG2E), 0.0, 1.0);
#else
    return 1.0;
#endif
}

void main()
{
    vec4 color = texture2D(colorMap, texCoord);
    gl_FragColor = vec4(mix(fogColor, color.rgb, fogFactor(eyeDepth)), color.a);
}
