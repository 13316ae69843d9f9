// capillary/particles/particle_bins.h — particles sorted by the cell that holds them.
//
//   ParticleBins bins = ParticleBins::build(geometry, particles);  // reorders particles
//   ParticleBins::Reader r = bins.reader();          // one per thread (caches nodes)
//   auto [begin, end] = r.range(cell);               // particles of `cell`
//
// Sorting by cell makes every gather (particle→grid, reseeding, counting) visit the
// particles in one fixed order, so results do not depend on the number of threads.
#pragma once

#include "capillary/grid/grid_geometry.h"
#include "capillary/particles/particles.h"

#include <openvdb/openvdb.h>

#include <utility>

namespace capillary {

class ParticleBins {
public:
    static ParticleBins build(const GridGeometry& g, Particles& particles);

    class Reader {
    public:
        explicit Reader(const ParticleBins& b)
            : begin_(b.begin_->getConstAccessor()), count_(b.count_->getConstAccessor()) {}
        std::pair<int, int> range(const openvdb::Coord& c) const {
            const int b = begin_.getValue(c);
            return {b, b + count_.getValue(c)};
        }
        int count(const openvdb::Coord& c) const { return count_.getValue(c); }

    private:
        openvdb::Int32Grid::ConstAccessor begin_, count_;
    };
    Reader reader() const { return Reader(*this); }

    // Cells holding at least one particle are the active voxels of this grid.
    const openvdb::Int32Grid& counts() const { return *count_; }

private:
    ParticleBins(openvdb::Int32Grid::Ptr begin, openvdb::Int32Grid::Ptr count)
        : begin_(std::move(begin)), count_(std::move(count)) {}
    openvdb::Int32Grid::Ptr begin_, count_;
};

}  // namespace capillary
