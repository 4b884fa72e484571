// int literal initialising a float at 1.10.
// E: 9:18 cannot convert
#version 110

uniform float ambient;

void main()
{
    float base = 1;
    gl_FragColor = vec4(base * ambient);
}
