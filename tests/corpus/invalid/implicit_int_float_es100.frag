// int literal initialising a float in GLSL ES 1.00.
// E: 10:19 cannot convert
#version 100
precision mediump float;

uniform float ambient;

void main()
{
    float scale = 2;
    gl_FragColor = vec4(scale * ambient);
}
