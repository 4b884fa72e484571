// source: pixi-filters@6.1.5 lib/multi-color-replace/multi-color-replace2.mjs (the exported GLSL string, JSON-unescaped)
// license: MIT
// verbatim: lines 8-10, lines 12-46
// multi-colour replace (loop over MAX_COLORS colours).
// wrapper: #version 330 (PixiJS compiles these GLSL ES 3.00 filter sources with #version 300 es)
// placeholder: ${MAX_COLORS} = 3 (maxColors defaults to the number of replacements; 3 here) (substituted lines are not verbatim)
#version 330
in vec2 vTextureCoord;
out vec4 finalColor;

const int MAX_COLORS = 3;

uniform sampler2D uTexture;
uniform vec3 uOriginalColors[MAX_COLORS];
uniform vec3 uTargetColors[MAX_COLORS];
uniform float uTolerance;

void main(void)
{
    finalColor = texture(uTexture, vTextureCoord);

    float alpha = finalColor.a;
    if (alpha < 0.0001)
    {
      return;
    }

    vec3 color = finalColor.rgb / alpha;

    for(int i = 0; i < MAX_COLORS; i++)
    {
      vec3 origColor = uOriginalColors[i];
      if (origColor.r < 0.0)
      {
        break;
      }
      vec3 colorDiff = origColor - color;
      if (length(colorDiff) < uTolerance)
      {
        vec3 targetColor = uTargetColors[i];
        finalColor = vec4((targetColor + colorDiff) * alpha, alpha);
        return;
      }
    }
}
