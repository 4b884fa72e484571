// source: three@0.187.0 examples/jsm/postprocessing/BloomPass.js (fragmentShader template at line 219)
// license: MIT
// verbatim: lines 10-23
// BloomPass combine: add the blurred bloom with strength.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float strength;

		uniform sampler2D tDiffuse;

		varying vec2 vUv;

		void main() {

			vec4 texel = texture2D( tDiffuse, vUv );
			gl_FragColor = strength * texel;

		}
