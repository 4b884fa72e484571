ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0.9642868041992188, 1, 0, 0.035714149475097656
def c4, -1, 2, -2, -3
def c5, -4, -5, -6, -7
def c6, -8, -9, -0.9642868041992188, 0.9285736083984375
def c7, -0.9285736083984375, 0.8928604125976562, -0.8928604125976562, 0.857147216796875
def c8, -0.857147216796875, 0.8214340209960938, -0.8214340209960938, 0.7857208251953125
def c9, -0.7857208251953125, 0.7500076293945312, -0.7500076293945312, 0.71429443359375
def c10, -0.71429443359375, 0.6785812377929688, -0.6785812377929688, -10
def c11, 0.6428680419921875, -0.6428680419921875, -11, 0.6071548461914062
def c12, -0.6071548461914062, -12, 0.571441650390625, -0.571441650390625
def c13, -13, 0.5357284545898438, -0.5357284545898438, -14
def c14, 0.5000152587890625, -0.5000152587890625, -15, 0.46430206298828125
def c15, -0.46430206298828125, -16, 0.4285888671875, -0.4285888671875
def c16, -17, 0.39287567138671875, -0.39287567138671875, -18
def c17, 0.3571624755859375, -0.3571624755859375, -19, 0.32144927978515625
def c18, -0.32144927978515625, -20, 0.285736083984375, -0.285736083984375
def c19, -21, 0.25002288818359375, -0.25002288818359375, -22
def c20, 0.2143096923828125, -0.2143096923828125, -23, 0.17859649658203125
def c21, -0.17859649658203125, -24, 0.14288330078125, -0.14288330078125
def c22, -25, 0.10716915130615234, -0.10716915130615234, -26
def c23, 0.07145500183105469, -0.07145500183105469, -27, 0.03574085235595703
def c24, -0.03574085235595703, -28, 2.6702880859375e-05, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1.xyz
dsx r1.xy, t0.xy
dsy r1.zw, t0.xxxy
mul r2.xy, r0.xy, c0.x
rcp r2.z, r0.z
mul r0.xy, r2.xy, r2.z
mul r0.xy, r0.xy, c3.w
add r0.zw, t0.xxxy, -r0.xxxy
mad r2.xy, r0.xy, c4.z, t0.xy
mad r2.zw, r0.xxxy, c4.w, t0.xxxy
mad r3.xy, r0.xy, c5.x, t0.xy
mad r3.zw, r0.xxxy, c5.y, t0.xxxy
mad r4.xy, r0.xy, c5.z, t0.xy
mad r4.zw, r0.xxxy, c5.w, t0.xxxy
mad r5.xy, r0.xy, c6.x, t0.xy
mad r5.zw, r0.xxxy, c6.y, t0.xxxy
mov r7.xy, r1.zw
texldd r6, t0, s0, r1, r7
mov r8.xy, r0.zw
mov r9.xy, r1.zw
texldd r7, r8, s0, r1, r9
mov r6.xy, r1.zw
texldd r8, r2, s0, r1, r6
mov r6.xy, r2.zw
mov r7.xy, r1.zw
texldd r9, r6, s0, r1, r7
mov r6.xy, r1.zw
texldd r10, r3, s0, r1, r6
mov r6.xy, r3.zw
mov r7.xy, r1.zw
texldd r11, r6, s0, r1, r7
mov r6.xy, r1.zw
texldd r12, r4, s0, r1, r6
mov r6.xy, r4.zw
mov r7.xy, r1.zw
texldd r13, r6, s0, r1, r7
mov r6.xy, r1.zw
texldd r14, r5, s0, r1, r6
mov r6.xy, r5.zw
mov r7.xy, r1.zw
texldd r15, r6, s0, r1, r7
add r6.x, r6.w, c4.x
cmp r6.y, r6.x, c3.y, c3.x
cmp r6.z, r6.x, c3.y, c3.y
cmp r7.x, r6.x, r6.w, r7.w
cmp r0.zw, r6.x, t0.xxxy, r0.zzzw
add r7.y, r7.w, c6.z
cmp r7.y, r7.y, c3.z, c3.y
cmp r6.x, r6.x, c3.z, r7.y
cmp r6.y, -r6.x, r6.y, c6.w
cmp r6.z, -r6.x, r6.z, c3.x
cmp r7.x, -r6.x, r7.x, r8.w
cmp r6.w, -r6.x, r6.w, r7.w
cmp r0.zw, -r6.x, r0.zzzw, r2.xxxy
add r2.x, r8.w, c7.x
cmp r6.x, r2.x, c3.z, r6.x
cmp r6.y, -r6.x, r6.y, c7.y
cmp r6.z, -r6.x, r6.z, c6.w
cmp r2.x, -r6.x, r7.x, r9.w
cmp r2.y, -r6.x, r6.w, r8.w
cmp r0.zw, -r6.x, r0.zzzw, r2.zzzw
add r6.w, r9.w, c7.z
cmp r2.z, r6.w, c3.z, r6.x
cmp r2.w, -r2.z, r6.y, c7.w
cmp r9.x, -r2.z, r6.z, c7.y
cmp r2.x, -r2.z, r2.x, r10.w
cmp r2.y, -r2.z, r2.y, r9.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r10.w, c8.x
cmp r2.z, r3.x, c3.z, r2.z
cmp r2.w, -r2.z, r2.w, c8.y
cmp r3.x, -r2.z, r9.x, c7.w
cmp r2.x, -r2.z, r2.x, r11.w
cmp r2.y, -r2.z, r2.y, r10.w
cmp r0.zw, -r2.z, r0.zzzw, r3.zzzw
add r3.y, r11.w, c8.z
cmp r2.z, r3.y, c3.z, r2.z
cmp r2.w, -r2.z, r2.w, c8.w
cmp r11.x, -r2.z, r3.x, c8.y
cmp r2.x, -r2.z, r2.x, r12.w
cmp r2.y, -r2.z, r2.y, r11.w
cmp r0.zw, -r2.z, r0.zzzw, r4.xxxy
add r4.x, r12.w, c9.x
cmp r2.z, r4.x, c3.z, r2.z
cmp r2.w, -r2.z, r2.w, c9.y
cmp r4.x, -r2.z, r11.x, c8.w
cmp r2.x, -r2.z, r2.x, r13.w
cmp r2.y, -r2.z, r2.y, r12.w
cmp r0.zw, -r2.z, r0.zzzw, r4.zzzw
add r4.y, r13.w, c9.z
cmp r2.z, r4.y, c3.z, r2.z
cmp r2.w, -r2.z, r2.w, c9.w
cmp r13.x, -r2.z, r4.x, c9.y
cmp r2.x, -r2.z, r2.x, r14.w
cmp r2.y, -r2.z, r2.y, r13.w
cmp r0.zw, -r2.z, r0.zzzw, r5.xxxy
add r5.x, r14.w, c10.x
cmp r2.z, r5.x, c3.z, r2.z
cmp r2.w, -r2.z, r2.w, c10.y
cmp r5.x, -r2.z, r13.x, c9.w
cmp r2.x, -r2.z, r2.x, r15.w
cmp r2.y, -r2.z, r2.y, r14.w
cmp r0.zw, -r2.z, r0.zzzw, r5.zzzw
add r5.y, r15.w, c10.z
cmp r2.z, r5.y, c3.z, r2.z
mad r5.yz, r0.xxy, c10.w, t0.xxy
mov r4.xy, r5.yz
mov r6.xy, r1.zw
texldd r3, r4, s0, r1, r6
cmp r2.w, -r2.z, r2.w, c11.x
cmp r5.x, -r2.z, r5.x, c10.y
cmp r2.x, -r2.z, r2.x, r3.w
cmp r2.y, -r2.z, r2.y, r15.w
cmp r0.zw, -r2.z, r0.zzzw, r5.yyyz
add r3.x, r3.w, c11.y
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c11.z, t0.xy
mov r6.xy, r1.zw
texldd r4, r3, s0, r1, r6
cmp r2.w, -r2.z, r2.w, c11.w
cmp r3.z, -r2.z, r5.x, c11.x
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r3.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c12.x
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c12.y, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c12.z
cmp r3.z, -r2.z, r3.z, c11.w
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c12.w
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c13.x, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c13.y
cmp r3.z, -r2.z, r3.z, c12.z
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c13.z
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c13.w, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c14.x
cmp r3.z, -r2.z, r3.z, c13.y
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c14.y
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c14.z, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c14.w
cmp r3.z, -r2.z, r3.z, c14.x
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c15.x
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c15.y, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c15.z
cmp r3.z, -r2.z, r3.z, c14.w
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c15.w
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c16.x, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c16.y
cmp r3.z, -r2.z, r3.z, c15.z
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c16.z
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c16.w, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c17.x
cmp r3.z, -r2.z, r3.z, c16.y
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c17.y
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c17.z, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c17.w
cmp r3.z, -r2.z, r3.z, c17.x
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c18.x
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c18.y, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c18.z
cmp r3.z, -r2.z, r3.z, c17.w
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c18.w
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c19.x, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c19.y
cmp r3.z, -r2.z, r3.z, c18.z
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c19.z
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c19.w, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c20.x
cmp r3.z, -r2.z, r3.z, c19.y
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c20.y
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c20.z, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c20.w
cmp r3.z, -r2.z, r3.z, c20.x
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c21.x
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c21.y, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c21.z
cmp r3.z, -r2.z, r3.z, c20.w
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c21.w
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c22.x, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c22.y
cmp r3.z, -r2.z, r3.z, c21.z
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c22.z
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c22.w, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c23.x
cmp r3.z, -r2.z, r3.z, c22.y
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r5.w, c23.y
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c23.z, t0.xy
mov r5.xy, r1.zw
texldd r4, r3, s0, r1, r5
cmp r2.w, -r2.z, r2.w, c23.w
cmp r3.z, -r2.z, r3.z, c23.x
cmp r2.x, -r2.z, r2.x, r4.w
cmp r2.y, -r2.z, r2.y, r5.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r3.x, r4.w, c24.x
cmp r2.z, r3.x, c3.z, r2.z
mad r3.xy, r0.xy, c24.y, t0.xy
mov r4.xy, r1.zw
texldd r5, r3, s0, r1, r4
cmp r2.w, -r2.z, r2.w, c24.z
cmp r3.z, -r2.z, r3.z, c23.w
cmp r2.x, -r2.z, r2.x, r5.w
cmp r2.y, -r2.z, r2.y, r4.w
cmp r0.zw, -r2.z, r0.zzzw, r3.xxxy
add r2.y, r3.z, -r2.y
add r2.x, r2.w, -r2.x
add r2.x, r2.y, -r2.x
rcp r2.z, r2.x
mul r2.y, r2.y, r2.z
mul r2.x, r2.x, r2.x
cmp r2.x, -r2.x, c3.z, r2.y
add r2.x, c3.y, -r2.x
mad r0.xy, r0.xy, r2.x, r0.zw
mov r3.xy, r1.zw
texldd r2, r0, s0, r1, r3
mad r2.xyz, r2.xyz, c4.y, c4.x
nrm r3.xyz, r2.xyz
mov r2.xy, r1.zw
texldd r0, r0, s1, r1, r2
nrm r1.xyz, t2.xyz
dp3 r1.x, r3.xyz, r1.xyz
max r1.x, r1.x, c3.z
mov r2.x, c2.x
mad r1.xyz, c1.xyz, r1.x, r2.x
mul r1.xyz, r0.xyz, r1.xyz
mov r1.w, r0.w
mov oC0, r1
// smcheck: 349 slots (31 texture, 318 arithmetic)
// emit_asm: 38 legalisation slots not in that count (31 gradient operand, 6 texld coordinate, 1 vec of a computed value)

