// writing a uniform.
// E: 10:5 read-only
#version 110

uniform float bumpScale;
varying vec2 texCoord;

void main()
{
    bumpScale = bumpScale * 0.5;
    gl_FragColor = vec4(texCoord * bumpScale, 0.0, 1.0);
}
