#include "capillary/solvers/viscosity_solve.h"

#include "capillary/solvers/control_volume_fractions.h"
#include "capillary/solvers/petsc_system.h"

#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

namespace capillary {

namespace {

constexpr double kThetaMin = 0.02;       // see the header: no-slip ghost clamp
constexpr double kRawThetaFloor = 1e-6;  // a fluid face on the wall itself: V scaled 1e5×
constexpr double kMassFloor = 1e-3;      // see the header: V_min of air faces in a stencil
constexpr double kJacobiUpTo = 100;      // see the header: the default PC by stiffness

using openvdb::Coord;
using openvdb::Vec3d;

// The voxels whose faces may be unknowns: cells within 3 voxels of the liquid (φf < 3dx)
// and their neighbours, inside the band. A voxel outside has φf ≥ 2dx at its centre, so
// its control volumes (reaching 1.1 dx from it) hold no liquid.
openvdb::MaskGrid::Ptr viscousRegion(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                     const openvdb::MaskGrid& band) {
    openvdb::MaskGrid::Ptr region = openvdb::MaskGrid::create(false);
    region->setTransform(g.transform());
    auto acc = region->getAccessor();
    auto phiAcc = phi.getConstAccessor();
    const float near = float(3 * g.dx());
    for (auto it = band.cbeginValueOn(); it; ++it)
        if (phiAcc.getValue(it.getCoord()) < near) acc.setValueOn(it.getCoord());
    openvdb::tools::dilateActiveValues(region->tree(), 1, openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::IGNORE_TILES);
    region->tree().topologyIntersection(band.tree());
    region->tree().voxelizeActiveTiles();
    return region;
}

// One term of a strain stencil: component `comp` of the face at voxel `c`.
struct Term {
    int comp;
    Coord c;
    double coef;
};

// A strain sample ε_s = Σ coef·u + constant, with its energy weight 2 dt m μ V / ρ.
// volumeScale: θ_min/θ of a ghost difference whose θ was clamped (1 if none was), by
// which V is raised, to at most 1 (see the header).
struct Stencil {
    int n = 0;
    Term terms[4];
    double constant = 0;
    double weight = 0;
    double volumeScale = 1;
};

// Everything a thread needs to write stencils and rows (it holds accessors).
class Assembler {
public:
    Assembler(const ViscosityInputs& in, const ControlVolumeFractions& V,
              const std::array<openvdb::Int32Grid::Ptr, 3>& rows, const MacVelocity& u)
        : in_(in),
          g_(*in.geometry),
          cell_(V.cell->getConstAccessor()),
          face_{V.face[0]->getConstAccessor(), V.face[1]->getConstAccessor(),
                V.face[2]->getConstAccessor()},
          edge_{V.edge[0]->getConstAccessor(), V.edge[1]->getConstAccessor(),
                V.edge[2]->getConstAccessor()},
          rows_{rows[0]->getConstAccessor(), rows[1]->getConstAccessor(),
                rows[2]->getConstAccessor()},
          u_{u.comp[0]->getConstAccessor(), u.comp[1]->getConstAccessor(),
             u.comp[2]->getConstAccessor()} {}

    int row(int comp, const Coord& c) const { return rows_[size_t(comp)].getValue(c); }
    double velocity(int comp, const Coord& c) const { return u_[size_t(comp)].getValue(c); }
    double faceFraction(int comp, const Coord& c) const { return face_[size_t(comp)].getValue(c); }

    // Is the face a no-slip solid face (a domain wall, or its centre inside a collider)?
    bool isSolidFace(int comp, const Coord& c) const {
        return g_.isWallFace(c, comp) || in_.solids->phi(g_.faceCenter(c, comp)) <= 0;
    }
    // Does the face belong to a stress sample holding liquid?
    bool touchesLiquid(int comp, const Coord& c) const {
        Coord lo = c;
        lo[comp] -= 1;
        if (cell_.getValue(c) > 0 || cell_.getValue(lo) > 0) return true;
        for (int b = 0; b < 3; ++b) {
            if (b == comp) continue;
            const int d = 3 - comp - b;  // edges parallel to d lie in the (comp, b) plane
            Coord up = c;
            up[b] += 1;
            if (edge_[size_t(d)].getValue(c) > 0 || edge_[size_t(d)].getValue(up) > 0) return true;
        }
        return false;
    }

    // ε_aa at cell k.
    Stencil cellStencil(int a, const Coord& k) const {
        Stencil s;
        Coord hi = k;
        hi[a] += 1;
        difference(a, hi, k, a, 1.0, s);
        s.weight = weight(cell_.getValue(k) * s.volumeScale, g_.cellCenter(k), 1.0);
        return s;
    }
    // ε_ab at the edge parallel to d = 3 − a − b at voxel k: ½(∂u_a/∂x_b + ∂u_b/∂x_a).
    Stencil edgeStencil(int d, const Coord& k) const {
        const int a = (d + 1) % 3, b = (d + 2) % 3;
        Stencil s;
        Coord lo = k;
        lo[b] -= 1;
        difference(a, k, lo, b, 0.5, s);
        lo = k;
        lo[a] -= 1;
        difference(b, k, lo, a, 0.5, s);
        const Vec3d x = g_.indexToWorld(k.asVec3d() + edgeOffset(d));
        s.weight = weight(edge_[size_t(d)].getValue(k) * s.volumeScale, x, 2.0);
        return s;
    }

private:
    double weight(double volume, const Vec3d& x, double multiplicity) const {
        if (volume <= 0) return 0;
        volume = std::min(volume, 1.0);
        const double mu = in_.viscosity * in_.solids->roughnessMultiplier(x, g_.dx());
        return 2 * in_.dt * multiplicity * mu * volume / in_.density;
    }

    // A tangential face outside the domain (across a wall, not on it).
    bool isBeyondWall(int comp, const Coord& c) const {
        for (int a = 0; a < 3; ++a) {
            const int hi = g_.cells()[a] + (a == comp ? 1 : 0);
            if (c[a] < 0 || c[a] >= hi) return true;
        }
        return false;
    }
    double solidVelocity(int comp, const Coord& c) const {
        const Vec3d x = g_.faceCenter(c, comp);
        return g_.isWallFace(c, comp) ? 0.0 : in_.solids->velocity(x)[comp];
    }

    // Adds scale · (u_comp(hi) − u_comp(lo))/dx to s, hi = lo + e_axis, with the no-slip
    // ghost value across a solid face (see the header).
    void difference(int comp, const Coord& hi, const Coord& lo, int axis, double scale,
                    Stencil& s) const {
        const double h = g_.dx();
        const bool solidHi = isSolidFace(comp, hi), solidLo = isSolidFace(comp, lo);
        if (solidHi && solidLo) {
            s.constant += scale * (solidVelocity(comp, hi) - solidVelocity(comp, lo)) / h;
            return;
        }
        if (!solidHi && !solidLo) {
            add(comp, hi, scale / h, s);
            add(comp, lo, -scale / h, s);
            return;
        }
        const Coord& fluid = solidHi ? lo : hi;
        const Coord& solid = solidHi ? hi : lo;
        const bool wall = g_.isWallFace(solid, comp);
        if (wall && in_.walls == WallSlip::Free && isBeyondWall(comp, solid)) return;  // mirror
        // θ along the axis: a wall face has the wall plane across `axis` between the two
        // faces; a collider face has the collider's surface, found from its φs.
        const Vec3d xF = g_.faceCenter(fluid, comp), xS = g_.faceCenter(solid, comp);
        const double phiF = std::max(wall ? g_.wallDistance(xF, axis) : in_.solids->phi(xF), 0.0);
        const double phiS = std::min(wall ? g_.wallDistance(xS, axis) : in_.solids->phi(xS), 0.0);
        const double raw = phiF - phiS > 0 ? phiF / (phiF - phiS) : 1.0;
        const double theta = std::max(raw, kThetaMin);
        if (raw < kThetaMin)  // the sample's liquid part is ~raw·dx: weigh it as θ_min·dx
            s.volumeScale = std::max(s.volumeScale, kThetaMin / std::max(raw, kRawThetaFloor));
        const double sign = solidHi ? -1.0 : 1.0;  // (u_fluid − u_s) enters with this sign
        add(comp, fluid, sign * scale / (theta * h), s);
        s.constant -= sign * scale * solidVelocity(comp, solid) / (theta * h);
    }
    // A term for an open face; an open face with no row (no liquid near it) is known.
    void add(int comp, const Coord& c, double coef, Stencil& s) const {
        if (row(comp, c) < 0) {
            s.constant += coef * velocity(comp, c);
            return;
        }
        s.terms[s.n++] = Term{comp, c, coef};
    }

    const ViscosityInputs& in_;
    const GridGeometry& g_;
    openvdb::FloatGrid::ConstAccessor cell_;
    std::array<openvdb::FloatGrid::ConstAccessor, 3> face_, edge_;
    std::array<openvdb::Int32Grid::ConstAccessor, 3> rows_;
    std::array<openvdb::FloatGrid::ConstAccessor, 3> u_;
};

// Row numbers of the unknown faces, voxel by voxel (u, v, w of a voxel consecutive),
// in leaf order; background −1.
std::array<openvdb::Int32Grid::Ptr, 3> numberUnknowns(const ViscosityInputs& in,
                                                      const ControlVolumeFractions& V,
                                                      const openvdb::MaskGrid& region,
                                                      const MacVelocity& u, int64_t& count) {
    std::array<openvdb::Int32Grid::Ptr, 3> rows;
    for (auto& r : rows) {
        r = openvdb::Int32Grid::create(-1);
        r->setTransform(in.geometry->transform());
        r->tree().topologyUnion(region.tree());
    }
    openvdb::tree::LeafManager<openvdb::Int32Tree> leaves(rows[0]->tree());
    std::vector<int64_t> perLeaf(leaves.leafCount(), 0);
    // Pass 1: mark unknowns (0) with rows still all −1, so Assembler::add is not used.
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        const Assembler as(in, V, rows, u);
        for (auto leaf = range.begin(); leaf; ++leaf) {
            std::array<openvdb::Int32Tree::LeafNodeType*, 3> l{
                &*leaf, rows[1]->tree().probeLeaf(leaf->origin()),
                rows[2]->tree().probeLeaf(leaf->origin())};
            int64_t n = 0;
            for (auto it = leaf->beginValueOn(); it; ++it) {
                const Coord c = it.getCoord();
                for (int a = 0; a < 3; ++a) {
                    const bool unknown = !as.isSolidFace(a, c) &&
                                         (as.faceFraction(a, c) > 0 || as.touchesLiquid(a, c));
                    l[size_t(a)]->setValueOnly(it.pos(), unknown ? 0 : -1);
                    n += unknown;
                }
            }
            perLeaf[leaf.pos()] = n;
        }
    });
    std::vector<int64_t> first(perLeaf.size() + 1, 0);
    for (size_t i = 0; i < perLeaf.size(); ++i) first[i + 1] = first[i] + perLeaf[i];
    count = first.back();
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        for (auto leaf = range.begin(); leaf; ++leaf) {
            std::array<openvdb::Int32Tree::LeafNodeType*, 3> l{
                &*leaf, rows[1]->tree().probeLeaf(leaf->origin()),
                rows[2]->tree().probeLeaf(leaf->origin())};
            int64_t r = first[leaf.pos()];
            for (auto it = leaf->beginValueOn(); it; ++it)
                for (int a = 0; a < 3; ++a)
                    if (l[size_t(a)]->getValue(it.pos()) == 0)
                        l[size_t(a)]->setValueOnly(it.pos(), int(r++));
        }
    });
    return rows;
}

struct Row {
    int64_t row = -1;
    int n = 0;
    PetscInt cols[16];
    PetscScalar vals[16];
    double rhs = 0;

    void add(PetscInt col, double v) {
        for (int i = 0; i < n; ++i)
            if (cols[i] == col) {
                vals[i] += v;
                return;
            }
        cols[n] = col;
        vals[n++] = v;
    }
};

// Row of face (a, c): mass plus every strain sample the face belongs to (two cell
// centres, four edges).
Row assembleRow(const Assembler& as, int a, const Coord& c, int64_t row) {
    Row r;
    r.row = row;
    const double mass = std::max(as.faceFraction(a, c), kMassFloor);
    r.add(PetscInt(row), mass);
    r.rhs = mass * as.velocity(a, c);
    auto include = [&](const Stencil& s) {
        if (s.weight <= 0) return;
        double gF = 0;
        for (int i = 0; i < s.n; ++i)
            if (s.terms[i].comp == a && s.terms[i].c == c) gF += s.terms[i].coef;
        if (gF == 0) return;
        for (int i = 0; i < s.n; ++i)
            r.add(PetscInt(as.row(s.terms[i].comp, s.terms[i].c)), s.weight * gF * s.terms[i].coef);
        r.rhs -= s.weight * gF * s.constant;
    };
    Coord lo = c;
    lo[a] -= 1;
    include(as.cellStencil(a, c));
    include(as.cellStencil(a, lo));
    for (int b = 0; b < 3; ++b) {
        if (b == a) continue;
        const int d = 3 - a - b;
        Coord up = c;
        up[b] += 1;
        include(as.edgeStencil(d, c));
        include(as.edgeStencil(d, up));
    }
    return r;
}

}  // namespace

ViscosityResult solveViscosity(const ViscosityInputs& in, MacVelocity& u) {
    const GridGeometry& g = *in.geometry;
    ViscosityResult result;
    const openvdb::MaskGrid::Ptr region = viscousRegion(g, *in.phi, *in.band);
    const ControlVolumeFractions V =
        ControlVolumeFractions::compute(g, *in.phi, *in.solids, *region);
    int64_t count = 0;
    const std::array<openvdb::Int32Grid::Ptr, 3> rows = numberUnknowns(in, V, *region, u, count);
    result.rows = count;
    if (count == 0) return result;

    PetscSystem sys(count, 15, 14);
    const int64_t rStart = sys.rowStart(), rEnd = sys.rowEnd();
    std::vector<Row> local(size_t(rEnd - rStart));
    openvdb::tree::LeafManager<const openvdb::Int32Tree> leaves(rows[0]->tree());
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        const Assembler as(in, V, rows, u);
        for (auto leaf = range.begin(); leaf; ++leaf)
            for (auto it = leaf->cbeginValueOn(); it; ++it)
                for (int a = 0; a < 3; ++a) {
                    const int row = as.row(a, it.getCoord());
                    if (row < rStart || row >= rEnd) continue;
                    local[size_t(row - rStart)] = assembleRow(as, a, it.getCoord(), row);
                }
    });
    for (const Row& r : local) sys.setRow(r.row, r.n, r.cols, r.vals, r.rhs);
    sys.assemble();
    SolveOptions solve = in.solve;
    const double r =
        in.viscosity * in.solids->maxRoughnessMultiplier() * in.dt / (in.density * g.dx() * g.dx());
    solve.defaultPc = r <= kJacobiUpTo ? "jacobi" : "hypre";
    result.solve = solveSpd(sys.A(), sys.b(), sys.x(), solve);
    const PetscScalar* x = sys.gatherSolution();

    // The unknowns take the solution; collider faces the collider's velocity (no-slip).
    for (int a = 0; a < 3; ++a) {
        openvdb::tree::LeafManager<openvdb::FloatTree> ul(u.comp[size_t(a)]->tree());
        ul.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            auto rowAcc = rows[size_t(a)]->getConstAccessor();
            auto regionAcc = region->getConstAccessor();
            for (auto it = leaf.beginValueOn(); it; ++it) {
                const Coord c = it.getCoord();
                const int row = rowAcc.getValue(c);
                if (row >= 0) {
                    it.setValue(float(x[row]));
                } else if (regionAcc.isValueOn(c) && !g.isWallFace(c, a) && !in.solids->empty()) {
                    const openvdb::Vec3d xf = g.faceCenter(c, a);
                    if (in.solids->phi(xf) <= 0) it.setValue(float(in.solids->velocity(xf)[a]));
                }
            }
        });
    }
    return result;
}

}  // namespace capillary
