ps_3_0
// normalMap s0
// colorMap s1
def c0, -1, 2, 0, 0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xyz
dcl_2d s0
dcl_2d s1
texld r0.xyz, v0.xy, s0
mad r0.xyz, r0.xyz, c0.y, c0.x
nrm r1.xyz, r0.xyz
nrm r0.xyz, v1.xyz
dp3_sat r0.x, r1.xyz, r0.xyz
texld r1, v0.xy, s1
mul oC0, r1, r0.x
// smcheck: 11 slots (2 texture, 9 arithmetic)
