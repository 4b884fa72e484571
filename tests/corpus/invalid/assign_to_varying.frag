// writing a fragment-shader varying.
// E: 10:5 read-only
#version 110

varying vec2 texCoord;
uniform float bumpScale;

void main()
{
    texCoord += vec2(bumpScale);
    gl_FragColor = vec4(texCoord, 0.0, 1.0);
}
