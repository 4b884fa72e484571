// source: three@0.187.0 examples/jsm/shaders/GTAOShader.js (GTAOBlendShader.fragmentShader)
// license: MIT
// verbatim: lines 10-18
// GTAOBlendShader.fragmentShader: GTAO blend pass: AO times intensity onto the scene.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION

		uniform float intensity;
		uniform sampler2D tDiffuse;
		varying vec2 vUv;

		void main() {
			vec4 texel = texture2D( tDiffuse, vUv );
			gl_FragColor = vec4(mix(vec3(1.), texel.rgb, intensity), texel.a);
		}
