---
lammps_version: 4 Jul 2026
tags: granular
date_generated: Sun Dec 20 17:04:32 2026
epsilon: 1e-10
skip_tests:
prerequisites: |
  atom sphere
  pair gran/hooke/cohesive
pre_commands: |
  units lj
  dimension 3
  boundary f f f
  atom_style sphere
  region box block -3.0 3.0 -2.0 2.0 -2.0 2.0 units box
  create_box 1 box
  create_atoms 1 single -0.6 0.0 0.0 units box
  create_atoms 1 single  0.6 0.0 0.0 units box
  set group all diameter ${diam} density ${dens}
  group left id 1
  group right id 2
  velocity left set ${vin} 0.0 0.0
  velocity right set -${vin} 0.0 0.0
  comm_modify vel yes
  neighbor 0.3 bin
  timestep 2.0e-4
post_commands: |
  fix integr all nve/sphere
input_file:
natoms: 2
variables: |
  diam 1.0
  dens 1.0
  knorm 1.0e4
  en 0.9
  gamman 3.430032417878372
  vin 1.0
pair_style: gran/hooke/cohesive
pair_coeff: |
  * * kn ${knorm} gamman ${gamman}
run_segments: |-
  600 400
analytic_enable: yes
analytic_model: collision_restitution
analytic_tol: 0.002
analytic_segment: 1
run_pos: |2
    0   1 -5.0353900742137636e-01  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  5.0353900742137636e-01  0.0000000000000000e+00  0.0000000000000000e+00
    1   1 -5.7561510662887283e-01  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  5.7561510662887283e-01  0.0000000000000000e+00  0.0000000000000000e+00
run_vel: |2
    0   1 -9.0095124009353200e-01  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  9.0095124009353200e-01  0.0000000000000000e+00  0.0000000000000000e+00
    1   1 -9.0095124009353200e-01  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  9.0095124009353200e-01  0.0000000000000000e+00  0.0000000000000000e+00
run_torque: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
run_omega: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
...
