# The interactions, integrator and computes of pair_warm.in and pair_warm_restart.in (after their
# pair_style line): walls on five sides, gravity, compute pair's warm hits [3] and touching pairs [4]
pair_coeff * * kv 1.6e8 e 0.45 mu 0.4
neighbor 0.0005 bin
fix wall all wall/polyhedron zlo 0.0 xlo 0.0 xhi 0.03 ylo 0.0 yhi 0.03 kv 1.6e8 e 0.45 mu 0.4
fix move all nve/polyhedron
fix g all gravity 9.81 vector 0 0 -1
timestep 1e-5
compute pv all pair polyhedron/volume
compute ke all ke
compute qa all property/atom angmomx angmomy angmomz
compute qs all reduce sum c_qa[1] c_qa[2] c_qa[3]
thermo_style custom step c_ke f_move c_pv[3] c_pv[4] c_qs[1] c_qs[2] c_qs[3]
thermo 5000
