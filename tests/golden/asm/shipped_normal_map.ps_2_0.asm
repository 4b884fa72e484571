ps_2_0
// lightColor c0
// ambient c1
// normalBumpMap s0
// colorMap s1
def c2, -1, 2, 0, 0
dcl t0.xy
dcl t1.xyz
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
texld r1, t0, s1
mad r0.xyz, r0, c2.y, c2.x
nrm r2.xyz, r0
nrm r0.xyz, t1
dp3 r0.x, r2, r0
max r0.x, r0.x, c2.z
mov r2.x, c1.x
mad r0.xyz, c0, r0.x, r2.x
mul r0.xyz, r1, r0
mov r0.w, r1.w
mov oC0, r0
// smcheck: 15 slots (2 texture, 13 arithmetic)
// emit_asm: 1 legalisation slots not in that count (1 vec of a computed value)
