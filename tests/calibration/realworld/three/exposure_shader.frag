// source: three@0.187.0 examples/jsm/shaders/ExposureShader.js (ExposureShader.fragmentShader)
// license: MIT
// verbatim: lines 10-23
// ExposureShader.fragmentShader: exposure adjustment.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float exposure;

		uniform sampler2D tDiffuse;

		varying vec2 vUv;

		void main() {

			gl_FragColor = texture2D( tDiffuse, vUv );
			gl_FragColor.rgb *= exposure;

		}
