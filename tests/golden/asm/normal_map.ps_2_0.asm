ps_2_0
// normalMap s0
// colorMap s1
def c0, -1, 2, 0, 0
dcl t0.xy
dcl t1.xyz
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
mad r0.xyz, r0, c0.y, c0.x
nrm r1.xyz, r0
nrm r0.xyz, t1
dp3_sat r0.x, r1, r0
texld r1, t0, s1
mul r0, r1, r0.x
mov oC0, r0
// smcheck: 12 slots (2 texture, 10 arithmetic)
