// source: three@0.187.0 examples/jsm/shaders/BasicShader.js (BasicShader.fragmentShader)
// license: MIT
// verbatim: lines 10-16
// BasicShader.fragmentShader: trivial constant-colour fragment shader.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		void main() {

			gl_FragColor = vec4( 1.0, 0.0, 0.0, 0.5 );

		}
