// #version after a declaration.
// E: 4:1 #version
uniform float ambient;
#version 110

void main()
{
    gl_FragColor = vec4(ambient);
}
