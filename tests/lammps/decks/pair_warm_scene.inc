# The scene of pair_warm.in and pair_warm_restart.in: 27 randomly oriented cubes above the floor of a
# box (atoms made one at a time, so that IDs and quat/random's orientations do not depend on the ranks)
units si
atom_style polyhedron
atom_modify map array
comm_modify vel yes
boundary f f f
region box block 0 0.03 0 0.03 0 0.04
create_box 1 box
variable n loop 27
label make_atoms
variable cx equal (((v_n-1)%3)+0.5)*0.0095
variable cy equal ((floor((v_n-1)/3)%3)+0.5)*0.0095
variable cz equal (floor((v_n-1)/9)+0.5)*0.0095+0.001
create_atoms 1 single ${cx} ${cy} ${cz} units box
next n
jump SELF make_atoms
polyhedron/shape 1 cube volume 1.25e-7 density 2700
polyhedron/set all quat/random 4242
velocity all create 1.0e17 8765 dist gaussian mom yes rot no loop geom
