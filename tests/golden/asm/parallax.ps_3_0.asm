ps_3_0
// scaleBias c0
// heightMap s0
// normalMap s1
// colorMap s2
def c1, -1, 2, 0, 0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xyz
dcl_texcoord2 v2.xyz
dcl_2d s0
dcl_2d s1
dcl_2d s2
nrm r0.xyz, v1.xyz
texld r1.x, v0.xy, s0
mad r0.z, r1.x, c0.x, c0.y
mad r0.xy, r0.z, r0.xy, v0.xy
texld r1.xyz, r0.xy, s1
mad r1.xyz, r1.xyz, c1.y, c1.x
nrm r2.xyz, r1.xyz
nrm r1.xyz, v2.xyz
dp3_sat r0.z, r2.xyz, r1.xyz
texld r1, r0.xy, s2
mul oC0, r1, r0.z
// smcheck: 17 slots (3 texture, 14 arithmetic)
