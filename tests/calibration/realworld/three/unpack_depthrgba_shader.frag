// source: three@0.187.0 examples/jsm/shaders/UnpackDepthRGBAShader.js (UnpackDepthRGBAShader.fragmentShader)
// license: MIT
// verbatim: lines 10-32
// UnpackDepthRGBAShader.fragmentShader: unpack RGBA-encoded depth to grey.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float opacity;

		uniform sampler2D tDiffuse;

		varying vec2 vUv;

		void main() {

			float depth = texture2D( tDiffuse, vUv ).r;

			#ifdef USE_REVERSED_DEPTH_BUFFER

				gl_FragColor = vec4( vec3( depth ), opacity );

			#else

				gl_FragColor = vec4( vec3( 1.0 - depth ), opacity );

			#endif

		}
