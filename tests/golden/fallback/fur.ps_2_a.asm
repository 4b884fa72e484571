ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// furMap s0
// colorMap s1
def c3, 0.9629669189453125, 1, 0, -0.7
def c4, 27, -1, -0.9629669189453125, 0.925933837890625
def c5, -0.925933837890625, 0.8889007568359375, -0.8889007568359375, 0.85186767578125
def c6, -0.85186767578125, 0.8148345947265625, -0.8148345947265625, 0.777801513671875
def c7, -0.777801513671875, 0.7407684326171875, -0.7407684326171875, 0.7037353515625
def c8, -0.7037353515625, 0.6667022705078125, -0.6667022705078125, 0.629669189453125
def c9, -0.629669189453125, 0.5926361083984375, -0.5926361083984375, 0.55560302734375
def c10, -0.55560302734375, 0.5185699462890625, -0.5185699462890625, 0.4815330505371094
def c11, -0.4815330505371094, 0.44449615478515625, -0.44449615478515625, 0.4074592590332031
def c12, -0.4074592590332031, 0.37042236328125, -0.37042236328125, 0.3333854675292969
def c13, -0.3333854675292969, 0.29634857177734375, -0.29634857177734375, 0.2593116760253906
def c14, -0.2593116760253906, 0.2222747802734375, -0.2222747802734375, 0.18523788452148438
def c15, -0.18523788452148438, 0.14820098876953125, -0.14820098876953125, 0.11116409301757812
def c16, -0.11116409301757812, 0.074127197265625, -0.074127197265625, 0.037090301513671875
def c17, -0.037090301513671875, 5.340576171875e-05, 0.2999992370605469, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
dsx r0.xy, t0.xy
dsy r0.zw, t0.xxxy
mad r2.xy, -r1.xy, r1.z, t0.xy
mad r2.zw, -r1.xxxy, r1.z, r2.xxxy
mad r3.xy, -r1.xy, r1.z, r2.zw
mad r3.zw, -r1.xxxy, r1.z, r3.xxxy
mad r4.xy, -r1.xy, r1.z, r3.zw
mad r4.zw, -r1.xxxy, r1.z, r4.xxxy
mad r5.xy, -r1.xy, r1.z, r4.zw
mad r5.zw, -r1.xxxy, r1.z, r5.xxxy
mad r6.xy, -r1.xy, r1.z, r5.zw
mov r8.xy, r0.zw
texldd r7, t0, s0, r0, r8
mov r9.xy, r0.zw
texldd r8, r2, s0, r0, r9
mov r10.xy, r2.zw
mov r11.xy, r0.zw
texldd r9, r10, s0, r0, r11
mov r11.xy, r0.zw
texldd r10, r3, s0, r0, r11
mov r12.xy, r3.zw
mov r13.xy, r0.zw
texldd r11, r12, s0, r0, r13
mov r13.xy, r0.zw
texldd r12, r4, s0, r0, r13
mov r14.xy, r4.zw
mov r15.xy, r0.zw
texldd r13, r14, s0, r0, r15
mov r15.xy, r0.zw
texldd r14, r5, s0, r0, r15
mov r16.xy, r5.zw
mov r17.xy, r0.zw
texldd r15, r16, s0, r0, r17
mov r17.xy, r0.zw
texldd r16, r6, s0, r0, r17
nrm r17.xyz, t2.xyz
add r1.w, r7.w, c4.y
cmp r2.xy, r1.w, t0.xy, r2.xy
cmp r6.z, r1.w, c3.y, c3.x
cmp r7, r1.w, r7, r8
add r6.w, r8.w, c4.z
cmp r6.w, r6.w, c3.z, c3.y
cmp r1.w, r1.w, c3.z, r6.w
cmp r17.xy, -r1.w, r2.xy, r2.zw
cmp r17.w, -r1.w, r6.z, c4.w
cmp r2, -r1.w, r7, r9
add r6.z, r9.w, c5.x
cmp r1.w, r6.z, c3.z, r1.w
cmp r3.xy, -r1.w, r17.xy, r3.xy
cmp r6.z, -r1.w, r17.w, c5.y
cmp r2, -r1.w, r2, r10
add r6.w, r10.w, c5.z
cmp r1.w, r6.w, c3.z, r1.w
cmp r17.xy, -r1.w, r3.xy, r3.zw
cmp r17.w, -r1.w, r6.z, c5.w
cmp r2, -r1.w, r2, r11
add r6.z, r11.w, c6.x
cmp r1.w, r6.z, c3.z, r1.w
cmp r4.xy, -r1.w, r17.xy, r4.xy
cmp r6.z, -r1.w, r17.w, c6.y
cmp r2, -r1.w, r2, r12
add r6.w, r12.w, c6.z
cmp r1.w, r6.w, c3.z, r1.w
cmp r17.xy, -r1.w, r4.xy, r4.zw
cmp r17.w, -r1.w, r6.z, c6.w
cmp r2, -r1.w, r2, r13
add r6.z, r13.w, c7.x
cmp r1.w, r6.z, c3.z, r1.w
cmp r5.xy, -r1.w, r17.xy, r5.xy
cmp r6.z, -r1.w, r17.w, c7.y
cmp r2, -r1.w, r2, r14
add r6.w, r14.w, c7.z
cmp r1.w, r6.w, c3.z, r1.w
cmp r17.xy, -r1.w, r5.xy, r5.zw
cmp r17.w, -r1.w, r6.z, c7.w
cmp r2, -r1.w, r2, r15
add r6.z, r15.w, c8.x
cmp r1.w, r6.z, c3.z, r1.w
cmp r6.zw, -r1.w, r17.xxxy, r6.xxxy
cmp r17.x, -r1.w, r17.w, c8.y
cmp r2, -r1.w, r2, r16
add r17.y, r16.w, c8.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c8.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c9.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c9.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c9.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c9.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c10.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c10.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c10.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c10.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c11.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c11.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c11.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c11.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c12.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c12.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c12.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c12.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c13.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c13.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c13.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c13.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c14.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c14.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c14.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c14.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c15.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c15.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c15.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c15.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c16.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c16.y
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c16.z
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r4.xy, r0.zw
texldd r3, r6, s0, r0, r4
cmp r6.zw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c16.w
cmp r2, -r1.w, r2, r3
add r17.y, r3.w, c17.x
cmp r1.w, r17.y, c3.z, r1.w
mad r6.xy, -r1.xy, r1.z, r6.xy
mov r1.xy, r0.zw
texldd r3, r6, s0, r0, r1
cmp r17.yw, -r1.w, r6.zzzw, r6.xxxy
cmp r17.x, -r1.w, r17.x, c17.y
cmp r1, -r1.w, r2, r3
mov r2.xy, r17.yw
mov r3.xy, r0.zw
texldd r0, r2, s1, r0, r3
add r0.w, c3.y, -r17.x
mad r0.w, c3.w, r0.w, c3.y
mul r17.xyw, r0.xyxz, r1.xyxz
mul r17.xyw, r17.xyxw, r0.w
mul r0.xyz, r0.xyz, c17.z
cmp r17.xyw, -r1.w, r0.xyxz, r17.xyxw
max r17.z, r17.z, c3.z
mov r1.x, c2.x
mad r0.xyz, c1.xyz, r17.z, r1.x
mul r0.xyz, r17.xyw, r0.xyz
mov r0.w, c3.y
mov oC0, r0
// smcheck: 274 slots (29 texture, 245 arithmetic)
// emit_asm: 34 legalisation slots not in that count (29 gradient operand, 5 texld coordinate)

