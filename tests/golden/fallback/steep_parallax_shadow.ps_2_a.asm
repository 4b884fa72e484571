ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 38, -2, -3, -4
def c5, -5, -6, -7, -8
def c6, -0.9736862182617188, -0.9473724365234375, -0.9210586547851562, -0.894744873046875
def c7, -0.8684310913085938, -0.8421173095703125, -0.8158035278320312, -0.78948974609375
def c8, -9, -0.7631759643554688, -10, -0.7368621826171875
def c9, -11, -0.7105484008789062, -12, -0.684234619140625
def c10, -13, -0.6579208374023438, -14, -0.6316070556640625
def c11, -15, -0.6052932739257812, -16, -0.5789794921875
def c12, -17, -0.5526657104492188, -18, -0.5263519287109375
def c13, -19, -0.5000381469726562, -20, -0.473724365234375
def c14, -21, -0.44741058349609375, -22, -0.4210968017578125
def c15, -23, -0.39478302001953125, -24, -0.36846923828125
def c16, -25, -0.34215545654296875, -26, -0.3158416748046875
def c17, -27, -0.28952789306640625, -28, -0.263214111328125
def c18, -29, -0.23689842224121094, -30, -0.21058273315429688
def c19, -31, -0.1842670440673828, -32, -0.15795135498046875
def c20, -33, -0.1316356658935547, -34, -0.10531997680664062
def c21, -35, -0.07900428771972656, -36, -0.0526885986328125
def c22, -37, -0.026372909545898438, -38, 13
def c23, 0.0076923370361328125, -0.9923095703125, 0.08461570739746094, -0.9153823852539062
def c24, 0.16153907775878906, -0.8384628295898438, 0.2384624481201172, 3
def c25, -0.76153564453125, 0.3153839111328125, 4, -0.6846160888671875
def c26, 0.3923072814941406, 5, -0.607696533203125, 0.46923065185546875
def c27, 6, -0.5307693481445312, 0.5461578369140625, 7
def c28, -0.4538421630859375, 0.623077392578125, 8, -0.376922607421875
def c29, 0.6999969482421875, 9, -0.3000030517578125, 0.77691650390625
def c30, 10, -0.22308349609375, 0.8538360595703125, 11
def c31, -0.1461639404296875, 0.930755615234375, 12, -0.069244384765625
def c32, 1.0076751708984375, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mul r0.xy, r1.xy, r1.z
dsx r0.zw, t0.xxxy
dsy r1.xy, t0.xy
add r1.zw, t0.xxxy, -r0.xxxy
mad r2.xy, r0.xy, c4.y, t0.xy
mad r2.zw, r0.xxxy, c4.z, t0.xxxy
mad r3.xy, r0.xy, c4.w, t0.xy
mad r3.zw, r0.xxxy, c5.x, t0.xxxy
mad r4.xy, r0.xy, c5.y, t0.xy
mad r4.zw, r0.xxxy, c5.z, t0.xxxy
mad r5.xy, r0.xy, c5.w, t0.xy
mov r7.xy, r0.zw
texldd r6, t0, s0, r7, r1
mov r8.xy, r1.zw
mov r9.xy, r0.zw
texldd r7, r8, s0, r9, r1
mov r9.xy, r0.zw
texldd r8, r2, s0, r9, r1
mov r10.xy, r2.zw
mov r11.xy, r0.zw
texldd r9, r10, s0, r11, r1
mov r11.xy, r0.zw
texldd r10, r3, s0, r11, r1
mov r12.xy, r3.zw
mov r13.xy, r0.zw
texldd r11, r12, s0, r13, r1
mov r13.xy, r0.zw
texldd r12, r4, s0, r13, r1
mov r14.xy, r4.zw
mov r15.xy, r0.zw
texldd r13, r14, s0, r15, r1
mov r15.xy, r0.zw
texldd r14, r5, s0, r15, r1
nrm r15.xyz, t2.xyz
add r15.w, r6.w, c3.z
cmp r6, r15.w, r6, r7
cmp r1.zw, r15.w, t0.xxxy, r1.zzzw
add r5.z, r7.w, c6.x
cmp r5.z, r5.z, c3.x, c3.y
cmp r15.w, r15.w, c3.x, r5.z
cmp r6, -r15.w, r6, r8
cmp r1.zw, -r15.w, r1.zzzw, r2.xxxy
add r2.x, r8.w, c6.y
cmp r15.w, r2.x, c3.x, r15.w
cmp r6, -r15.w, r6, r9
cmp r1.zw, -r15.w, r1.zzzw, r2.zzzw
add r5.z, r9.w, c6.z
cmp r15.w, r5.z, c3.x, r15.w
cmp r2, -r15.w, r6, r10
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r10.w, c6.w
cmp r15.w, r3.x, c3.x, r15.w
cmp r2, -r15.w, r2, r11
cmp r1.zw, -r15.w, r1.zzzw, r3.zzzw
add r5.z, r11.w, c7.x
cmp r15.w, r5.z, c3.x, r15.w
cmp r2, -r15.w, r2, r12
cmp r1.zw, -r15.w, r1.zzzw, r4.xxxy
add r4.x, r12.w, c7.y
cmp r15.w, r4.x, c3.x, r15.w
cmp r2, -r15.w, r2, r13
cmp r1.zw, -r15.w, r1.zzzw, r4.zzzw
add r5.z, r13.w, c7.z
cmp r15.w, r5.z, c3.x, r15.w
cmp r2, -r15.w, r2, r14
cmp r1.zw, -r15.w, r1.zzzw, r5.xxxy
add r3.x, r14.w, c7.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c8.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c8.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c8.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c8.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c9.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c9.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c9.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c9.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c10.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c10.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c10.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c10.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c11.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c11.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c11.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c11.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c12.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c12.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c12.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c12.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c13.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c13.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c13.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c13.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c14.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c14.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c14.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c14.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c15.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c15.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c15.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c15.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c16.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c16.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c16.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c16.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c17.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c17.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c17.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c17.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c18.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c18.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c18.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c18.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c19.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c19.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c19.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c19.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c20.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c20.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c20.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c20.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c21.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c21.y
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c21.z, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c21.w
cmp r15.w, r3.x, c3.x, r15.w
mad r3.xy, r0.xy, c22.x, t0.xy
mov r5.xy, r0.zw
texldd r4, r3, s0, r5, r1
cmp r2, -r15.w, r2, r4
cmp r1.zw, -r15.w, r1.zzzw, r3.xxxy
add r3.x, r4.w, c22.y
cmp r15.w, r3.x, c3.x, r15.w
mad r0.xy, r0.xy, c22.z, t0.xy
mov r4.xy, r0.zw
texldd r3, r0, s0, r4, r1
cmp r2, -r15.w, r2, r3
cmp r0.xy, -r15.w, r1.zw, r0.xy
mad r3.xyz, r2.xyz, c3.w, c3.z
nrm r4.xyz, r3.xyz
mov r5.xy, r0.zw
texldd r3, r0, s1, r5, r1
dp3 r15.w, r4.xyz, r15.xyz
max r15.w, r15.w, c3.x
mul r1.zw, r15.xxxy, c0.x
mul r15.x, r15.z, c22.w
rcp r15.x, r15.x
mul r1.zw, r1.zzzw, r15.x
add r15.x, r2.w, c23.x
add r15.y, r2.w, -r15.x
add r15.z, r2.w, c23.y
cmp r15.z, r15.z, c3.x, c3.y
cmp r15.y, r15.y, c3.x, r15.z
add r15.z, r2.w, c23.z
add r4.xy, r0.xy, r1.zw
mov r5.xy, r0.zw
texldd r4, r4, s0, r5, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r2.w, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c23.w
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c24.x
mad r4.yz, r1.zzw, c3.w, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c24.y
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c24.z
mad r5.yz, r1.zzw, c24.w, r0.xxy
mov r6.xy, r5.yz
mov r7.xy, r0.zw
texldd r4, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r5.x, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c25.x
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c25.y
mad r4.yz, r1.zzw, c25.z, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c25.w
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c26.x
mad r5.yz, r1.zzw, c26.y, r0.xxy
mov r6.xy, r5.yz
mov r7.xy, r0.zw
texldd r4, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r5.x, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c26.z
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c26.w
mad r4.yz, r1.zzw, c27.x, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c27.y
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c27.z
mad r5.yz, r1.zzw, c27.w, r0.xxy
mov r6.xy, r5.yz
mov r7.xy, r0.zw
texldd r4, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r5.x, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c28.x
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c28.y
mad r4.yz, r1.zzw, c28.z, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c28.w
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c29.x
mad r5.yz, r1.zzw, c29.y, r0.xxy
mov r6.xy, r5.yz
mov r7.xy, r0.zw
texldd r4, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r5.x, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c29.z
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c29.w
mad r4.yz, r1.zzw, c30.x, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c30.y
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c30.z
mad r5.yz, r1.zzw, c30.w, r0.xxy
mov r6.xy, r5.yz
mov r7.xy, r0.zw
texldd r4, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r4.x, -r15.y, r5.x, r4.w
add r15.z, r4.w, -r15.z
add r4.y, r2.w, c31.x
cmp r4.y, r4.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r4.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c31.y
mad r4.yz, r1.zzw, c31.z, r0.xxy
mov r6.xy, r4.yz
mov r7.xy, r0.zw
texldd r5, r6, s0, r7, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r5.x, -r15.y, r4.x, r5.w
add r15.z, r5.w, -r15.z
add r5.y, r2.w, c31.w
cmp r5.y, r5.y, c3.x, c3.y
cmp r15.z, r15.z, c3.x, r5.y
mul r15.y, r15.y, r15.z
add r15.z, r2.w, c32.x
mad r0.xy, r1.zw, c22.w, r0.xy
mov r2.xy, r0.zw
texldd r0, r0, s0, r2, r1
cmp r15.x, -r15.y, r15.x, r15.z
cmp r15.y, -r15.y, r5.x, r0.w
add r15.x, r15.y, -r15.x
cmp r15.x, r15.x, c3.x, c3.y
cmp r15.x, -r15.w, c3.x, r15.x
mul r15.yzw, c1.xxyz, r15.w
mad r0.xyz, r15.yzw, r15.x, c2.x
mul r0.xyz, r3.xyz, r0.xyz
mov r0.w, r3.w
mov oC0, r0
// smcheck: 497 slots (53 texture, 444 arithmetic)
// emit_asm: 69 legalisation slots not in that count (53 gradient operand, 15 texld coordinate, 1 vec of a computed value)

