// source: three@0.187.0 examples/jsm/shaders/DOFMipMapShader.js (DOFMipMapShader.fragmentShader)
// license: MIT
// verbatim: lines 10-31
// DOFMipMapShader.fragmentShader: depth of field from a mipmapped colour buffer (texture2D bias by depth).
// wrapper: #version 100, precision, the material defines and the built-in uniforms it uses
#version 100
precision highp float;
precision highp int;
#define HIGH_PRECISION


		uniform float focus;
		uniform float maxblur;

		uniform sampler2D tColor;
		uniform sampler2D tDepth;

		varying vec2 vUv;

		void main() {

			vec4 depth = texture2D( tDepth, vUv );

			float factor = depth.x - focus;

			vec4 col = texture2D( tColor, vUv, 2.0 * maxblur * abs( focus - depth.x ) );

			gl_FragColor = col;
			gl_FragColor.a = 1.0;

		}
