ps_3_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMapSize c3
// normalBumpMap s0
// colorMap s1
def c4, -50, 60, 0, 1
def c5, -1, 2, 0.5, 0
defi i0, 255, 0, 0, 0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xyz
dcl_texcoord2 v2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, v1.xyz
mul r1.xy, v0.xy, c3.xy
dsx r1.zw, r1.xxxy
dsy r1.xy, r1.xy
dp2add r0.w, r1.zw, r1.zw, c4.z
dp2add r1.x, r1.xy, r1.xy, c4.z
max r0.w, r0.w, r1.x
log r0.w, r0.w
mul r0.w, c5.z, r0.w
max r0.w, r0.w, c4.z
mad r1.x, r0.z, c4.x, c4.y
frc r1.y, r1.x
add r1.x, r1.x, -r1.y
rcp r1.y, r1.x
mul r1.zw, r0.xxxy, c0.x
mul r0.x, r0.z, r1.x
rcp r0.x, r0.x
mul r1.zw, r1.zzzw, r0.x
mov r0.xy, v0.xy
mov r0.z, c4.w
mov r3.xy, v0.xy
mov r3.w, r0.w
texldl r2, r3, s0
mov r3.x, c4.z
rep i0
  add r3.y, r2.w, -r0.z
  cmp r3.y, r3.y, c4.w, c4.z
  add r3.z, r3.x, -r1.x
  cmp r3.z, r3.z, c4.w, c4.z
  max r3.y, r3.y, r3.z
  break_ne r3.y, -r3.y
  add r0.z, r0.z, -r1.y
  add r0.xy, r0.xy, -r1.zw
  texldl r2, r0, s0
  add r3.x, r3.x, c4.w
endrep
mad r1.xyz, r2.xyz, c5.y, c5.x
nrm r2.xyz, r1.xyz
texldl r0, r0, s1
nrm r1.xyz, v2.xyz
dp3 r1.x, r2.xyz, r1.xyz
max r1.x, r1.x, c4.z
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 67 slots (6 texture, 61 arithmetic)
// emit_asm: 1 legalisation slots not in that count (1 output of a value read elsewhere, 1 texld coordinate, 1 vec of a computed value, -2 LOD already in .w)
