// capillary/grid/fluid_cell_index.h — a global PETSc row for every fluid cell.
//
//   FluidCellIndex idx = FluidCellIndex::build(geometry, phi, weights, band);
//   int row = idx.reader().row(c);        // −1 when c is not a fluid cell
//
// A fluid cell is a domain cell of the band whose centre has φf < 0 and which has at
// least one open face (w_f > 0); a cell shut in on all six sides has no equation.
// Rows are numbered leaf by leaf in OpenVDB's (sorted) leaf order, voxel order within a
// leaf, so numbering is deterministic and identical on every rank. Each rank assembles
// only the rows PETSc gives it (see PressureProjection).
#pragma once

#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <array>

namespace capillary {

class FluidCellIndex {
public:
    static FluidCellIndex build(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                const std::array<openvdb::FloatGrid::Ptr, 3>& faceWeights,
                                const openvdb::MaskGrid& band);

    int64_t size() const { return size_; }
    const openvdb::Int32Grid& rows() const { return *rows_; }

    class Reader {
    public:
        explicit Reader(const FluidCellIndex& i) : acc_(i.rows_->getConstAccessor()) {}
        int row(const openvdb::Coord& c) const { return acc_.getValue(c); }

    private:
        openvdb::Int32Grid::ConstAccessor acc_;
    };
    Reader reader() const { return Reader(*this); }

private:
    openvdb::Int32Grid::Ptr rows_;  // background −1
    int64_t size_ = 0;
};

}  // namespace capillary
