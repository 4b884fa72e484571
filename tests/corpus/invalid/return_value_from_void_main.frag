// main returns a value.
// E: 10:5 void
#version 110

uniform float ambient;

void main()
{
    gl_FragColor = vec4(ambient);
    return 1.0;
}
