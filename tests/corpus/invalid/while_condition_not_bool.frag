// while on an int counter.
// E: 12:12 bool
#version 120

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    int steps = 8;
    vec2 uv = texCoord;
    while (steps) {
        uv -= vec2(0.01);
        steps--;
    }
    gl_FragColor = texture2D(normalBumpMap, uv);
}
