// source: three@0.187.0 examples/jsm/shaders/BokehShader2.js (BokehDepthShader.fragmentShader)
// license: MIT
// verbatim: lines 10-22
// BokehDepthShader.fragmentShader: bokeh depth pre-pass: writes linear depth.
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float mNear;
		uniform float mFar;

		varying float vViewZDepth;

		void main() {

			float color = 1.0 - smoothstep( mNear, mFar, vViewZDepth );
			gl_FragColor = vec4( vec3( color ), 1.0 );

		}
