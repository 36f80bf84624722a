# Diagnostic for the YADE friction gap (README, cross-code results): friction between two
# spinning grains, the CI decks' grain-grain constants (tc, en of the YADE-matched case, et = 1).
# Run: yade -n -x cases/diagnostics/yade-gear.py
# Two grains, one on top of the other under gravity; the lower one may only rotate, the upper
# one may only rotate and move vertically. The upper one starts spinning at w0 about y.
# Theory: equal friction torques r mu m g on both (same sense): w_top = w0 - a t, w_bottom = -a t,
# a = mu g/(0.4 r), until w_bottom = -w_top at t* = w0/(2a), then both at -+w0/2.
from yade import utils
tc, en, et = 2.8365246083117042e-5, 0.95, 1.0
mu, w0 = 0.09, 40.0
mat = O.materials.append(ViscElMat(density=2490.456549501978, tc=tc, en=en, et=et, frictionAngle=atan(mu)))
m, r, g = 0.000163, 0.0025, 9.81
ids = []
for z, bl in ((0.0, 'xyz'), (2*r - m*g/1e6, 'xy')):
    b = utils.sphere((0, 0, z), r, material=mat)
    b.state.mass = m
    b.state.inertia = Vector3(1, 1, 1)*0.4*m*r*r
    b.state.blockedDOFs = bl
    ids.append(O.bodies.append(b))
O.bodies[ids[1]].state.angVel = Vector3(0, w0, 0)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0.0005),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -g))]
O.dt = 5.673049216623408e-7
a = mu*g/(0.4*r)
print('theory: a %.1f rad/s^2, t* %.4f s, final %.1f / %.1f rad/s' % (a, w0/(2*a), w0/2, -w0/2))
for k in range(10):
    O.run(int(0.005/O.dt), True)
    wt, wb = O.bodies[ids[1]].state.angVel[1], O.bodies[ids[0]].state.angVel[1]
    t = O.time
    print('t %.3f w_top %.3f (theory %.3f)  w_bottom %.3f (theory %.3f)' % (t, wt, max(w0 - a*t, w0/2), wb, min(-a*t, 0) if t < w0/(2*a) else -w0/2))
