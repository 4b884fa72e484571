// a character that is not GLSL.
// E: 9:30 unexpected character
#version 110

uniform float bumpScale;

void main()
{
    float offset = bumpScale @ 0.5;
    gl_FragColor = vec4(offset);
}
