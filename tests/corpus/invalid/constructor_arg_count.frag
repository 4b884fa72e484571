// vec3 constructor with four scalars.
// E: 9:18 too many arguments
#version 110

uniform float ambient;

void main()
{
    vec3 color = vec3(ambient, ambient, ambient, 1.0);
    gl_FragColor = vec4(color, 1.0);
}
