# Shared set-up of the plate experiments (Govender et al. 2020 sec.3.1-3.3, SPEC sec.2.2 and sec.5 "Plate
# experiments"), included by in.plate_single and in.plate_pair after their parameters are set.
# Writes the particle's shape file (a bx x by x bz box, standing on its bx x by face), binds it with the
# density that gives the measured heat capacity C = m c_p, and defines the mechanics of sec.3.2
# (contact stiffness k, restitution e, a load of `load` kg pressing on the top particle).
variable hz equal 0.5*v_bz
variable hx equal 0.5*v_bx
variable hy equal 0.5*v_by
print """# ${bx} x ${by} x ${bz} m box of the plate experiments (written by plate_common.inc)
polyhedron_shape 1
name plate_particle
kind convex
pieces 1
piece
vertices 8
-${hx} -${hy} -${hz}
${hx} -${hy} -${hz}
${hx} ${hy} -${hz}
-${hx} ${hy} -${hz}
-${hx} -${hy} ${hz}
${hx} -${hy} ${hz}
${hx} ${hy} ${hz}
-${hx} ${hy} ${hz}
faces 6
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
end""" file ${out}/plate_particle.shape screen no
variable Vp equal v_bx*v_by*v_bz
variable Aw equal v_bx*v_by            # contact face = section with the plate (57 mm^2 for 19 x 3 mm)
variable mass equal v_C/v_cp            # C = m c_p
variable rho equal v_mass/v_Vp
# k is the linear stiffness of a face contact of area Aw: k_v = k / Aw (the same rule as SPEC sec.1.3's
# k_v = K_n / V_p^(2/3) for the cubes, whose contact face is V_p^(2/3)); F = k_v V = k delta.
# sec.3.2's k = 1000 N/m cannot carry the 1 kg load here: (m + 1 kg) g = 9.84 N compresses a 1000 N/m
# contact by 9.8 mm, more than half the 19 mm particle (and, in the stack, the top particle would reach
# the plate). The stiffness used is therefore max(k, F_max/(kfrac h)): the largest contact force F_max
# compresses no contact by more than kfrac of the particle height h. Heat does not depend on it: the
# section of a prism with the plate (and of two stacked prisms) stays A_w at any such overlap.
# Rotations: the rig's weight holds the particles upright, so by default (rotate no) the decks integrate
# translation only (fix nve: the contact forces act, the torques are not integrated). A loaded prism of
# height h on a face of second moment I_b on an elastic foundation tips over unless k_v I_b > F h/2 (the
# load acts at the centroid); PLATE_MECHANICS prints that margin. With -var rotate yes (fix
# nve/polyhedron) use -var kfrac 0.002 or less (margin > 1) and a time step of ~5e-6 s.
variable kfrac index 0.01
variable rotate index no
if "${rotate} == yes" then "variable integrator string nve/polyhedron" else "variable integrator string nve"

variable kneed equal v_Fmax/(v_kfrac*v_bz)
variable kuse equal (v_k+v_kneed+abs(v_k-v_kneed))/2
variable kv equal v_kuse/v_Aw
variable g equal 9.81
variable Fload equal v_load*v_g
variable Fmax equal (v_nstack*v_mass+v_load)*v_g      # force on the plate contact
variable Hw equal v_alpha1*v_lam*sqrt(v_Aw)      # particle-plate conductance (eq. 5-6, A_w = section)
variable H2 equal v_alpha2*v_lam*sqrt(v_Aw)      # particle-particle conductance, face-face contact
variable tau1 equal v_C/v_Hw
print "PLATE_MECHANICS k(sec.3.2)=${k} N/m, max contact force $(v_Fmax:%.5g) N -> overlap $(1e3*v_Fmax/v_k:%.4g) mm at k (particle height $(1e3*v_bz:%.3g) mm); stiffness used $(v_kuse:%.6g) N/m (overlap $(1e3*v_Fmax/v_kuse:%.4g) mm), k_v = $(v_kv:%.6g) N/m^3, tilt margin $(v_kv*v_bx*v_by^3/12/(v_Fmax*v_hz):%.3g)"
