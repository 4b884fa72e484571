// Rim light, soft specular and a hemispheric sky term: smoothstep/pow-heavy shading.
#version 120

uniform vec3 rimColor;
uniform vec3 skyColor;
uniform vec3 groundColor;
uniform float rimPower;
uniform float glossiness;

varying vec3 worldNormal;
varying vec3 worldPosition;
varying vec3 eyePosition;

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 V = normalize(eyePosition - worldPosition);
    float NdotV = clamp(dot(N, V), 0.0, 1.0);
    float rim = pow(1.0 - NdotV, rimPower);
    rim = smoothstep(0.2, 0.8, rim);
    vec3 L = normalize(vec3(0.5, 1.0, 0.25));
    vec3 H = normalize(L + V);
    float spec = pow(clamp(dot(N, H), 0.0, 1.0), exp2(glossiness * 10.0 + 1.0));
    spec = smoothstep(0.4, 0.6, spec);
    float hemi = N.y * 0.5 + 0.5;
    vec3 sky = mix(groundColor, skyColor, smoothstep(0.0, 1.0, hemi));
    gl_FragColor = vec4(sky + rim * rimColor + vec3(spec), 1.0);
}
