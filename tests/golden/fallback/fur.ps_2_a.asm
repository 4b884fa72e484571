ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// furMap s0
// colorMap s1
def c3, 0.9629669189453125, 1, 0, -0.7
def c4, 27, -2, -3, -4
def c5, -5, -6, -7, -8
def c6, -9, -1, -0.9629669189453125, 0.925933837890625
def c7, -0.925933837890625, 0.8889007568359375, -0.8889007568359375, 0.85186767578125
def c8, -0.85186767578125, 0.8148345947265625, -0.8148345947265625, 0.777801513671875
def c9, -0.777801513671875, 0.7407684326171875, -0.7407684326171875, 0.7037353515625
def c10, -0.7037353515625, 0.6667022705078125, -0.6667022705078125, -10
def c11, 0.629669189453125, -0.629669189453125, -11, 0.5926361083984375
def c12, -0.5926361083984375, -12, 0.55560302734375, -0.55560302734375
def c13, -13, 0.5185699462890625, -0.5185699462890625, -14
def c14, 0.4815330505371094, -0.4815330505371094, -15, 0.44449615478515625
def c15, -0.44449615478515625, -16, 0.4074592590332031, -0.4074592590332031
def c16, -17, 0.37042236328125, -0.37042236328125, -18
def c17, 0.3333854675292969, -0.3333854675292969, -19, 0.29634857177734375
def c18, -0.29634857177734375, -20, 0.2593116760253906, -0.2593116760253906
def c19, -21, 0.2222747802734375, -0.2222747802734375, -22
def c20, 0.18523788452148438, -0.18523788452148438, -23, 0.14820098876953125
def c21, -0.14820098876953125, -24, 0.11116409301757812, -0.11116409301757812
def c22, -25, 0.074127197265625, -0.074127197265625, -26
def c23, 0.037090301513671875, -0.037090301513671875, -27, 5.340576171875e-05
def c24, 0.2999992370605469, 0, 0, 0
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
mad r5.zw, r0.xxxy, c6.x, t0.xxxy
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
mov r16.xy, r5.zw
mov r17.xy, r0.zw
texldd r15, r16, s0, r17, r1
nrm r16.xyz, t2.xyz
add r16.x, r6.w, c6.y
cmp r1.zw, r16.x, t0.xxxy, r1.zzzw
cmp r16.y, r16.x, c3.y, c3.x
cmp r6, r16.x, r6, r7
add r16.w, r7.w, c6.z
cmp r16.w, r16.w, c3.z, c3.y
cmp r16.x, r16.x, c3.z, r16.w
cmp r1.zw, -r16.x, r1.zzzw, r2.xxxy
cmp r2.x, -r16.x, r16.y, c6.w
cmp r6, -r16.x, r6, r8
add r2.y, r8.w, c7.x
cmp r2.y, r2.y, c3.z, r16.x
cmp r1.zw, -r2.y, r1.zzzw, r2.zzzw
cmp r2.x, -r2.y, r2.x, c7.y
cmp r6, -r2.y, r6, r9
add r2.z, r9.w, c7.z
cmp r2.y, r2.z, c3.z, r2.y
cmp r1.zw, -r2.y, r1.zzzw, r3.xxxy
cmp r3.x, -r2.y, r2.x, c7.w
cmp r6, -r2.y, r6, r10
add r3.y, r10.w, c8.x
cmp r3.y, r3.y, c3.z, r2.y
cmp r1.zw, -r3.y, r1.zzzw, r3.zzzw
cmp r3.x, -r3.y, r3.x, c8.y
cmp r2, -r3.y, r6, r11
add r3.z, r11.w, c8.z
cmp r3.y, r3.z, c3.z, r3.y
cmp r1.zw, -r3.y, r1.zzzw, r4.xxxy
cmp r4.x, -r3.y, r3.x, c8.w
cmp r2, -r3.y, r2, r12
add r4.y, r12.w, c9.x
cmp r4.y, r4.y, c3.z, r3.y
cmp r1.zw, -r4.y, r1.zzzw, r4.zzzw
cmp r4.x, -r4.y, r4.x, c9.y
cmp r2, -r4.y, r2, r13
add r4.z, r13.w, c9.z
cmp r4.y, r4.z, c3.z, r4.y
cmp r1.zw, -r4.y, r1.zzzw, r5.xxxy
cmp r5.x, -r4.y, r4.x, c9.w
cmp r2, -r4.y, r2, r14
add r5.y, r14.w, c10.x
cmp r5.y, r5.y, c3.z, r4.y
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c10.y
cmp r2, -r5.y, r2, r15
add r5.z, r15.w, c10.z
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c10.w, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c11.x
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c11.y
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c11.z, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c11.w
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c12.x
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c12.y, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c12.z
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c12.w
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c13.x, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c13.y
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c13.z
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c13.w, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c14.x
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c14.y
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c14.z, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c14.w
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c15.x
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c15.y, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c15.z
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c15.w
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c16.x, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c16.y
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c16.z
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c16.w, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c17.x
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c17.y
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c17.z, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c17.w
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c18.x
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c18.y, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c18.z
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c18.w
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c19.x, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c19.y
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c19.z
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c19.w, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c20.x
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c20.y
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c20.z, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c20.w
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c21.x
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c21.y, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c21.z
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c21.w
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c22.x, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c22.y
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c22.z
cmp r5.y, r5.z, c3.z, r5.y
mad r5.zw, r0.xxxy, c22.w, t0.xxxy
mov r4.xy, r5.zw
mov r6.xy, r0.zw
texldd r3, r4, s0, r6, r1
cmp r1.zw, -r5.y, r1.zzzw, r5.zzzw
cmp r5.x, -r5.y, r5.x, c23.x
cmp r2, -r5.y, r2, r3
add r5.z, r3.w, c23.y
cmp r5.y, r5.z, c3.z, r5.y
mad r0.xy, r0.xy, c23.z, t0.xy
mov r4.xy, r0.zw
texldd r3, r0, s0, r4, r1
cmp r0.xy, -r5.y, r1.zw, r0.xy
cmp r1.z, -r5.y, r5.x, c23.w
cmp r2, -r5.y, r2, r3
mov r3.xy, r0.zw
texldd r0, r0, s1, r3, r1
add r0.w, c3.y, -r1.z
mad r0.w, c3.w, r0.w, c3.y
mul r16.xyw, r0.xyxz, r2.xyxz
mul r16.xyw, r16.xyxw, r0.w
mul r0.xyz, r0.xyz, c24.x
cmp r16.xyw, -r2.w, r0.xyxz, r16.xyxw
max r16.z, r16.z, c3.z
mov r1.x, c2.x
mad r0.xyz, c1.xyz, r16.z, r1.x
mul r0.xyz, r16.xyw, r0.xyz
mov r0.w, c3.y
mov oC0, r0
// smcheck: 275 slots (29 texture, 246 arithmetic)
// emit_asm: 51 legalisation slots not in that count (29 gradient operand, 22 texld coordinate)

