// a struct member that does not exist.
// E: 14:31 field
#version 110

struct Light {
    vec3 direction;
    vec3 color;
};

uniform Light light;

void main()
{
    gl_FragColor = vec4(light.colour, 1.0);
}
