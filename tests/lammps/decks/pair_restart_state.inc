# One line: total energies and the full state of three atoms (%.17g), after the last run.
compute kes all ke
variable ekin equal c_kes
thermo_style custom step v_ekin pe f_move
run 0 post no
variable s string "STATE $(v_ekin:%.17g) $(f_move:%.17g)"
label state_loop
variable a index 7 22 41
variable s string "${s} $(x[v_a]:%.17g) $(y[v_a]:%.17g) $(z[v_a]:%.17g) $(vx[v_a]:%.17g) $(vy[v_a]:%.17g) $(vz[v_a]:%.17g) $(fx[v_a]:%.17g)"
next a
jump SELF state_loop
print "${s}"
variable a delete
uncompute kes
