// source: three@0.187.0 examples/jsm/shaders/CopyShader.js (CopyShader.fragmentShader)
// license: MIT
// verbatim: lines 10-24
// CopyShader.fragmentShader: copy a texture with opacity.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float opacity;

		uniform sampler2D tDiffuse;

		varying vec2 vUv;

		void main() {

			vec4 texel = texture2D( tDiffuse, vUv );
			gl_FragColor = opacity * texel;


		}
