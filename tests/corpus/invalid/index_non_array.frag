// subscript on a float.
// E: 10:19 index
#version 110

uniform float bumpScale;

void main()
{
    float scale = bumpScale;
    float first = scale[0];
    gl_FragColor = vec4(first);
}
