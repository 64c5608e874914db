# One line with the full state of atoms 1-4 (x, v, quat, angmom) and the wall forces, at full precision
# (run 0 post no evaluates the computes and the fix's vector at the current step; it moves nothing).
variable pw1 equal c_p[1][1]
thermo_style custom step v_pw1 f_floor[1] f_floor[3] f_side[1]
run 0 post no
variable s string "STATE"
label state_loop
variable a loop 4
variable s string "${s} $(x[v_a]:%.17g) $(y[v_a]:%.17g) $(z[v_a]:%.17g) $(vx[v_a]:%.17g) $(vy[v_a]:%.17g) $(vz[v_a]:%.17g)"
variable s string "${s} $(c_p[v_a][1]:%.17g) $(c_p[v_a][2]:%.17g) $(c_p[v_a][3]:%.17g) $(c_p[v_a][4]:%.17g)"
variable s string "${s} $(c_p[v_a][5]:%.17g) $(c_p[v_a][6]:%.17g) $(c_p[v_a][7]:%.17g)"
next a
jump SELF state_loop
variable s string "${s} $(f_floor[1]:%.17g) $(f_floor[2]:%.17g) $(f_floor[3]:%.17g) $(f_floor[4]) $(f_side[1]:%.17g) $(f_side[4])"
print "${s}"
variable a delete
