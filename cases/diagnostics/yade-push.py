# Diagnostic for the YADE friction gap (README, cross-code results): two frictional contacts on one
# grain. A grain on the floor, pushed in +x by a vertical wall moving at V, friction mu on both
# contacts, the CI decks' grain-wall constants. Run: yade -n -x cases/diagnostics/yade-push.py
# Theory (rigid, sliding on both): N_w = mu m g/(1 - mu^2), spin-up alpha = mu g/((1 + mu) 0.4 r)
# until omega r = V at t* = 0.4 V (1 + mu)/(mu g); then it rolls ahead freely (N_w -> 0).
from yade import utils
tc, en, et = 2.9777407606612948e-5, 0.36603523320339076, 1.0
mu, V = 0.09, 0.1
mat = O.materials.append(ViscElMat(density=2490.456549501978, tc=tc, en=en, et=et, frictionAngle=atan(mu)))
m, r, g = 0.000163, 0.0025, 9.81
floor = O.bodies.append(utils.wall(0, axis=2, material=mat))
b = utils.sphere((0, 0, r - m*g/1e6), r, material=mat)
b.state.mass = m
b.state.inertia = Vector3(1, 1, 1)*0.4*m*r*r
b.state.vel = Vector3(V, 0, 0)
gi = O.bodies.append(b)
w = utils.wall(-r + 1e-8, axis=0, sense=1, material=mat)
w.state.vel = Vector3(V, 0, 0)
wi = O.bodies.append(w)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0.0005),
    InteractionLoop([Ig2_Wall_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -g))]
O.dt = 5.673049216623408e-7
alpha = mu*g/((1 + mu)*0.4*r)
print('theory: N_w %.4e N, omega*r rate %.4f m/s^2, t* %.4f s' % (mu*m*g/(1 - mu*mu), alpha*r, 0.4*V*(1 + mu)/(mu*g)))
for k in range(12):
    O.run(int(0.005/O.dt), True)
    s = O.bodies[gi].state
    fw = O.forces.f(wi)
    print('t %.3f vx %.5f omega*r %.5f  theory %.5f  N_w %.4e' % (O.time, s.vel[0], s.angVel[1]*r, min(alpha*r*O.time, V), -fw[0]))
