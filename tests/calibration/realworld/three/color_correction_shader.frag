// source: three@0.187.0 examples/jsm/shaders/ColorCorrectionShader.js (ColorCorrectionShader.fragmentShader)
// license: MIT
// verbatim: lines 10-24
// ColorCorrectionShader.fragmentShader: colour correction: per-channel pow, multiply and add.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform sampler2D tDiffuse;
		uniform vec3 powRGB;
		uniform vec3 mulRGB;
		uniform vec3 addRGB;

		varying vec2 vUv;

		void main() {

			gl_FragColor = texture2D( tDiffuse, vUv );
			gl_FragColor.rgb = mulRGB * pow( ( gl_FragColor.rgb + addRGB ), powRGB );

		}
