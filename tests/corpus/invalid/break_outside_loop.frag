// break in an if, no loop around it.
// E: 11:9 break
#version 110

uniform float ambient;

void main()
{
    float level = ambient;
    if (level > 0.5) {
        break;
    }
    gl_FragColor = vec4(level);
}
