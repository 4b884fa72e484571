// component .z of a vec2.
// E: 9:24 swizzle
#version 110

varying vec2 texCoord;

void main()
{
    float w = texCoord.z;
    gl_FragColor = vec4(w);
}
