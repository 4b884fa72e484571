// a GLSL version that does not exist.
// E: 3:10 version
#version 200

void main()
{
    gl_FragColor = vec4(1.0);
}
