ps_2_x
// scaleBias c0
// heightMap s0
// normalMap s1
// colorMap s2
def c1, -1, 2, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
dcl_2d s2
nrm r0.xyz, t1
texld r1, t0, s0
mad r0.z, r1.x, c0.x, c0.y
mad r0.xy, r0.z, r0, t0
texld r1, r0, s1
mad r1.xyz, r1, c1.y, c1.x
nrm r2.xyz, r1
nrm r1.xyz, t2
dp3_sat r0.z, r2, r1
texld r1, r0, s2
mul r0, r1, r0.z
mov oC0, r0
// smcheck: 18 slots (3 texture, 15 arithmetic)
