// source: three@0.187.0 examples/jsm/shaders/TechnicolorShader.js (TechnicolorShader.fragmentShader)
// license: MIT
// verbatim: lines 10-22
// TechnicolorShader.fragmentShader: technicolor colour effect.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform sampler2D tDiffuse;
		varying vec2 vUv;

		void main() {

			vec4 tex = texture2D( tDiffuse, vec2( vUv.x, vUv.y ) );
			vec4 newTex = vec4(tex.r, (tex.g + tex.b) * .5, (tex.g + tex.b) * .5, 1.0);

			gl_FragColor = newTex;

		}
