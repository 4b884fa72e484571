# pre-commit hook: check the staged fragment shaders against their D3D9 profiles (docs/ci.md).
# A project's [tool.smcheck] / smcheck.toml settings apply; pre-commit names the files, so
# 'exclude' in that configuration also skips them.
- id: smcheck
  name: smcheck budget
  description: Check that GLSL fragment shaders fit their Direct3D 9 pixel-shader profile.
  entry: smcheck budget
  language: python
  files: '\.(frag|fs|glsl)$'
  require_serial: true
