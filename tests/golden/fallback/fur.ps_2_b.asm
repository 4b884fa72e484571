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
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mad r0.xy, -r1, r1.z, t0
mad r0.z, -r1.x, r1.z, r0.x
mad r0.w, -r1.y, r1.z, r0.y
mad r2.x, -r1.x, r1.z, r0.z
mad r2.y, -r1.y, r1.z, r0.w
mad r2.z, -r1.x, r1.z, r2.x
mad r2.w, -r1.y, r1.z, r2.y
mad r3.x, -r1.x, r1.z, r2.z
mad r3.y, -r1.y, r1.z, r2.w
mad r3.z, -r1.x, r1.z, r3.x
mad r3.w, -r1.y, r1.z, r3.y
mad r4.x, -r1.x, r1.z, r3.z
mad r4.y, -r1.y, r1.z, r3.w
mad r4.z, -r1.x, r1.z, r4.x
mad r4.w, -r1.y, r1.z, r4.y
mad r5.x, -r1.x, r1.z, r4.z
mad r5.y, -r1.y, r1.z, r4.w
mad r5.z, -r1.x, r1.z, r5.x
mad r5.w, -r1.y, r1.z, r5.y
mad r6.x, -r1.x, r1.z, r5.z
mad r6.y, -r1.y, r1.z, r5.w
mad r6.z, -r1.x, r1.z, r6.x
mad r6.w, -r1.y, r1.z, r6.y
mad r7.x, -r1.x, r1.z, r6.z
mad r7.y, -r1.y, r1.z, r6.w
mad r7.z, -r1.x, r1.z, r7.x
mad r7.w, -r1.y, r1.z, r7.y
texld r8, t0, s0
texld r9, r0, s0
mov r11.x, r0.z
mov r11.y, r0.w
texld r10, r11, s0
texld r11, r2, s0
mov r13.x, r2.z
mov r13.y, r2.w
texld r12, r13, s0
texld r13, r3, s0
mov r15.x, r3.z
mov r15.y, r3.w
texld r14, r15, s0
texld r15, r4, s0
mov r17.x, r4.z
mov r17.y, r4.w
texld r16, r17, s0
texld r17, r5, s0
mov r19.x, r5.z
mov r19.y, r5.w
texld r18, r19, s0
texld r19, r6, s0
mov r21.x, r6.z
mov r21.y, r6.w
texld r20, r21, s0
texld r21, r7, s0
mov r23.x, r7.z
mov r23.y, r7.w
texld r22, r23, s0
nrm r23.xyz, t2
add r1.w, r8.w, c4.y
cmp r0.xy, r1.w, t0, r0
cmp r23.x, r1.w, c3.y, c3.x
cmp r8, r1.w, r8, r9
add r23.y, r9.w, c4.z
cmp r23.y, r23.y, c3.z, c3.y
cmp r1.w, r1.w, c3.z, r23.y
cmp r23.y, -r1.w, r0.x, r0.z
cmp r23.w, -r1.w, r0.y, r0.w
cmp r23.x, -r1.w, r23.x, c4.w
cmp r0, -r1.w, r8, r10
add r8.x, r10.w, c5.x
cmp r1.w, r8.x, c3.z, r1.w
cmp r2.x, -r1.w, r23.y, r2.x
cmp r2.y, -r1.w, r23.w, r2.y
cmp r23.x, -r1.w, r23.x, c5.y
cmp r0, -r1.w, r0, r11
add r23.y, r11.w, c5.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r23.y, -r1.w, r2.x, r2.z
cmp r23.w, -r1.w, r2.y, r2.w
cmp r23.x, -r1.w, r23.x, c5.w
cmp r0, -r1.w, r0, r12
add r2.x, r12.w, c6.x
cmp r1.w, r2.x, c3.z, r1.w
cmp r3.x, -r1.w, r23.y, r3.x
cmp r3.y, -r1.w, r23.w, r3.y
cmp r23.x, -r1.w, r23.x, c6.y
cmp r0, -r1.w, r0, r13
add r23.y, r13.w, c6.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r23.y, -r1.w, r3.x, r3.z
cmp r23.w, -r1.w, r3.y, r3.w
cmp r23.x, -r1.w, r23.x, c6.w
cmp r0, -r1.w, r0, r14
add r2.x, r14.w, c7.x
cmp r1.w, r2.x, c3.z, r1.w
cmp r4.x, -r1.w, r23.y, r4.x
cmp r4.y, -r1.w, r23.w, r4.y
cmp r23.x, -r1.w, r23.x, c7.y
cmp r0, -r1.w, r0, r15
add r23.y, r15.w, c7.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r23.y, -r1.w, r4.x, r4.z
cmp r23.w, -r1.w, r4.y, r4.w
cmp r23.x, -r1.w, r23.x, c7.w
cmp r0, -r1.w, r0, r16
add r2.x, r16.w, c8.x
cmp r1.w, r2.x, c3.z, r1.w
cmp r5.x, -r1.w, r23.y, r5.x
cmp r5.y, -r1.w, r23.w, r5.y
cmp r23.x, -r1.w, r23.x, c8.y
cmp r0, -r1.w, r0, r17
add r23.y, r17.w, c8.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r23.y, -r1.w, r5.x, r5.z
cmp r23.w, -r1.w, r5.y, r5.w
cmp r23.x, -r1.w, r23.x, c8.w
cmp r0, -r1.w, r0, r18
add r2.x, r18.w, c9.x
cmp r1.w, r2.x, c3.z, r1.w
cmp r6.x, -r1.w, r23.y, r6.x
cmp r6.y, -r1.w, r23.w, r6.y
cmp r23.x, -r1.w, r23.x, c9.y
cmp r0, -r1.w, r0, r19
add r23.y, r19.w, c9.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r23.y, -r1.w, r6.x, r6.z
cmp r23.w, -r1.w, r6.y, r6.w
cmp r23.x, -r1.w, r23.x, c9.w
cmp r0, -r1.w, r0, r20
add r2.x, r20.w, c10.x
cmp r1.w, r2.x, c3.z, r1.w
cmp r7.x, -r1.w, r23.y, r7.x
cmp r7.y, -r1.w, r23.w, r7.y
cmp r23.x, -r1.w, r23.x, c10.y
cmp r0, -r1.w, r0, r21
add r23.y, r21.w, c10.z
cmp r1.w, r23.y, c3.z, r1.w
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c10.w
cmp r0, -r1.w, r0, r22
add r23.y, r22.w, c11.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c11.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c11.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c11.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c12.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c12.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c12.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c12.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c13.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c13.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c13.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c13.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c14.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c14.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c14.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c14.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c15.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c15.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c15.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c15.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c16.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c16.y
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c16.z
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r7.x, -r1.w, r7.x, r7.z
cmp r7.y, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c16.w
cmp r0, -r1.w, r0, r2
add r23.y, r2.w, c17.x
cmp r1.w, r23.y, c3.z, r1.w
mad r7.z, -r1.x, r1.z, r7.z
mad r7.w, -r1.y, r1.z, r7.w
mov r1.x, r7.z
mov r1.y, r7.w
texld r2, r1, s0
cmp r23.y, -r1.w, r7.x, r7.z
cmp r23.w, -r1.w, r7.y, r7.w
cmp r23.x, -r1.w, r23.x, c17.y
cmp r0, -r1.w, r0, r2
mov r2.x, r23.y
mov r2.y, r23.w
texld r1, r2, s1
add r1.w, c3.y, -r23.x
mad r1.w, c3.w, r1.w, c3.y
mul r23.xy, r1, r0
mul r23.w, r1.z, r0.z
mul r23.xyw, r23, r1.w
mul r1.xyz, r1, c17.z
cmp r23.xy, -r0.w, r1, r23
cmp r23.w, -r0.w, r1.z, r23.w
max r23.z, r23.z, c3.z
mov r1.x, c2.x
mad r0.xyz, c1, r23.z, r1.x
mul r0.xy, r23, r0
mul r0.z, r23.w, r0.z
mov r0.w, c3.y
mov oC0, r0
// smcheck: 212 slots (29 texture, 183 arithmetic)
// emit_asm: 97 legalisation slots not in that count (55 swizzle split, 42 texld coordinate)

