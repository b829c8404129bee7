// Probes FCL 0.7's continuousCollide (CCDM_SCREW) on the car's box against one blocked box, for
// the pieces of a vehicle curve: a straight through a wall, arcs near a cell. It shows why
// VehicleMotionValidator sweeps by its own conservative advancement instead (see its header):
// conservative advancement misses the straight wall crossing entirely, and the naive solver puts
// its time of contact at 0.017 instead of 0.325. Prints; asserts nothing.
//   fcl_ccd_probe
#include <fcl/fcl.h>
#include <chrono>
#include <cstdio>
#include <cmath>
using namespace fcl;
Transform3d planar(double x, double y, double yaw)
{
    Transform3d t = Transform3d::Identity();
    t.translation() = Vector3d(x, y, 0);
    t.linear() = AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    return t;
}
// car box: 4.5 x 1.8, centre 1.25 ahead of the reference point
Transform3d carAt(double x, double y, double yaw)
{
    return planar(x, y, yaw) * planar(1.25, 0, 0);
}
double run(const Transform3d &a0, const Transform3d &a1, const Transform3d &ob, double w, double h,
           CCDSolverType solver, bool &hit, double &us)
{
    auto car = std::make_shared<Boxd>(4.5, 1.8, 1.0);
    auto obs = std::make_shared<Boxd>(w, h, 1.0);
    ContinuousCollisionRequestd req(1000, 1e-6, CCDM_SCREW, GST_LIBCCD, solver);
    ContinuousCollisionResultd res;
    auto t0 = std::chrono::steady_clock::now();
    CollisionObjectd o1(car, a0), o2(obs, ob);
    double toc = continuousCollide(&o1, a1, &o2, ob, req, res);
    us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    hit = res.is_collide;
    return toc;
}
int main()
{
    for (auto solver : {CCDC_CONSERVATIVE_ADVANCEMENT, CCDC_NAIVE})
    {
        bool hit;
        double us;
        // 1. straight through a 0.5 m wall at x in [15, 15.5]
        double toc = run(carAt(5, -5, 0), carAt(25, -5, 0), planar(15.25, -5, 0), 0.5, 10, solver, hit, us);
        std::printf("solver %d wall: hit %d toc %.6f (want 6.5/20=0.325) %.1f us\n", solver, hit, toc, us);
        // 2. quarter arc left radius 5 about (10,-15) from (10,-20,0) to (15,-15,pi/2); cell 0.1 at radius 6.7, 45 deg
        double px = 10 + 6.7 * std::sin(M_PI / 4), py = -15 - 6.7 * std::cos(M_PI / 4);
        double cx = (std::floor(px / 0.1) + 0.5) * 0.1, cy = -(std::floor(-py / 0.1) + 0.5) * 0.1;
        toc = run(carAt(10, -20, 0), carAt(15, -15, M_PI / 2), planar(cx, cy, 0), 0.1, 0.1, solver, hit, us);
        std::printf("solver %d front overhang arc: hit %d toc %.6f %.1f us\n", solver, hit, toc, us);
        // 3. same arc, a cell well off the swept area (radius 7.2)
        px = 10 + 7.2 * std::sin(M_PI / 4);
        py = -15 - 7.2 * std::cos(M_PI / 4);
        toc = run(carAt(10, -20, 0), carAt(15, -15, M_PI / 2), planar(px, py, 0), 0.1, 0.1, solver, hit, us);
        std::printf("solver %d clear arc: hit %d toc %.6f %.1f us\n", solver, hit, toc, us);
        // 4. a reverse arc: half turn of 180 deg (screw motion between poses differing by pi is ambiguous)
        toc = run(carAt(10, -20, 0), carAt(10, -10, M_PI), planar(15.5, -15, 0), 0.2, 0.2, solver, hit, us);
        std::printf("solver %d half turn, cell at the arc's far point (15.5,-15): hit %d toc %.6f %.1f us\n", solver,
                    hit, toc, us);
    }
}
