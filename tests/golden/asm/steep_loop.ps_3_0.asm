ps_3_0
// heightScale c0
// heightMap s0
// colorMap s1
def c1, -52, 60, 1, 0
defi i0, 60, 0, 0, 0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, v1.xyz
dsx r1.xy, v0.xy
dsy r1.zw, v0.xxxy
mov_sat r0.w, r0.z
mad r2.x, r0.w, c1.x, c1.y
mul r0.w, r0.w, c1.x
frc r0.w, r0.w
add r0.w, r2.x, -r0.w
rcp r2.x, r0.w
mul r2.yz, r0.xxy, c0.x
mul r2.w, r0.w, r0.z
rcp r2.w, r2.w
texldd r0.x, v0.xy, s0, r1.xy, r1.zw
mov r0.yz, v0.xxy
mov r0.w, c1.z
rep i0
  break_ge r0.x, r0.w
  add r0.w, r0.w, -r2.x
  mad r0.yz, r2.yyz, -r2.w, r0.yyz
  texldd r0.x, r0.yz, s0, r1.xy, r1.zw
endrep
texldd oC0, r0.yz, s1, r1.xy, r1.zw
// smcheck: 38 slots (3 texture, 35 arithmetic)
