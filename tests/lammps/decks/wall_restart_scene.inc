# The mid-contact wall scene of wall_restart.in and wall_restart_cross.in (after plugin load): a cube
# pushed sideways below the friction limit (sticking), a crossp landing on the floor (several piece
# contacts), a sphere sliding, a cube pushed against the xlo side wall and sliding along it; 1500 steps.
units si
atom_style polyhedron
atom_modify map array
boundary f f f
comm_modify vel yes cutoff 0.01
region box block -0.03 0.03 -0.03 0.03 -0.01 0.03
create_box 3 box
create_atoms 1 single 0.010 0.0 0.0024999
create_atoms 2 single -0.008 0.008 0.0022
create_atoms 3 single 0.0 -0.012 0.0031
create_atoms 1 single -0.01749975 -0.012 0.0024999
polyhedron/shape 1 cube volume 1.25e-7 density 2700
polyhedron/shape 2 crossp volume 1.25e-7 density 2700
polyhedron/shape 3 sphere volume 1.25e-7 density 2700
group g2 id 2
polyhedron/set g2 quat 0.99 0.06 0.08 0.01
set atom 2 vz -0.2
set atom 3 vx 0.05 vy 0.02
set atom 4 vy 0.05
group push id 1
group lean id 4
fix grav all gravity 9.81 vector 0 0 -1
fix move all nve/polyhedron
fix floor all wall/polyhedron zlo 0.0 kv 1.6e8 e 0.45 mu 0.4
fix side all wall/polyhedron xlo -0.02 xhi EDGE kv 1.6e8 e 0.45 mu 0.3 nu 0.25
fix pf push addforce 6e-4 3e-4 0
fix pl lean addforce -1e-3 0 0
timestep 1e-5
compute p all property/atom pquatw pquati pquatj pquatk angmomx angmomy angmomz
thermo_style custom step f_floor[3] f_floor[4] f_side[1] f_side[4]
thermo 500
run 1500
print "CONTACTS floor $(f_floor[4]) side $(f_side[4])"
