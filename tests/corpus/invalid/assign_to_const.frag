// writing a const variable.
// E: 11:5 read-only
#version 110

const float STEP_HEIGHT = 0.125;

void main()
{
    float height = 1.0;
    height -= STEP_HEIGHT;
    STEP_HEIGHT = 0.25;
    gl_FragColor = vec4(height);
}
