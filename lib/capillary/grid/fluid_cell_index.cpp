#include "capillary/grid/fluid_cell_index.h"

#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

namespace capillary {

FluidCellIndex FluidCellIndex::build(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                     const std::array<openvdb::FloatGrid::Ptr, 3>& w,
                                     const openvdb::MaskGrid& band) {
    FluidCellIndex idx;
    idx.rows_ = openvdb::Int32Grid::create(/*background=*/-1);
    idx.rows_->setTransform(g.transform());
    idx.rows_->tree().topologyUnion(band.tree());
    openvdb::tree::LeafManager<openvdb::Int32Tree> leaves(idx.rows_->tree());
    std::vector<int64_t> perLeaf(leaves.leafCount(), 0);

    // Pass 1: mark fluid cells (value 0) and count them per leaf.
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        auto phiAcc = phi.getConstAccessor();
        std::array<openvdb::FloatGrid::ConstAccessor, 3> wAcc{
            w[0]->getConstAccessor(), w[1]->getConstAccessor(), w[2]->getConstAccessor()};
        for (auto leaf = range.begin(); leaf; ++leaf) {
            int64_t n = 0;
            for (auto it = leaf->beginValueOn(); it; ++it) {
                const openvdb::Coord c = it.getCoord();
                bool fluid = g.insideDomain(c) && phiAcc.getValue(c) < 0;
                if (fluid) {
                    bool open = false;
                    for (int a = 0; a < 3 && !open; ++a) {
                        openvdb::Coord up = c;
                        up[a] += 1;
                        open = wAcc[a].getValue(c) > 0 || wAcc[a].getValue(up) > 0;
                    }
                    fluid = open;
                }
                if (fluid) ++n;
                it.setValue(fluid ? 0 : -1);
            }
            perLeaf[leaf.pos()] = n;
        }
    });
    // Pass 2: prefix sums give each leaf its first row; number in voxel order.
    std::vector<int64_t> first(perLeaf.size() + 1, 0);
    for (size_t i = 0; i < perLeaf.size(); ++i) first[i + 1] = first[i] + perLeaf[i];
    idx.size_ = first.back();
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        for (auto leaf = range.begin(); leaf; ++leaf) {
            int64_t r = first[leaf.pos()];
            for (auto it = leaf->beginValueOn(); it; ++it)
                if (it.getValue() == 0) it.setValue(int(r++));
        }
    });
    return idx;
}

}  // namespace capillary
