#include "capillary/solvers/pressure_projection.h"

#include "capillary/core/error.h"
#include "capillary/solvers/petsc_session.h"
#include "capillary/solvers/petsc_system.h"

#include <openvdb/tree/LeafManager.h>
#include <petscmat.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>
#include <vector>

namespace capillary {

namespace {

// A fluid–air face of the ghost-fluid free surface: θ (clamped, ghostFraction) and the
// interface pressure p_Γ = σκ_Γ there (see the header). One per thread: it holds accessors.
class FreeSurface {
public:
    struct Face {
        double theta, pressure;
    };

    explicit FreeSurface(const PressureInputs& in)
        : phi_(in.phi->getConstAccessor()), sigma_(in.curvature ? in.surfaceTension : 0.0) {
        if (sigma_ > 0) kappa_.emplace(in.curvature->getConstAccessor());
    }
    // The face between fluid cell f and its air neighbour a.
    Face face(const openvdb::Coord& f, const openvdb::Coord& a) const {
        const double phiF = phi_.getValue(f), phiA = std::max(0.f, phi_.getValue(a));
        return {ghostFraction(phiF, phiA), interfacePressure(f, a, phiF, phiA)};
    }

private:
    double interfacePressure(const openvdb::Coord& f, const openvdb::Coord& a, double phiF,
                             double phiA) const {
        if (sigma_ <= 0) return 0.0;
        float kf = 0, ka = 0;
        const bool hasF = kappa_->probeValue(f, kf), hasA = kappa_->probeValue(a, ka);
        if (!hasF) kf = ka;
        if (!hasA) ka = kf;
        const double theta = std::clamp(phiF / (phiF - phiA), 0.0, 1.0);  // unclamped below
        return sigma_ * ((1 - theta) * kf + theta * ka);
    }

    openvdb::FloatGrid::ConstAccessor phi_;
    double sigma_;
    std::optional<openvdb::FloatGrid::ConstAccessor> kappa_;
};

struct Row {
    int64_t row = -1;
    int n = 0;
    PetscInt cols[7];
    PetscScalar vals[7];
    double rhs = 0;
    bool touchesAir = false;
};

// The (up to) seven entries and right-hand side of equation (1) for fluid cell c.
Row assembleRow(const PressureInputs& in, const FluidCellIndex::Reader& rows,
                const std::array<openvdb::FloatGrid::ConstAccessor, 3>& w,
                const std::array<openvdb::FloatGrid::ConstAccessor, 3>& u,
                const openvdb::FloatGrid::ConstAccessor* targetDiv, const FreeSurface& surface,
                const openvdb::Coord& c, int64_t row) {
    const GridGeometry& g = *in.geometry;
    const double scale = in.density * g.dx() / in.dt;
    Row r;
    r.row = row;
    double diag = 0, flux = 0;
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
            openvdb::Coord face = c, nb = c;
            if (side == 1) face[a] += 1;
            nb[a] += side == 1 ? 1 : -1;
            const double sign = side == 1 ? 1.0 : -1.0;  // n_f·e_a
            const double wf = w[a].getValue(face);
            const double us = in.solids->velocity(g.faceCenter(face, a))[a];
            flux += sign * (wf * u[a].getValue(face) + (1 - wf) * us);
            if (wf <= 0) continue;
            const int j = rows.row(nb);
            if (j >= 0) {
                diag += wf;
                r.cols[r.n] = j;
                r.vals[r.n++] = -wf;
            } else {
                const FreeSurface::Face f = surface.face(c, nb);
                diag += wf / f.theta;
                r.rhs += wf / f.theta * f.pressure;
                r.touchesAir = true;
            }
        }
    r.cols[r.n] = row;
    r.vals[r.n++] = diag;
    const double target = targetDiv ? targetDiv->getValue(c) : 0.0;
    r.rhs += -scale * (flux - target * g.dx());
    return r;
}

}  // namespace

PressureResult projectPressure(const PressureInputs& in, MacVelocity& u) {
    const GridGeometry& g = *in.geometry;
    const FluidCellIndex& cells = *in.cells;
    PressureResult result;
    result.rows = cells.size();
    result.pressure = openvdb::FloatGrid::create(0.f);
    result.pressure->setTransform(g.transform());
    result.pressure->setName("pressure");
    if (cells.size() == 0) return result;

    PetscSystem sys(cells.size(), 7, 6);
    const int64_t rStart = sys.rowStart(), rEnd = sys.rowEnd();

    // Assemble this rank's rows in parallel over leaves of the index grid.
    std::vector<Row> local(static_cast<size_t>(rEnd - rStart));
    openvdb::tree::LeafManager<const openvdb::Int32Tree> leaves(cells.rows().tree());
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        FluidCellIndex::Reader rows = cells.reader();
        std::array<openvdb::FloatGrid::ConstAccessor, 3> w{
            (*in.faceWeights)[0]->getConstAccessor(), (*in.faceWeights)[1]->getConstAccessor(),
            (*in.faceWeights)[2]->getConstAccessor()};
        std::array<openvdb::FloatGrid::ConstAccessor, 3> uAcc{u.comp[0]->getConstAccessor(),
                                                              u.comp[1]->getConstAccessor(),
                                                              u.comp[2]->getConstAccessor()};
        std::optional<openvdb::FloatGrid::ConstAccessor> target;
        if (in.targetDivergence) target.emplace(in.targetDivergence->getConstAccessor());
        const FreeSurface surface(in);
        for (auto leaf = range.begin(); leaf; ++leaf)
            for (auto it = leaf->cbeginValueOn(); it; ++it) {
                const int row = it.getValue();
                if (row < rStart || row >= rEnd) continue;
                local[size_t(row - rStart)] = assembleRow(
                    in, rows, w, uAcc, target ? &*target : nullptr, surface, it.getCoord(), row);
            }
    });

    int touchesAir = 0;
    for (const Row& r : local) {
        sys.setRow(r.row, r.n, r.cols, r.vals, r.rhs);
        touchesAir |= r.touchesAir;
    }
    sys.assemble();
    int anyAir = 0;
    MPI_Allreduce(&touchesAir, &anyAir, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
    if (!anyAir) sys.setConstantNullSpace();  // closed and full: p up to a constant

    result.solve = solveSpd(sys.A(), sys.b(), sys.x(), in.solve);
    // Every rank needs p on all cells for the velocity update (replicated state).
    const PetscScalar* p = sys.gatherSolution();

    // Pressure grid on the index topology.
    result.pressure->tree().topologyUnion(cells.rows().tree());
    {
        openvdb::tree::LeafManager<openvdb::FloatTree> pl(result.pressure->tree());
        pl.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            FluidCellIndex::Reader rows = cells.reader();
            for (auto it = leaf.beginValueOn(); it; ++it) {
                const int row = rows.row(it.getCoord());
                if (row >= 0)
                    it.setValue(float(p[row]));
                else
                    leaf.setValueOff(it.pos(), 0.f);
            }
        });
    }

    // (2) velocity update.
    const double k = in.dt / (in.density * g.dx());
    for (int a = 0; a < 3; ++a) {
        openvdb::tree::LeafManager<openvdb::FloatTree> ul(u.comp[a]->tree());
        ul.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            FluidCellIndex::Reader rows = cells.reader();
            auto w = (*in.faceWeights)[a]->getConstAccessor();
            const FreeSurface surface(in);
            for (auto it = leaf.beginValueOn(); it; ++it) {
                const openvdb::Coord hi = it.getCoord();
                if (w.getValue(hi) <= 0) continue;
                openvdb::Coord lo = hi;
                lo[a] -= 1;
                const int rl = rows.row(lo), rh = rows.row(hi);
                if (rl < 0 && rh < 0) continue;
                double grad;
                if (rl >= 0 && rh >= 0)
                    grad = p[rh] - p[rl];
                else if (rl >= 0) {
                    const FreeSurface::Face f = surface.face(lo, hi);
                    grad = (f.pressure - p[rl]) / f.theta;
                } else {
                    const FreeSurface::Face f = surface.face(hi, lo);
                    grad = (p[rh] - f.pressure) / f.theta;
                }
                it.setValue(float(it.getValue() - k * grad));
            }
        });
    }

    return result;
}

double maxFluidDivergence(const PressureInputs& in, const MacVelocity& u) {
    const GridGeometry& g = *in.geometry;
    double maxDiv = 0;
    FluidCellIndex::Reader rows = in.cells->reader();
    std::array<openvdb::FloatGrid::ConstAccessor, 3> w{(*in.faceWeights)[0]->getConstAccessor(),
                                                       (*in.faceWeights)[1]->getConstAccessor(),
                                                       (*in.faceWeights)[2]->getConstAccessor()};
    std::array<openvdb::FloatGrid::ConstAccessor, 3> uAcc{u.comp[0]->getConstAccessor(),
                                                          u.comp[1]->getConstAccessor(),
                                                          u.comp[2]->getConstAccessor()};
    for (auto it = in.cells->rows().cbeginValueOn(); it; ++it) {
        if (it.getValue() < 0) continue;
        const openvdb::Coord c = it.getCoord();
        double flux = 0;
        for (int a = 0; a < 3; ++a)
            for (int side = 0; side < 2; ++side) {
                openvdb::Coord face = c;
                if (side == 1) face[a] += 1;
                const double sign = side == 1 ? 1.0 : -1.0;
                const double wf = w[a].getValue(face);
                const double us = in.solids->velocity(g.faceCenter(face, a))[a];
                flux += sign * (wf * uAcc[a].getValue(face) + (1 - wf) * us);
            }
        maxDiv = std::max(maxDiv, std::abs(flux) / g.dx());
    }
    return maxDiv;
}

}  // namespace capillary
