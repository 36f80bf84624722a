# Diagnostic for the YADE friction gap (README, cross-code results): one grain launched sliding
# (no spin) at 1 m/s on the floor wall with the CI decks' grain-wall constants (tc, en, et of the
# YADE-matched case, mu = 0.09). Rigid-body theory: it slides at a = mu g = 0.883 m/s^2 while
# friction spins it up, until v = 5/7 v0 = 0.7143 m/s at t = 2 v0/(7 mu g) = 0.324 s, then rolls.
# Run: yade -n -x cases/diagnostics/yade-roll.py
from yade import utils
tc, en, et = 2.9777407606612948e-5, 0.36603523320339076, 1.0
mu = 0.09
grain = O.materials.append(ViscElMat(density=2490.456549501978, tc=tc, en=en, et=et, frictionAngle=atan(mu)))
O.bodies.append(utils.wall(0, axis=2, material=grain))
m, r = 0.000163, 0.0025
b = utils.sphere((0, 0, r - m*9.81/1e6), r, material=grain)
b.state.mass = m
b.state.inertia = Vector3(1, 1, 1)*0.4*m*r*r
b.state.vel = Vector3(1.0, 0, 0)
i = O.bodies.append(b)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0.0005),
    InteractionLoop([Ig2_Wall_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -9.81))]
O.dt = 5.673049216623408e-7
for k in range(8):
    O.run(int(0.05/O.dt), True)
    s = O.bodies[i].state
    print('t %.3f vx %.5f wy*r %.5f z %.3e' % (O.time, s.vel[0], s.angVel[1]*r, s.pos[2]))
