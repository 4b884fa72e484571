ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// worldUnitsPerUV c3
// nearPlane c4
// farPlane c5
// normalBumpMap s0
// colorMap s1
def c6, 0.9523773193359375, 1, 0, 21
def c7, -1, 2, -2, -3
def c8, -4, -5, -6, -7
def c9, -8, -0.9523773193359375, 0.904754638671875, -0.904754638671875
def c10, 0.8571319580078125, -0.8571319580078125, 0.80950927734375, -0.80950927734375
def c11, 0.7618865966796875, -0.7618865966796875, 0.714263916015625, -0.714263916015625
def c12, 0.6666412353515625, -0.6666412353515625, 0.6190185546875, -0.6190185546875
def c13, -9, 0.5713958740234375, -0.5713958740234375, -10
def c14, 0.523773193359375, -0.523773193359375, -11, 0.4761543273925781
def c15, -0.4761543273925781, -12, 0.42853546142578125, -0.42853546142578125
def c16, -13, 0.3809165954589844, -0.3809165954589844, -14
def c17, 0.3332977294921875, -0.3332977294921875, -15, 0.2856788635253906
def c18, -0.2856788635253906, -16, 0.23805999755859375, -0.23805999755859375
def c19, -17, 0.19044113159179688, -0.19044113159179688, -18
def c20, 0.142822265625, -0.142822265625, -19, 0.09520339965820312
def c21, -0.09520339965820312, -20, 0.04758453369140625, -0.04758453369140625
def c22, -21, -3.4332275390625e-05, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl t3.x
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
mul r1.xy, r0.xy, c0.x
mul r0.w, r0.z, c6.w
rcp r0.w, r0.w
mul r1.xy, r1.xy, r0.w
dsx r1.zw, t0.xxxy
dsy r2.xy, t0.xy
add r2.zw, t0.xxxy, -r1.xxxy
mad r3.xy, r1.xy, c7.z, t0.xy
mad r3.zw, r1.xxxy, c7.w, t0.xxxy
mad r4.xy, r1.xy, c8.x, t0.xy
mad r4.zw, r1.xxxy, c8.y, t0.xxxy
mad r5.xy, r1.xy, c8.z, t0.xy
mad r5.zw, r1.xxxy, c8.w, t0.xxxy
mad r6.xy, r1.xy, c9.x, t0.xy
mov r8.xy, r1.zw
texldd r7, t0, s0, r8, r2
mov r9.xy, r2.zw
mov r10.xy, r1.zw
texldd r8, r9, s0, r10, r2
mov r10.xy, r1.zw
texldd r9, r3, s0, r10, r2
mov r11.xy, r3.zw
mov r12.xy, r1.zw
texldd r10, r11, s0, r12, r2
mov r12.xy, r1.zw
texldd r11, r4, s0, r12, r2
mov r13.xy, r4.zw
mov r14.xy, r1.zw
texldd r12, r13, s0, r14, r2
mov r14.xy, r1.zw
texldd r13, r5, s0, r14, r2
mov r15.xy, r5.zw
mov r16.xy, r1.zw
texldd r14, r15, s0, r16, r2
mov r16.xy, r1.zw
texldd r15, r6, s0, r16, r2
add r0.w, r7.w, c7.x
cmp r2.zw, r0.w, t0.xxxy, r2.zzzw
cmp r6.z, r0.w, c6.y, c6.x
cmp r7, r0.w, r7, r8
add r6.w, r8.w, c9.y
cmp r6.w, r6.w, c6.z, c6.y
cmp r0.w, r0.w, c6.z, r6.w
cmp r2.zw, -r0.w, r2.zzzw, r3.xxxy
cmp r3.x, -r0.w, r6.z, c9.z
cmp r7, -r0.w, r7, r9
add r3.y, r9.w, c9.w
cmp r0.w, r3.y, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r3.zzzw
cmp r6.z, -r0.w, r3.x, c10.x
cmp r3, -r0.w, r7, r10
add r6.w, r10.w, c10.y
cmp r0.w, r6.w, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r4.xxxy
cmp r4.x, -r0.w, r6.z, c10.z
cmp r3, -r0.w, r3, r11
add r4.y, r11.w, c10.w
cmp r0.w, r4.y, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r4.zzzw
cmp r6.z, -r0.w, r4.x, c11.x
cmp r3, -r0.w, r3, r12
add r6.w, r12.w, c11.y
cmp r0.w, r6.w, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r5.xxxy
cmp r5.x, -r0.w, r6.z, c11.z
cmp r3, -r0.w, r3, r13
add r5.y, r13.w, c11.w
cmp r0.w, r5.y, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r5.zzzw
cmp r6.z, -r0.w, r5.x, c12.x
cmp r3, -r0.w, r3, r14
add r6.w, r14.w, c12.y
cmp r0.w, r6.w, c6.z, r0.w
cmp r2.zw, -r0.w, r2.zzzw, r6.xxxy
cmp r4.x, -r0.w, r6.z, c12.z
cmp r3, -r0.w, r3, r15
add r4.y, r15.w, c12.w
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c13.x, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c13.y
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c13.z
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c13.w, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c14.x
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c14.y
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c14.z, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c14.w
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c15.x
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c15.y, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c15.z
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c15.w
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c16.x, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c16.y
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c16.z
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c16.w, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c17.x
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c17.y
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c17.z, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c17.w
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c18.x
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c18.y, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c18.z
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c18.w
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c19.x, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c19.y
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c19.z
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c19.w, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c20.x
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c20.y
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c20.z, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c20.w
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c21.x
cmp r0.w, r4.y, c6.z, r0.w
mad r4.yz, r1.xxy, c21.y, t0.xxy
mov r6.xy, r4.yz
mov r7.xy, r1.zw
texldd r5, r6, s0, r7, r2
cmp r2.zw, -r0.w, r2.zzzw, r4.yyyz
cmp r4.x, -r0.w, r4.x, c21.z
cmp r3, -r0.w, r3, r5
add r4.y, r5.w, c21.w
cmp r0.w, r4.y, c6.z, r0.w
mad r1.xy, r1.xy, c22.x, t0.xy
mov r6.xy, r1.zw
texldd r5, r1, s0, r6, r2
cmp r1.xy, -r0.w, r2.zw, r1.xy
cmp r2.z, -r0.w, r4.x, c22.y
cmp r3.xyz, -r0.w, r3.xyz, r5.xyz
add r0.w, c6.y, -r2.z
mul r0.w, r0.w, c0.x
mul r0.w, r0.w, c3.x
rcp r3.w, r0.z
mul r3.w, r0.w, r3.w
dp3 r2.z, t1.xyz, t1.xyz
rsq r2.z, r2.z
rcp r2.z, r2.z
rcp r2.z, r2.z
mad r3.w, r3.w, r2.z, c6.y
mul r3.w, t3.x, r3.w
mov r0.z, c4.x
add r2.z, c5.x, -r0.z
rcp r2.w, r2.z
mov r4.x, c4.x
mul r0.x, c5.x, r4.x
mul r2.z, r2.z, r3.w
rcp r2.z, r2.z
mul r2.z, r0.x, r2.z
mad r3.w, c5.x, r2.w, -r2.z
mov oDepth, r3.w
mad r0.xyz, r3.xyz, c7.y, c7.x
nrm r3.xyz, r0.xyz
mov r4.xy, r1.zw
texldd r0, r1, s1, r4, r2
nrm r1.xyz, t2.xyz
dp3 r1.x, r3.xyz, r1.xyz
max r1.x, r1.x, c6.z
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 240 slots (23 texture, 217 arithmetic)
// emit_asm: 40 legalisation slots not in that count (23 gradient operand, 16 texld coordinate, 1 vec of a computed value)

