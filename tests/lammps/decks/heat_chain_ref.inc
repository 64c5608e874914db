# Exact solution of the explicit (Euler) march on a chain of NN nodes with conductance H between
# neighbours, equal capacities C, the end nodes held at Tb (node 0) and Tt (node NN-1), the interior
# starting at T0. With r = dt H / C the error e = T - s (s the linear steady profile) evolves as
# e^{n} = (I - r L)^n e^0, L = tridiag(-1, 2, -1) with sine eigenvectors sin(pi m k/(NN-1)) and
# eigenvalues 2 - 2 cos(pi m/(NN-1)). In: NN r nstep Tb Tt T0. Out: chref1 .. chref(NN-2).
variable chM equal ${NN}-2
variable chL equal ${NN}-1
variable chm loop ${chM}
label chain_coef
  variable chacc equal 0
  variable chk loop ${chM}
  label chain_coef_k
    variable chacc equal $(v_chacc+(v_T0-(v_Tb+(v_Tt-v_Tb)*v_chk/v_chL))*sin(PI*v_chm*v_chk/v_chL):%.17g)
    next chk
  jump SELF chain_coef_k
  variable chc${chm} equal $(2*v_chacc/v_chL:%.17g)
  variable chg${chm} equal $((1-v_r*(2-2*cos(PI*v_chm/v_chL)))^v_nstep:%.17g)
  next chm
jump SELF chain_coef
variable chk loop ${chM}
label chain_sum_k
  variable chacc equal $(v_Tb+(v_Tt-v_Tb)*v_chk/v_chL:%.17g)
  variable chm loop ${chM}
  label chain_sum_m
    variable chcur equal v_chc${chm}*v_chg${chm}
    variable chacc equal $(v_chacc+v_chcur*sin(PI*v_chm*v_chk/v_chL):%.17g)
    next chm
  jump SELF chain_sum_m
  variable chref${chk} equal ${chacc}
  next chk
jump SELF chain_sum_k
