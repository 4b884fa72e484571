// mix(vec3, vec3, bool) before GLSL 1.30.
// E: 12:18 no matching overload
#version 120

uniform vec3 lightColor;
uniform vec3 shadowColor;
varying vec3 tsL;

void main()
{
    bool lit = tsL.z > 0.0;
    vec3 color = mix(shadowColor, lightColor, lit);
    gl_FragColor = vec4(color, 1.0);
}
