// Environment reflection from a cube map with a Schlick Fresnel term.
#version 110

uniform samplerCube environmentMap;
uniform sampler2D colorMap;
uniform float reflectivity;

varying vec2 texCoord;
varying vec3 worldNormal;
varying vec3 worldPosition;
varying vec3 eyePosition;

float schlick(float cosTheta, float f0)
{
    return f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 I = normalize(worldPosition - eyePosition);
    vec3 R = reflect(I, N);
    vec3 reflected = textureCube(environmentMap, R).rgb;
    vec3 base = texture2D(colorMap, texCoord).rgb;
    float fresnel = schlick(max(dot(-I, N), 0.0), reflectivity);
    gl_FragColor = vec4(mix(base, reflected, fresnel), 1.0);
}
