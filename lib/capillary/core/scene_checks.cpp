// The checks across keys: what no single key can check alone (extents, overlaps,
// memory, index range), run on the typed Scene (scene_loader.h).
#include "capillary/core/scene_loader.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace capillary::scene_loader {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string str(const Vec3d& v) { return fmt::format("[{}, {}, {}]", v[0], v[1], v[2]); }

// The key to blame for a conflict between two keys: the one the user gave.
const Loc& blame(const Loc& a, const Loc& b) { return a.isDefault && !b.isDefault ? b : a; }

// Volume of the part of `s` (a box or a sphere) inside [lo, hi], boxes exactly, spheres
// bounded by their clipped bounding box; 0 when it lies entirely outside.
double volumeInside(const Shape& s, const Vec3d& lo, const Vec3d& hi) {
    const double r = s.radius;
    const Vec3d bmin =
        s.kind == ShapeKind::Box ? s.min : Vec3d{s.center[0] - r, s.center[1] - r, s.center[2] - r};
    const Vec3d bmax =
        s.kind == ShapeKind::Box ? s.max : Vec3d{s.center[0] + r, s.center[1] + r, s.center[2] + r};
    double box = 1, gap2 = 0;
    for (int a = 0; a < 3; ++a) {
        box *= std::max(0.0, std::min(bmax[a], hi[a]) - std::max(bmin[a], lo[a]));
        const double g = std::max({0.0, lo[a] - s.center[a], s.center[a] - hi[a]});
        gap2 += g * g;
    }
    if (s.kind == ShapeKind::Box) return box;
    return gap2 < r * r ? std::min(box, 4.0 / 3.0 * kPi * r * r * r) : 0.0;
}

}  // namespace

// What the scene alone can say about a mesh collider (the files are checked when they
// are read, geometry/collider_motion.h).
void Loader::checkMeshSource(Collider& c) const {
    MeshSource& m = c.mesh;
    if (m.isSequence && !m.keyframes.empty())
        fail(loc(c.name + ".keyframes"),
             "expected either a sequence or keyframes, found both (a sequence carries its own "
             "motion)");
    if (m.isSequence && m.sequence.last < m.sequence.first)
        fail(loc(c.name + ".sequence.last"), fmt::format("expected last >= first, found {} < {}",
                                                         m.sequence.last, m.sequence.first));
    for (size_t i = 0; i < m.keyframes.size(); ++i) {
        const std::string path = fmt::format("{}.keyframes[{}]", c.name, i);
        Vec3d& a = m.keyframes[i].rotationAxis;
        const double length = std::hypot(a[0], a[1], a[2]);
        if (!(length > 0) || !std::isfinite(length))
            fail(loc(path + ".rotation_axis"),
                 fmt::format("expected a non-zero axis, found {}", str(a)));
        for (double& x : a) x /= length;
        if (i > 0 && !(m.keyframes[i].time > m.keyframes[i - 1].time))
            fail(loc(path + ".time"),
                 fmt::format("expected keyframe times to increase, found {} after {}",
                             m.keyframes[i].time, m.keyframes[i - 1].time));
    }
}

void Loader::check(Scene& s) const {
    const char* axis = "xyz";
    auto checkBox = [&](const std::string& path, const Vec3d& min, const Vec3d& max,
                        const char* what) {
        for (int a = 0; a < 3; ++a)
            if (!(max[a] > min[a]))
                fail(blame(loc(path + ".max"), loc(path + ".min")),
                     fmt::format(
                         "expected {}max > {}min on every axis, found max {} <= min {} along {}",
                         what, what, max[a], min[a], axis[a]));
    };
    checkBox("domain", s.domain.min, s.domain.max, "domain.");
    for (size_t i = 0; i < s.fluid.bodies.size(); ++i) {
        const Shape& b = s.fluid.bodies[i].shape;
        const std::string path =
            fmt::format("fluid.bodies[{}].{}", i, b.kind == ShapeKind::Box ? "box" : "sphere");
        if (b.kind == ShapeKind::Box) checkBox(path, b.min, b.max, "");
        if (volumeInside(b, s.domain.min, s.domain.max) <= 0)
            fail(loc(path), fmt::format("the fluid body lies entirely outside the domain {} .. {}",
                                        str(s.domain.min), str(s.domain.max)));
    }
    for (const FluidEmitter& m : s.fluid.emitters) {
        if (m.shape.kind == ShapeKind::Box) checkBox(m.name, m.shape.min, m.shape.max, "");
        if (m.end < m.start)
            fail(blame(loc(m.name + ".end"), loc(m.name + ".start")),
                 fmt::format("expected end >= start, found end {} < start {}", m.end, m.start));
        if (volumeInside(m.shape, s.domain.min, s.domain.max) <= 0)
            fail(loc(m.name), fmt::format("the emitter lies entirely outside the domain {} .. {}",
                                          str(s.domain.min), str(s.domain.max)));
    }
    for (Collider& c : s.colliders) {
        for (const Collider::ContactAngleRegion& r : c.contactAngleRegions)
            if (r.shape.kind == ShapeKind::Box) checkBox(r.name, r.shape.min, r.shape.max, "");
        if ((!c.contactAngleRegions.empty() || !c.contactAngleVertices.empty()) &&
            !c.contactAngleDegrees)
            fail(loc(c.name + (c.contactAngleRegions.empty() ? ".contact_angle_vertices"
                                                             : ".contact_angle_regions")),
                 "expected the collider's contact_angle too: it holds wherever no region or vertex "
                 "value "
                 "does (add e.g. contact_angle: 90)");
        if (c.isMesh) {
            checkMeshSource(c);
            continue;
        }
        if (c.shape.kind == ShapeKind::Box) checkBox(c.name, c.shape.min, c.shape.max, "");
        if (c.shape.kind != ShapeKind::HalfSpace) continue;
        Vec3d& n = c.shape.normal;
        const double length = std::hypot(n[0], n[1], n[2]);
        if (!(length > 0) || !std::isfinite(length))
            fail(loc(c.name + ".normal"),
                 fmt::format("expected a non-zero normal, found {}", str(n)));
        for (double& x : n) x /= length;
    }
    const Scene::Solver& v = s.solver;
    if (v.minParticlesPerCell > v.maxParticlesPerCell)
        fail(blame(loc("solver.min_particles_per_cell"), loc("solver.max_particles_per_cell")),
             fmt::format("expected min_particles_per_cell <= max_particles_per_cell, found {} > {}",
                         v.minParticlesPerCell, v.maxParticlesPerCell));
    if (v.particlesPerCell < v.minParticlesPerCell || v.particlesPerCell > v.maxParticlesPerCell)
        fail(loc("solver.particles_per_cell"),
             fmt::format(
                 "expected a value within [min_particles_per_cell, max_particles_per_cell] = "
                 "[{}, {}], found {}",
                 v.minParticlesPerCell, v.maxParticlesPerCell, v.particlesPerCell));
    if (v.particleSearchRadius < v.particleRadius)
        fail(blame(loc("solver.particle_search_radius"), loc("solver.particle_radius")),
             fmt::format("expected particle_search_radius >= particle_radius, found {} < {}",
                         v.particleSearchRadius, v.particleRadius));

    // Memory: particles and per-cell grid/matrix storage for every fluid cell.
    const double dx = s.domain.dx, gib = 1024.0 * 1024.0 * 1024.0;
    double fluidCells = 0;
    for (const FluidBody& b : s.fluid.bodies)
        fluidCells += volumeInside(b.shape, s.domain.min, s.domain.max) / (dx * dx * dx);
    for (const FluidEmitter& m : s.fluid.emitters)  // what they add by time.end
        fluidCells +=
            m.rate * std::max(0.0, std::min(m.end, s.time.end) - m.start) / (dx * dx * dx);
    const double bytes = fluidCells * (v.particlesPerCell * 72.0 + 400.0);
    const double physical = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (physical > 0 && bytes > 0.8 * physical)
        fail(loc("domain.dx"),
             fmt::format(
                 "the run needs about {:.3g} GiB ({:.3g} fluid cells x ({} particles x 72 B + "
                 "400 B)), more than 80% of this machine's {:.1f} GiB of physical memory; "
                 "use a larger dx",
                 bytes / gib, fluidCells, v.particlesPerCell, physical / gib));
    // Index range: OpenVDB coordinates and PETSc row numbers.
    double total = 1;
    for (int a = 0; a < 3; ++a) {
        const double n = std::ceil((s.domain.max[a] - s.domain.min[a]) / dx);
        total *= n;
        if (n > std::ldexp(1.0, 20))
            fail(loc("domain.dx"), fmt::format("the domain is {:.0f} cells along {}, more than the "
                                               "index limit 2^20; use a larger dx",
                                               n, axis[a]));
    }
    if (total > std::ldexp(1.0, 40))
        fail(loc("domain.dx"), fmt::format("the domain has {:.3g} cells, more than the index limit "
                                           "2^40; use a larger dx",
                                           total));
}

}  // namespace capillary::scene_loader
