ps_3_0
// lightColor c0
// ambient c1
// normalBumpMap s0
// colorMap s1
def c2, -1, 2, 0, 0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xyz
dcl_2d s0
dcl_2d s1
texld r0.xyz, v0.xy, s0
mad r0.xyz, r0.xyz, c2.y, c2.x
nrm r1.xyz, r0.xyz
nrm r0.xyz, v1.xyz
texld r2, v0.xy, s1
dp3 r0.x, r1.xyz, r0.xyz
max r0.x, r0.x, c2.z
mov r1.x, c1.x
mad r0.xyz, c0.xyz, r0.x, r1.x
mul r0.xyz, r2.xyz, r0.xyz
mov r0.w, r2.w
mov oC0, r0
// smcheck: 14 slots (2 texture, 12 arithmetic)
// emit_asm: 2 legalisation slots not in that count (1 output of a value read elsewhere, 1 vec of a computed value)
