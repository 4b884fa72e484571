// A long chain of dependent arithmetic (each line needs the previous one): filmic tone map,
// gamma and a vignette.
#version 120

uniform sampler2D colorMap;
uniform float exposure;
uniform float vignetteStrength;

varying vec2 texCoord;

vec3 filmic(vec3 x)
{
    const float A = 0.15;
    const float B = 0.50;
    const float C = 0.10;
    const float D = 0.20;
    const float E = 0.02;
    const float F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

void main()
{
    vec3 c = texture2D(colorMap, texCoord).rgb;
    c = c * exposure;
    c = filmic(c * 2.0);
    c = c / filmic(vec3(11.2));
    c = pow(c, vec3(1.0 / 2.2));
    vec2 d = texCoord - 0.5;
    float vignette = 1.0 - dot(d, d) * vignetteStrength;
    c = c * vignette;
    c = c * c * (3.0 - 2.0 * c);
    gl_FragColor = vec4(c, 1.0);
}
